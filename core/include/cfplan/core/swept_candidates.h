#pragma once
/// @file
/// The broad phase of a one-parameter motion of A: the element pairs of A and B that can meet
/// while A rotates about a fixed axis by at most an angle, or translates along a fixed direction
/// by at most a distance, from a pose. Found by descending the parts' triangle hierarchies with
/// each node of A swept by the motion, so the cost follows the elements near A's path, not the
/// parts' sizes. The contact-event searches of the sampler use it on large parts.

#include <vector>

#include <Eigen/Geometry>

#include "cfplan/core/contact_pair.h"

namespace cfplan {

/// A's motion from X_BA for the broad phase, in B's frame.
struct SweptMotion {
  enum class Kind { kRotation, kTranslation };
  Kind kind = Kind::kTranslation;
  /// Unit rotation axis, or unit translation direction.
  Eigen::Vector3d direction_B = Eigen::Vector3d::UnitX();
  /// A point of the rotation axis (unused for translations).
  Eigen::Vector3d point_B = Eigen::Vector3d::Zero();
  /// The largest |angle| (radians, at most pi) or |distance| the motion reaches either way.
  double window = 0.0;
};

/// The elements of each part that can meet the other part during a SweptMotion, each listed
/// once (in the order the descent finds them): a superset of the elements of every pair that
/// can meet.
struct SweptCandidates {
  std::vector<int> vertices_A, edges_A, faces_A;
  std::vector<int> vertices_B, edges_B, faces_B;
  void Clear();
};

/// Fills `out` with the elements of A (at X_BA, moved by `motion`) and of B that come within
/// `reach` of the other part at some parameter in [-window, window]: the elements of the
/// triangles in the leaf pairs whose boxes, A's swept by the motion, come within `reach` (for a
/// rotation, also the boxes' bands about the axis, which no rotation changes, must overlap).
/// Gives up, returning false with `out` incomplete, after `max_box_tests` tests of a pair of
/// boxes (for a caller that would rather try every element pair than pay more).
bool FindSweptCandidates(const ContactPair& pair, const Eigen::Isometry3d& X_BA,
                         const SweptMotion& motion, double reach, double max_box_tests,
                         SweptCandidates* out);

}  // namespace cfplan
