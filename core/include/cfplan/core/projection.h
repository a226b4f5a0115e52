#pragma once
/// @file
/// Projection onto the constraint manifold of a CF (beyond Ji & Xiao 2000): Gauss-Newton on the
/// stacked contact constraints of the one contact model (contact_constraints.h), with their
/// analytic Jacobian. Turns an approximate pose into one that satisfies a CF's contact equations
/// exactly; used by the sampler for CFs of three or more PCs, by the seed search, the compliant
/// local paths and `--snap`.

#include <optional>

#include <Eigen/Geometry>

#include "cfplan/core/contact.h"
#include "cfplan/core/contact_pair.h"

namespace cfplan {

/// Projection stops when every constraint residual is below this times the contact tolerance.
inline constexpr double kProjectionResidualFactor = 1e-2;

/// Moves X_BA onto the constraint manifold of `cf` (minimum-norm Gauss-Newton steps on se(3)
/// about A's bounding-box centre) until every residual is below kProjectionResidualFactor
/// contact tolerances. Only the contact equations are enforced: whether the PCs hold as regions
/// and whether there is penetration must be checked separately (CheckConfiguration).
/// @returns the projected pose, or std::nullopt when Gauss-Newton does not converge.
/// @throws InputError when a PC of `cf` names an element out of range.
std::optional<Eigen::Isometry3d> ProjectOntoContactFormation(const ContactPair& pair,
                                                             const ContactFormation& cf,
                                                             const Eigen::Isometry3d& X_BA);

/// X_BA moved by the twist xi = (v, ω · scale) about the point o_B (in B): rotation by |ω| about
/// ω through o_B, then translation by v. Re-orthonormalised.
Eigen::Isometry3d ApplyTwist(const Eigen::Isometry3d& X_BA, const Eigen::Matrix<double, 6, 1>& xi,
                             const Eigen::Vector3d& o_B, double scale);

}  // namespace cfplan
