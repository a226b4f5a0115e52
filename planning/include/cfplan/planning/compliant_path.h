#pragma once
/// @file
/// Compliant local paths (DESIGN.md, "Planning"): a straight motion on SE(3) between two
/// configurations of a contact formation C, every intermediate configuration projected onto C's
/// contact equations and judged by the same predicates as CheckConfiguration, at a stated
/// resolution. Either end may instead be a configuration of a more constrained neighbour C' of C
/// (a configuration on C's boundary), which is how a motion enters or leaves C.

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "cfplan/core/contact.h"
#include "cfplan/core/contact_pair.h"
#include "cfplan/planning/planning_tolerances.h"

namespace cfplan {

/// Largest step between consecutive waypoints of a local path.
struct PathResolution {
  /// Largest translation of A's reference point (its bounding-box centre) [model units], > 0.
  double max_translation_step = 0.0;
  /// Largest rotation angle [rad], > 0.
  double max_rotation_step = 0.0;
};

/// The default resolution for a pair: translation `relative` × A's bounding-box diagonal,
/// rotation that length / A's bounding radius (half its diagonal).
/// @param relative > 0. @throws InputError when it is not.
PathResolution DefaultPathResolution(const ContactPair& pair,
                                     double relative = kDefaultRelativePathResolution);

/// The metric and interpolation of SE(3) used by the planner. Poses are X_BA; a pose is
/// represented by the position p_BC of A's reference point C (the bounding-box centre of A) and
/// the rotation R_BA. Translation is interpolated linearly on p_BC, rotation by slerp.
class PoseMetric {
 public:
  /// Takes A's reference point and bounding radius from `pair.moving()`.
  explicit PoseMetric(const ContactPair& pair);

  /// |p_BC(X) - p_BC(Y)| [model units].
  double TranslationDistance(const Eigen::Isometry3d& X, const Eigen::Isometry3d& Y) const;
  /// Angle of R_X^T R_Y [rad], in [0, pi].
  double RotationDistance(const Eigen::Isometry3d& X, const Eigen::Isometry3d& Y) const;
  /// TranslationDistance + bounding_radius × RotationDistance [model units]: the planner's
  /// distance (nearest neighbours, shortest paths).
  double Distance(const Eigen::Isometry3d& X, const Eigen::Isometry3d& Y) const;
  /// The pose at parameter t in [0, 1] between X (t = 0) and Y (t = 1).
  Eigen::Isometry3d Interpolate(const Eigen::Isometry3d& X, const Eigen::Isometry3d& Y,
                                double t) const;
  /// True when the step X -> Y is within `resolution` (both translation and rotation).
  bool WithinResolution(const Eigen::Isometry3d& X, const Eigen::Isometry3d& Y,
                        const PathResolution& resolution) const;
  /// Number of equal steps that keep X -> Y within `resolution`, >= 1; saturates at INT_MAX
  /// (a resolution absurdly fine for the distance; callers such as `cfplan plan` reject those).
  int StepsNeeded(const Eigen::Isometry3d& X, const Eigen::Isometry3d& Y,
                  const PathResolution& resolution) const;
  /// Half of A's bounding-box diagonal [model units]: the rotation weight of Distance.
  double bounding_radius() const { return bounding_radius_; }

 private:
  Eigen::Vector3d p_AC_;
  double bounding_radius_ = 1.0;
};

/// Options of a compliant local path.
struct CompliantPathOptions {
  /// Resolution; a zero field is replaced by DefaultPathResolution(pair)'s.
  PathResolution resolution;
  /// Halvings of a too-long step between projected waypoints before failing, >= 0.
  int max_subdivision_depth = kDefaultMaxSubdivisionDepth;
  /// Also require every configuration to be globally valid (A and B overlap nowhere).
  bool check_global = true;
  /// Also judge the midpoint of every step (interpolated, projected onto the CF, or onto the
  /// neighbour CF of an end the step touches): the path is certified at half its resolution, so
  /// that a thin overlap between two valid waypoints (a corner passing a rim) is not missed.
  bool check_midpoints = true;
};

/// A local path to check: from X_start to X_end inside `cf`.
struct CompliantPathRequest {
  /// The CF C the path moves in; at least one PC.
  ContactFormation cf;
  /// First configuration.
  Eigen::Isometry3d X_start = Eigen::Isometry3d::Identity();
  /// The CF X_start satisfies: C (when absent) or a more constrained neighbour of C.
  std::optional<ContactFormation> start_cf;
  /// Last configuration.
  Eigen::Isometry3d X_end = Eigen::Isometry3d::Identity();
  /// The CF X_end satisfies: C (when absent) or a more constrained neighbour of C.
  std::optional<ContactFormation> end_cf;
};

/// Outcome of a local path check.
enum class CompliantPathStatus {
  kOk,                ///< every waypoint is valid and consecutive ones are within the resolution
  kEndpointInvalid,   ///< an end is not a valid configuration of its CF, or off C's equations
  kProjectionFailed,  ///< an intermediate pose could not be projected onto C's equations
  kInvalid,           ///< a projected intermediate configuration is not a valid one of C
  kStepTooLarge,      ///< projected waypoints stayed apart beyond the resolution after halving
};

/// "ok", "endpoint-invalid", "projection-failed", "invalid", "step-too-large".
const char* CompliantPathStatusName(CompliantPathStatus status);

/// The waypoints of a local path, or where it failed.
struct CompliantPathResult {
  CompliantPathStatus status = CompliantPathStatus::kOk;
  /// Waypoints from X_start to X_end inclusive on success (X_start, projected intermediates,
  /// X_end); on failure, those before the first failure.
  std::vector<Eigen::Isometry3d> waypoints;
  /// On failure: index, in the uniform interpolation 0..steps, of the first configuration that
  /// failed (0 or steps for an endpoint; for a failed halving, the step's end index); -1 on
  /// success.
  int failure_index = -1;
  /// Number of uniform interpolation steps (before halving).
  int steps = 0;
  /// Configurations projected and judged.
  int checks = 0;
  /// Why it failed (names the CF, the index and the predicate); "" on success.
  std::string message;
  bool ok() const { return status == CompliantPathStatus::kOk; }
};

/// Checks the compliant local path of `request` (DESIGN.md, "Planning"): the straight SE(3)
/// interpolation (PoseMetric) from X_start to X_end in StepsNeeded equal steps (at least two
/// when both ends are configurations of other CFs, so that one waypoint is of C); each
/// intermediate pose is projected onto C's contact equations (ProjectOntoContactFormation) and
/// judged by IsValidConfiguration for C. When two consecutive projected waypoints are farther
/// apart than the resolution, the step is halved (the midpoint projected and judged) up to
/// `max_subdivision_depth` times. The ends are judged by CheckConfiguration for their own CF
/// and must satisfy C's contact equations.
/// @throws InputError when the CF is empty, a pose is not rigid or an option is out of range.
/// @returns the waypoints or the first failure, as a value.
CompliantPathResult PlanCompliantPath(const ContactPair& pair, const CompliantPathRequest& request,
                                      const CompliantPathOptions& options = {});

/// Checks a free local path: the straight SE(3) interpolation (PoseMetric) from X_start to X_end
/// in StepsNeeded equal steps, every configuration after X_start (X_end included) without any
/// contact and with no overlap anywhere (IsValidConfiguration for the empty CF, globally). No
/// projection; halving never applies (steps are exact). X_start (typically a configuration in
/// contact that the motion leaves) is not judged: the caller has.
/// @throws InputError when a pose is not rigid or the resolution is not positive.
CompliantPathResult PlanFreePath(const ContactPair& pair, const Eigen::Isometry3d& X_start,
                                 const Eigen::Isometry3d& X_end,
                                 const CompliantPathOptions& options = {});

}  // namespace cfplan
