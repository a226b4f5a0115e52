#pragma once
/// @file
/// Guarded motions (DESIGN.md, "Contact-state graph", step 1): A translates along a direction that
/// keeps its current contacts until a new contact appears. The stop is found exactly, by the same
/// contact-event search the sampler uses for its translation ranges (paper §3.2, find_trans_range).

#include <optional>
#include <vector>

#include <Eigen/Geometry>

#include "cfplan/core/contact.h"
#include "cfplan/core/contact_pair.h"

namespace cfplan {

/// An orthonormal basis of the pure translations that keep every PC of `cf` at X_BA (the
/// complement of the span of the contact normals; rank as in ComputeDof): three axes for the
/// empty CF, none when the CF allows no translation.
/// @throws InputError when a PC of `cf` does not touch at X_BA.
std::vector<Eigen::Vector3d> FreeTranslationDirections(const ContactPair& pair,
                                                       const ContactFormation& cf,
                                                       const Eigen::Isometry3d& X_BA);

/// Where a guarded translation stopped.
struct GuardedStop {
  /// Pose at the first contact event.
  Eigen::Isometry3d X_BA = Eigen::Isometry3d::Identity();
  /// Length of the translation [model units], > 0.
  double distance = 0.0;
};

/// Translates A from X_BA along unit direction v_B (which should keep the PCs of `cf`, e.g. one of
/// FreeTranslationDirections) to the first contact event within max_distance: a vertex of one part
/// reaching a face of the other or two edges meeting, anywhere (none skipped). X_BA must be a valid
/// configuration of `cf` for the stop to be free of penetration.
/// @returns the stop, or std::nullopt when no event occurs within max_distance (or the first one
///          is at the start).
/// @throws InputError when v_B is not a unit vector, max_distance <= 0 or an element of `cf`
///         does not exist.
std::optional<GuardedStop> GuardedTranslation(const ContactPair& pair, const ContactFormation& cf,
                                              const Eigen::Isometry3d& X_BA,
                                              const Eigen::Vector3d& v_B, double max_distance);

}  // namespace cfplan
