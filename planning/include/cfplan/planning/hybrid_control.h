#pragma once
/// @file
/// The natural and artificial constraints of hybrid force/position control for one CF at one
/// configuration (Mason 1981; Raibert & Craig 1981), from the one contact model
/// (ContactConstraintJacobian, core/contact_constraints.h): the constrained directions are the
/// contact-constraint rows, each a unit wrench (the contact normal n applied at the contact
/// point p); the free directions are the twists those rows leave free (their null space). A
/// controller regulates force along the former and position along the latter, so it follows a
/// compliant motion under position error. Everything is expressed in B's frame about one
/// reference point of A.

#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "cfplan/core/contact.h"
#include "cfplan/core/contact_pair.h"
#include "cfplan/core/dof.h"

namespace cfplan {

/// Constrained and free directions of a CF at a configuration.
struct HybridControlDirections {
  /// The reference point o_B of every wrench and twist: A's bounding-box centre at the
  /// configuration, in B [model units].
  Eigen::Vector3d o_B = Eigen::Vector3d::Zero();
  /// One row per scalar contact constraint (ConstraintsOf order): the wrench (f, m) = (n, (p -
  /// o_B) × n) of a unit force along the constraint's normal n at its point p, in B; the same
  /// row gives the constraint's rate d residual = row · (v, ω) under a twist of A about o_B.
  /// Rows may be dependent (e.g. four points of one face): `rank` counts the independent ones.
  Eigen::Matrix<double, Eigen::Dynamic, 6> constrained;
  /// Rank of `constrained` (singular values above kHybridRankTolerance times the largest, with
  /// the moment columns divided by A's bounding radius).
  int rank = 0;
  /// A basis of the free twists (v, ω) of A about o_B, in B [v: model units, ω: rad, for one
  /// unit of motion], 6 - rank rows, orthonormal under |v|² + (r_A |ω|)², r_A A's bounding radius:
  /// `constrained` × twist = 0 for each.
  Eigen::Matrix<double, Eigen::Dynamic, 6> free;
  /// Degrees of freedom: 6 - rank, split as ComputeDof (translational: free pure translations).
  DegreesOfFreedom dof;
};

/// The constrained and free directions of `cf` at X_BA (see HybridControlDirections).
/// @pre the PCs of `cf` touch at X_BA (e.g. a valid configuration of `cf`, or of a more
///      constrained neighbour on its boundary).
/// @throws InputError when `cf` is empty, X_BA is not rigid, or a PC names an element out of
///         range.
HybridControlDirections ComputeHybridControlDirections(const ContactPair& pair,
                                                       const ContactFormation& cf,
                                                       const Eigen::Isometry3d& X_BA);

}  // namespace cfplan
