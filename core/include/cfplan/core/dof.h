#pragma once
/// @file
/// Degrees of freedom of a CF at a pose: 6 - rank of the stacked contact-constraint Jacobians on
/// se(3), split into translational and rotational (paper §2.2).
///
/// The rank is computed at the actual pose, so it is right where the paper's table gives only
/// the generic count (tests/core/dof_test.cc checks every row of the table and these cases):
/// - A line PC whose contact line is perpendicular to the plane of an f-f PC (a cube standing on
///   the floor with a vertical edge against a wall): the table says 1 dof (1t) for
///   {line, plane}, but the edge's tilt constraint repeats one of the floor's, so the rank is 4:
///   2 dofs (1t, and 1r about the edge; the rotation is one-sided, rank counts it).
/// - Two line PCs with non-parallel contact lines on non-parallel contact planes: the paper's
///   table (Fig. 3b) says 1 dof (1t). Two line PCs are four point constraints, so the rank is at
///   most 4 and at least 2 dofs remain; at generic such poses ComputeDof gives 2 (1t 1r), as for
///   parallel lines.
/// - More generally, any CF whose contact points make the constraint rows dependent (collinear
///   points on parallel planes, repeated normals) gets its true rank, not a table entry.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "cfplan/core/contact.h"
#include "cfplan/core/contact_pair.h"

namespace cfplan {

/// Degrees of freedom, split as in the paper's §2.2 table.
struct DegreesOfFreedom {
  /// 6 - rank of the stacked constraint Jacobian.
  int total = 6;
  /// Independent pure translations that keep every contact: 3 - rank of the contact normals.
  int translational = 3;
  /// total - translational.
  int rotational = 3;
  bool operator==(const DegreesOfFreedom& o) const {
    return total == o.total && translational == o.translational && rotational == o.rotational;
  }
};

/// Stacked contact-constraint rows of `cf` at X_BA (ContactConstraintJacobian of the one contact
/// model, contact_constraints.h: one row [n^T, (p x n)^T] per scalar constraint), in B's frame,
/// acting on a twist (v, w) of A expressed in B at B's origin. Moment columns are divided by the
/// pair's scale so that rank tests are unitless.
/// @throws InputError when a PC of `cf` does not touch at X_BA.
Eigen::Matrix<double, Eigen::Dynamic, 6> ConstraintJacobian(const ContactPair& pair,
                                                            const ContactFormation& cf,
                                                            const Eigen::Isometry3d& X_BA);

/// Degrees of freedom of `cf` at X_BA: 6 - rank of ConstraintJacobian (SVD, singular values
/// above `pair.tolerances().rank` times the largest), translational = 3 - rank of the contact
/// normals. The twist is taken about the centroid of the contact points (the rank does not
/// depend on the reference point; this keeps the moment columns well scaled).
/// @throws InputError when a PC of `cf` does not touch at X_BA.
DegreesOfFreedom ComputeDof(const ContactPair& pair, const ContactFormation& cf,
                            const Eigen::Isometry3d& X_BA);

}  // namespace cfplan
