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
/// roots: [{pose: [...]}, {pose: [...], cf: "..."}]   # optional: further contact-state graph roots
/// tolerance: {contact: 1e-9, import: 1e-5, angle: 1e-9}  # relative to the bbox diagonal; rad
/// ```
/// Mesh paths are relative to the scenario file. Unknown keys and bad values are errors that name
/// the file, the line and the key path (e.g. `goal.pose[3]`).

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "cfplan/core/contact.h"
#include "cfplan/core/contact_pair.h"
#include "cfplan/core/tolerances.h"

namespace cfplan {

/// One part of a scenario: its mesh and where the mesh sits in the part's frame.
struct ScenarioPart {
  /// Absolute, normalised path of the mesh file.
  std::string mesh;
  /// Pose X_PM applied to the mesh's coordinates at load (identity by default).
  Eigen::Isometry3d X_PM = Eigen::Isometry3d::Identity();
  /// Uniform scale applied to the mesh's coordinates at import (unit conversion), > 0.
  double scale = 1.0;
};

/// A start or goal state: a pose of A in B and/or a CF; either may be absent.
struct ScenarioState {
  /// Pose ^B T_A, when given.
  std::optional<Eigen::Isometry3d> X_BA;
  /// Contact formation, when given (indices are checked against the parts by
  /// ScenarioContactPair, not by LoadScenario).
  std::optional<ContactFormation> cf;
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
  /// `roots`: further poses the contact-state graph grows from (each with a pose, and a CF
  /// when given), in file order.
  std::vector<ScenarioState> roots;
  /// `tolerance.contact`: contact tolerance relative to the larger bounding-box diagonal, > 0.
  double relative_contact_tolerance = kDefaultRelativeContactTolerance;
  /// `tolerance.import`: import tolerance relative to each mesh's bounding-box diagonal, > 0.
  double relative_import_tolerance = kDefaultRelativeImportTolerance;
  /// `tolerance.angle`: angular tolerance [rad], > 0.
  double angular_tolerance = kDefaultAngularTolerance;
};

/// Loads and validates a scenario file. Mesh files must exist (they are not imported here).
/// @throws InputError naming the file, line and key path for an unreadable file, a YAML syntax
///         error, an unknown or missing key, a wrong type, a bad pose (length, non-numeric,
///         non-finite, non-unit quaternion), a non-positive tolerance or scale, a missing mesh
///         file or a malformed CF.
Scenario LoadScenario(const std::string& path);

/// The same from YAML text. @param path names the text in messages; relative mesh paths are
/// resolved against its directory.
Scenario ParseScenario(const std::string& yaml_text, const std::string& path);

/// Imports both meshes (import tolerance, scale, part pose) and builds the ContactPair with the
/// scenario's contact and angular tolerances; checks the start/goal CFs' indices against the parts.
/// @throws InputError from mesh import (naming the mesh file) or for a CF index out of range.
ContactPair ScenarioContactPair(const Scenario& scenario);

}  // namespace cfplan
