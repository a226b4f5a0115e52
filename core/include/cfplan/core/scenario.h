#pragma once
/// @file
/// Scenario files (DESIGN.md, Interfaces): one YAML file names the two meshes, an optional pose of
/// each part, the start and goal (pose and/or CF) and the tolerances; it drives every command.
///
/// ```yaml
/// name: cube_on_l                 # optional, default: the file's stem
/// description: free text          # optional
/// units: mm                       # optional: m, cm, mm or in (informative)
/// moving: {mesh: ../models/paper/cube.obj, pose: [0,0,0, 1,0,0,0], scale: 1}  # part A
/// fixed:  {mesh: ../models/paper/l_shape.obj}                                # part B
/// start: {pose: [x,y,z, qw,qx,qy,qz], cf: "A.f0-B.f1"}   # pose is ^B T_A; both optional
/// goal:  {pose: [...], cf: "..."}
/// compliant: true                                   # optional: plans stay in contact
/// snap: 1e-6                                        # optional: snap poses within this distance
/// roots: [{pose: [...]}, {pose: [...], cf: "..."}]   # optional: further contact-state graph roots
/// tolerance: {contact: 1e-9, import: 1e-5, angle: 1e-9}  # relative to the bbox diagonal; rad
/// ```
/// Mesh paths are relative to the scenario file. Unknown keys, duplicate keys (at any level),
/// more than one YAML document and bad values are errors that name the file, the line and the key
/// path (e.g. `goal.pose[3]`). Numbers follow number_text.h (the grammar of the CLI's options).
/// Accepted ranges: tolerances in (0, 0.01), scales in [1e-6, 1e6], poses within
/// kMaxPoseDistanceInDiagonals of the other part (checked by ScenarioContactPair, which knows the
/// parts' sizes).

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "cfplan/core/contact.h"
#include "cfplan/core/contact_pair.h"
#include "cfplan/core/input_file.h"
#include "cfplan/core/mesh_import.h"
#include "cfplan/core/tolerances.h"

namespace cfplan {

/// Largest relative contact tolerance accepted (`tolerance.contact`); ContactPair's own limit.
inline constexpr double kMaxRelativeContactTolerance = 1e-2;
/// Largest angular tolerance [rad] accepted (`tolerance.angle`); ContactPair's own limit.
inline constexpr double kMaxAngularTolerance = 1e-2;
/// Largest relative import tolerance accepted (`tolerance.import`, `--import-tolerance`): welding
/// vertices 1% of the diagonal apart already destroys any detail.
inline constexpr double kMaxRelativeImportTolerance = 1e-2;
/// Accepted range of a part's scale (`scale`, `--scale`): unit conversions, not overflows.
inline constexpr double kMinPartScale = 1e-6;
/// Largest part scale accepted.
inline constexpr double kMaxPartScale = 1e6;
/// Largest distance between A's and B's bounding-box centres a pose may give, in units of the
/// larger bounding-box diagonal (and the largest translation of a part's own pose, in units of
/// its mesh's diagonal). At 1e4 diagonals, rounding (1e4 x 2.2e-16) stays far below the default
/// contact tolerance (1e-9 of the diagonal); much further, contacts cannot be decided at all.
inline constexpr double kMaxPoseDistanceInDiagonals = 1e4;

/// One part of a scenario: its mesh and where the mesh sits in the part's frame.
struct ScenarioPart {
  /// Absolute, normalised path of the mesh file.
  std::string mesh;
  /// Pose X_PM applied to the mesh's coordinates at load (identity by default).
  Eigen::Isometry3d X_PM = Eigen::Isometry3d::Identity();
  /// Uniform scale applied to the mesh's coordinates at import (unit conversion), > 0.
  double scale = 1.0;
  /// "file:line:column: key" of the part's pose in the scenario file, for messages; "" when the
  /// file gives no pose.
  std::string pose_where;
};

/// A start or goal state: a pose of A in B and/or a CF; either may be absent.
struct ScenarioState {
  /// Pose ^B T_A, when given.
  std::optional<Eigen::Isometry3d> X_BA;
  /// Contact formation, when given (indices are checked against the parts by
  /// ScenarioContactPair, not by LoadScenario).
  std::optional<ContactFormation> cf;
  /// "file:line:column: key" of the pose in the scenario file, for messages ("" without one).
  std::string pose_where;
  /// "file:line:column: key" of the CF in the scenario file, for messages ("" without one).
  std::string cf_where;
};

/// A loaded scenario file (a plain value).
struct Scenario {
  /// Absolute path of the scenario file.
  std::string path;
  /// `name`, or the file's stem when absent.
  std::string name;
  /// `description`, or "".
  std::string description;
  /// `units` (m, cm, mm or in), or "" when absent.
  std::string units;
  /// Part A, the moving part.
  ScenarioPart moving;
  /// Part B, the fixed part.
  ScenarioPart fixed;
  /// Start state.
  ScenarioState start;
  /// Goal state.
  ScenarioState goal;
  /// `compliant`: plan compliant motions (every segment in contact but one guarded approach and
  /// one guarded move; `cfplan plan --compliant`), false when absent.
  bool compliant = false;
  /// `snap` [model units]: the start and goal poses are snapped onto the CF that holds within
  /// this distance (SnapToContact) by the commands that use them, unless --snap says otherwise;
  /// 0 when absent.
  double snap = 0.0;
  /// "file:line: snap" for messages about the snap distance ("" when absent).
  std::string snap_where;
  /// `roots`: further poses the contact-state graph grows from (each with a pose, and a CF
  /// when given), in file order.
  std::vector<ScenarioState> roots;
  /// `tolerance.contact`: contact tolerance relative to the larger bounding-box diagonal, > 0.
  double relative_contact_tolerance = kDefaultRelativeContactTolerance;
  /// `tolerance.import`: import tolerance relative to each mesh's bounding-box diagonal, > 0.
  double relative_import_tolerance = kDefaultRelativeImportTolerance;
  /// `tolerance.angle`: angular tolerance [rad], > 0.
  double angular_tolerance = kDefaultAngularTolerance;
  /// Size limit of each mesh file [bytes] applied by ScenarioContactPair (from
  /// ScenarioLoadOptions; not a key of the file).
  std::uint64_t max_mesh_file_bytes = ImportOptions{}.max_file_bytes;
};

/// Resource limits of LoadScenario.
struct ScenarioLoadOptions {
  /// Largest scenario file accepted [bytes].
  std::uint64_t max_file_bytes = kDefaultMaxScenarioFileBytes;
  /// Largest mesh file accepted [bytes] (ImportOptions::max_file_bytes of both parts).
  std::uint64_t max_mesh_file_bytes = ImportOptions{}.max_file_bytes;
};
using ScenarioLoadParams [[deprecated("use ScenarioLoadOptions")]] = ScenarioLoadOptions;

/// Loads and validates a scenario file. Mesh files must exist (they are not imported here).
/// @throws InputError naming the file, line and key path for an unreadable file (not a regular
///         file, larger than `options.max_file_bytes`), a YAML syntax error, more than one
///         document, an unknown, duplicate or missing key, a wrong type, a bad pose (length,
///         non-numeric, non-finite, non-unit quaternion), a tolerance or scale out of range, a
///         missing mesh file or a malformed CF.
Scenario LoadScenario(const std::string& path, const ScenarioLoadOptions& options = {});

/// The same from YAML text. @param path names the text in messages; relative mesh paths are
/// resolved against its directory.
Scenario ParseScenario(const std::string& yaml_text, const std::string& path);

/// Imports both meshes (import tolerance, scale, part pose, size limit) and builds the
/// ContactPair with the scenario's contact and angular tolerances; checks the start/goal CFs'
/// indices against the parts and the part, start and goal poses with CheckPoseRange.
/// @throws InputError from mesh import (naming the mesh file), for a CF index out of range or a
///         pose out of range (naming the file, line and key).
ContactPair ScenarioContactPair(const Scenario& scenario);

/// Checks that a pose of A in B keeps A within kMaxPoseDistanceInDiagonals (times the larger
/// bounding-box diagonal) of B, measured between the bounding-box centres, where contacts can
/// still be decided. Every pose that enters cfplan (scenario keys, CLI options) is checked.
/// @param what names the pose in messages (an option, or "file:line:col: start.pose").
/// @throws InputError naming `what`, the distance and the limit.
void CheckPoseRange(const ContactPair& pair, const Eigen::Isometry3d& X_BA,
                    const std::string& what);

}  // namespace cfplan
