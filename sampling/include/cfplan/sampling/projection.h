#pragma once
/// @file
/// Projection onto the constraint manifold of a CF (beyond Ji & Xiao 2000): Gauss-Newton on the
/// stacked contact constraints, used by the sampler for CFs of three or more PCs and usable on its
/// own to turn an approximate pose into one that satisfies a CF's contact equations exactly.

#include <optional>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "cfplan/core/contact.h"
#include "cfplan/core/contact_pair.h"

namespace cfplan {

/// Stacked contact-constraint residuals of `cf` at X_BA, in model units: per v-f/f-v PC the
/// signed distance of the vertex to the face's plane; per e-f/f-e the distances of the edge's
/// two ends to the face's plane; per f-f the distances of three spanning vertices of A's face to
/// B's face's plane; per e-e-c the signed distance between the two edge lines.
/// @pre every element index of `cf` is valid for the pair.
Eigen::VectorXd ContactConstraintResiduals(const ContactPair& pair, const ContactFormation& cf,
                                           const Eigen::Isometry3d& X_BA);

/// Moves X_BA onto the constraint manifold of `cf` (minimum-norm Gauss-Newton steps on se(3)
/// about A's bounding-box centre) until every residual is below 1e-2 contact tolerances.
/// Only the contact equations are enforced: whether the PCs hold as regions and whether there
/// is penetration must be checked separately (CheckConfiguration).
/// @returns the projected pose, or std::nullopt when Gauss-Newton does not converge.
std::optional<Eigen::Isometry3d> ProjectOntoContactFormation(const ContactPair& pair,
                                                             const ContactFormation& cf,
                                                             const Eigen::Isometry3d& X_BA);

}  // namespace cfplan
