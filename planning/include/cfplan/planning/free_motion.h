#pragma once
/// @file
/// Motions without contact (DESIGN.md, "Planning"): guarded motions that join a pose without
/// contact to the first contact (the one guarded approach and the one guarded move a compliant
/// plan may make), and the free motions a non-compliant plan falls back on (straight, or
/// through an escape point of a free pose). Every pose of these motions except the end in
/// contact has no contact and no overlap anywhere (PlanFreePath).

#include <optional>
#include <vector>

#include <Eigen/Geometry>

#include "cfplan/core/contact.h"
#include "cfplan/core/contact_pair.h"
#include "cfplan/planning/compliant_path.h"

namespace cfplan {

/// A straight guarded translation from a pose without contact to its first contact.
struct FirstContact {
  /// The pose without contact the motion starts from.
  Eigen::Isometry3d X_free = Eigen::Isometry3d::Identity();
  /// The first contact: a globally valid configuration of `cf`.
  Eigen::Isometry3d X_contact = Eigen::Isometry3d::Identity();
  /// The CF identified at X_contact, non-empty.
  ContactFormation cf;
  /// Unit direction of the translation from X_free to X_contact, in B.
  Eigen::Vector3d v_B = Eigen::Vector3d::Zero();
  /// Length of the translation [model units], > 0.
  double distance = 0.0;
};

/// Guarded translations from X_free (no contact, no overlap) along the directions towards
/// `X_towards` (A's bounding-box centre to its place there), B's axes and A's axes at X_free
/// (both signs, duplicates within kDirectionDuplicateCosine dropped) to the first contact event
/// (GuardedTranslation: exact), within A's and B's diagonals together. Only stops that contact
/// identification finds to be globally valid configurations of a non-empty CF, and whose straight
/// path from X_free is free before the stop (PlanFreePath at `resolution`), are kept; nearest to
/// `X_towards` (PoseMetric) first. Deterministic (no randomness).
/// @throws InputError when X_free is not rigid or the resolution is not positive.
std::vector<FirstContact> GuardedContacts(const ContactPair& pair, const Eigen::Isometry3d& X_free,
                                          const Eigen::Isometry3d& X_towards,
                                          const PathResolution& resolution);

/// Escape points of a pose without contact: the pose translated along each axis of B and of A
/// (both signs) as far as nothing is met (A's and B's diagonals together when nothing is, else
/// half way to the first contact, by GuardedTranslation: exact); points closer than one
/// translation step of `resolution` are dropped. E.g. a peg seated with clearance in a through
/// hole escapes above the hole on its axis.
std::vector<Eigen::Isometry3d> EscapePoints(const ContactPair& pair, const Eigen::Isometry3d& X,
                                            const PathResolution& resolution);

/// A free motion and its corners.
struct FreeMotion {
  /// The poses after the departure pose, the arrival last; consecutive ones within the
  /// resolution.
  std::vector<Eigen::Isometry3d> poses;
  /// Indices in `poses` of the escape point passed through (empty for the straight motion).
  std::vector<int> corners;
};

/// The free motion from X_depart (in contact or not; not judged) to X_arrive (no contact): the
/// straight path (PlanFreePath), else through one of `escapes` (two straight paths), nearest to
/// X_depart first.
/// @returns the motion, or std::nullopt when none of them is free.
std::optional<FreeMotion> PlanFreeMotion(const ContactPair& pair, const Eigen::Isometry3d& X_depart,
                                         const Eigen::Isometry3d& X_arrive,
                                         const std::vector<Eigen::Isometry3d>& escapes,
                                         const CompliantPathOptions& options);

}  // namespace cfplan
