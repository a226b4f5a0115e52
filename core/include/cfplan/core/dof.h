#pragma once
/// @file
/// Degrees of freedom of a CF at a pose: 6 - rank of the stacked contact-constraint Jacobians on
/// se(3), split into translational and rotational (paper §2.2).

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

/// Stacked contact-constraint rows of `cf` at X_BA: one row [n^T, (p x n)^T] per point
/// constraint (point PC: its contact point; line PC: the two ends of the contact segment; plane
/// PC: the overlap polygon's vertices), in B's frame, acting on a twist (v, w) of A expressed in B
/// at B's origin. Moment columns are divided by the pair's scale so that rank tests are unitless.
/// @throws InputError when a PC of `cf` does not touch at X_BA.
Eigen::Matrix<double, Eigen::Dynamic, 6> ConstraintJacobian(const ContactPair& pair,
                                                            const ContactFormation& cf,
                                                            const Eigen::Isometry3d& X_BA);

/// Degrees of freedom of `cf` at X_BA.
/// @throws InputError when a PC of `cf` does not touch at X_BA.
DegreesOfFreedom ComputeDof(const ContactPair& pair, const ContactFormation& cf,
                            const Eigen::Isometry3d& X_BA);

}  // namespace cfplan
