#pragma once
/// @file
/// Guarded motions (DESIGN.md, "Contact-state graph", steps 1 and 3): A translates, or rotates
/// about an axis, along a motion that keeps its current contacts until a new contact appears.
/// The stop is found exactly, by the contact-event searches the sampler uses for its ranges
/// (paper §3.1 find_angle_range for rotations, §3.2 find_trans_range for translations).

#include <memory>
#include <optional>
#include <vector>

#include <Eigen/Geometry>

#include "cfplan/core/contact.h"
#include "cfplan/core/contact_pair.h"
#include "cfplan/core/identification.h"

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
  /// Length of the translation [model units] (or angle [rad] of a rotation), > 0.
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

/// A one-parameter rigid motion of A, in B's frame: a translation along a unit direction, or a
/// rotation about an axis (right-handed about the direction).
struct RigidMotion {
  /// Translation or rotation.
  enum class Kind { kTranslation, kRotation };
  Kind kind = Kind::kTranslation;
  /// Unit direction of the translation, or of the rotation axis, in B.
  Eigen::Vector3d direction_B = Eigen::Vector3d::UnitX();
  /// A point of the rotation axis, in B (unused for a translation).
  Eigen::Vector3d point_B = Eigen::Vector3d::Zero();

  /// A translation along unit v_B.
  static RigidMotion Translation(const Eigen::Vector3d& v_B);
  /// A rotation about the axis through c_B with unit direction r_B.
  static RigidMotion Rotation(const Eigen::Vector3d& r_B, const Eigen::Vector3d& c_B);
  /// The same motion in the opposite sense.
  RigidMotion Reversed() const;
  /// A's pose after moving from X_BA by `amount` (a length [model units] for a translation, an
  /// angle [rad] for a rotation).
  Eigen::Isometry3d Apply(const Eigen::Isometry3d& X_BA, double amount) const;
};

/// The event-free range of a motion: amounts in [lo, hi] (lo <= 0 <= hi) cause no new contact.
struct MotionRange {
  double lo = 0.0;
  double hi = 0.0;
};

/// A guarded motion that reached a new contact.
struct GuardedContact {
  /// Pose at the contact event.
  Eigen::Isometry3d X_BA = Eigen::Isometry3d::Identity();
  /// Amount moved in total (length or angle), > 0.
  double amount = 0.0;
  /// Contact identification at X_BA: a CF other than the start's that holds every PC of the
  /// start's CF or raises it (a PC whose elements contain the PC's elements).
  Identification identified;
};

/// Distance from a configuration to the nearest contact that is not part of its CF.
struct ContactClearance {
  /// The smallest distance [model units] between an element of A and an element of B that are
  /// not both in the closure of one PC of the CF (vertex to face, face to vertex, edge to edge,
  /// over the closed elements); +infinity when there is no such pair.
  double distance = 0.0;
  /// The two elements at that distance (unset, index -1, when there is none).
  ElementRef a, b;
  /// Their closest points, in B.
  Eigen::Vector3d p_A_B = Eigen::Vector3d::Zero();
  Eigen::Vector3d p_B = Eigen::Vector3d::Zero();
};

/// Options of FreeMotions.
struct FreeMotionOptions {
  /// Besides the free-translation basis (both senses), propose the free part of each face normal
  /// of B (toward the face) and of A (away from the face), when at least this fraction of the
  /// normal is free (dimensionless, in (0, 1]).
  double min_free_fraction = 0.2;
  /// Propose rotations about exact axes (the contact normals, contact lines, the elements' edge
  /// directions at point contacts, lines through two point contacts).
  bool rotations = true;
};
using FreeMotionParams [[deprecated("use FreeMotionOptions")]] = FreeMotionOptions;

/// The guarded motions of one pair: the sampler's exact contact-event searches with the element
/// tables built once. Every method is const and safe to call from several threads at once.
class GuardedMotions {
 public:
  /// @param pair must outlive this object.
  explicit GuardedMotions(const ContactPair& pair);
  ~GuardedMotions();
  GuardedMotions(const GuardedMotions&) = delete;
  GuardedMotions& operator=(const GuardedMotions&) = delete;

  /// The pair.
  const ContactPair& pair() const { return *pair_; }

  /// Motions that keep every PC of `cf` at X_BA exactly (not only to first order): translations
  /// along the free-translation basis and the free parts of the faces' normals, and rotations
  /// about axes that pass through each point contact and lie along each line contact whose
  /// normal is not parallel to the axis. Each motion is listed in both senses, in a fixed order;
  /// directions closer than the angular tolerance are listed once.
  /// @returns none when a PC of `cf` does not touch at X_BA.
  std::vector<RigidMotion> FreeMotions(const ContactFormation& cf, const Eigen::Isometry3d& X_BA,
                                       const FreeMotionOptions& options = {}) const;

  /// The axis point for a rotation about unit direction r_B that keeps every PC of `cf` at X_BA
  /// exactly: on the line through every point contact, along every line contact, with planes
  /// whose normal is parallel to r_B unconstrained (then the centroid of the contact points).
  /// @returns std::nullopt when no such axis exists (or a PC does not touch).
  std::optional<Eigen::Vector3d> ExactAxisPoint(const ContactFormation& cf,
                                                const Eigen::Isometry3d& X_BA,
                                                const Eigen::Vector3d& r_B) const;

  /// The event-free range of `motion` from X_BA (a valid configuration of `cf`), clamped to
  /// [-limit, limit]: translations are bounded by every contact event (vertex reaching a face,
  /// edge reaching an edge, anywhere), rotations by every event except those that only move a
  /// boundary of a PC's region across a convex edge (the sampler's find_angle_range with the CF's
  /// PCs as anchors; with `pass_convex_rims`, translations skip those events too, which is right
  /// only while the PCs' regions keep a common point with the moving part, e.g. a short slide).
  /// @param limit > 0: a length for a translation, an angle [rad] for a rotation.
  MotionRange FreeRange(const ContactFormation& cf, const Eigen::Isometry3d& X_BA,
                        const RigidMotion& motion, double limit,
                        bool pass_convex_rims = false) const;

  /// Moves A from X_BA along `motion` (positive sense) to the first contact event that changes
  /// the CF: events that leave the identified CF as it was (a region boundary sliding over a
  /// convex edge) are passed, up to `max_events` events in all.
  /// @returns the stop when identification there finds another CF that holds or raises every PC
  ///          of `cf` (GuardedContact::identified), with no local penetration;
  ///          std::nullopt when no event occurs within `limit`, the motion is blocked at its start,
  ///          a PC is lost, or a degenerate contact or penetration appears first.
  std::optional<GuardedContact> MoveToContact(const ContactFormation& cf,
                                              const Eigen::Isometry3d& X_BA,
                                              const RigidMotion& motion, double limit,
                                              int max_events = 8) const;

  /// The nearest pair of elements of A and B at X_BA that could touch without being part of a
  /// PC of `cf` (the distance a seed keeps from the boundary of its CF).
  ContactClearance NearestOtherContact(const ContactFormation& cf,
                                       const Eigen::Isometry3d& X_BA) const;

  /// Internal: the element tables (defined in sampling/src), for the seed search.
  struct Tables;
  const Tables& internal_tables() const { return *tables_; }

 private:
  const ContactPair* pair_;
  std::unique_ptr<Tables> tables_;
};

}  // namespace cfplan
