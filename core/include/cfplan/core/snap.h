#pragma once
/// @file
/// Snapping a pose onto the contact formation it almost has: how a user starts from printed
/// dimensions when the mesh stores float32 coordinates (binary STL), or from a pose typed to a few
/// decimals.

#include <optional>
#include <string>

#include <Eigen/Geometry>

#include "cfplan/core/contact.h"
#include "cfplan/core/contact_pair.h"

namespace cfplan {

/// A pose moved onto a CF.
struct SnapResult {
  /// The snapped pose: `cf` holds there, with no penetration (identification and the local
  /// penetration test at the pair's own tolerance).
  Eigen::Isometry3d X_BA = Eigen::Isometry3d::Identity();
  /// The CF the pose almost had: what identification finds with the contact tolerance widened
  /// to the snap distance.
  ContactFormation cf;
  /// The largest displacement of a vertex of A [model units].
  double moved = 0.0;
};

/// Moves X_BA onto the CF that holds within `distance` of it: the CF identified with the contact
/// tolerance widened to `distance`, reached by projection onto its contact equations
/// (ProjectOntoContactFormation).
/// @param distance [model units], > 0 and below 1 % of the pair's scale.
/// @returns the snapped pose, or std::nullopt with `why` set (when non-null) when no contact lies
///          within the distance, or the pose cannot be moved onto that CF without penetrating.
/// @throws InputError for a distance out of range or a pose that is not rigid.
std::optional<SnapResult> SnapToContact(const ContactPair& pair, const Eigen::Isometry3d& X_BA,
                                        double distance, std::string* why = nullptr);

}  // namespace cfplan
