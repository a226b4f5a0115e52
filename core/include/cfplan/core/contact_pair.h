#pragma once
/// @file
/// The two parts of a contact query — the moving part A and the fixed part B — with the
/// tolerances and precomputed acceleration data shared by every query on them.

#include <memory>

#include "cfplan/core/polyhedron.h"
#include "cfplan/core/tolerances.h"

namespace cfplan {

/// Options for building a ContactPair.
struct ContactPairOptions {
  /// Contact length tolerance relative to the larger bounding-box diagonal of A and B.
  double relative_contact_tolerance = kDefaultRelativeContactTolerance;
  /// Angular tolerance [rad].
  double angular_tolerance = kDefaultAngularTolerance;
};
using ContactPairParams [[deprecated("use ContactPairOptions")]] = ContactPairOptions;

/// A moving polyhedron A and a fixed polyhedron B. Every query takes the pose X_BA of A in B and
/// evaluates geometry in B's frame. Move-only (it owns collision acceleration structures).
class ContactPair {
 public:
  /// @param moving part A, in its own frame.
  /// @param fixed part B, in its own frame (the world frame of every query).
  ContactPair(Polyhedron moving, Polyhedron fixed, const ContactPairOptions& options = {});
  ~ContactPair();
  ContactPair(ContactPair&&) noexcept;
  ContactPair& operator=(ContactPair&&) noexcept;
  ContactPair(const ContactPair&) = delete;
  ContactPair& operator=(const ContactPair&) = delete;

  /// Part A.
  const Polyhedron& moving() const { return moving_; }
  /// Part B.
  const Polyhedron& fixed() const { return fixed_; }
  /// Absolute tolerances for this pair (length scaled by the larger bbox diagonal).
  const Tolerances& tolerances() const { return tolerances_; }

  /// Opaque collision data (FCL BVH models), built once at construction. Internal use.
  struct CollisionData;
  const CollisionData& collision_data() const { return *collision_; }

 private:
  Polyhedron moving_;
  Polyhedron fixed_;
  Tolerances tolerances_;
  std::unique_ptr<CollisionData> collision_;
};

}  // namespace cfplan
