#include "cfplan/core/scenario.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <initializer_list>
#include <limits>
#include <sstream>
#include <utility>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "cfplan/core/error.h"
#include "cfplan/core/input_file.h"
#include "cfplan/core/logging.h"
#include "cfplan/core/mesh_import.h"
#include "cfplan/core/number_text.h"
#include "cfplan/core/pose.h"
#include "scenario_structure.h"

namespace cfplan {
namespace {

namespace fs = std::filesystem;

// Where a node is: "file:line:column" (1-based), or "file" when the node has no mark.
std::string Where(const std::string& file, const YAML::Node& node) {
  const YAML::Mark mark = node.Mark();
  if (mark.is_null()) return file;
  return internal::StrCat(file, ":", mark.line + 1, ":", mark.column + 1);
}

// Reads one scenario, keeping the file name for messages.
class ScenarioReader {
 public:
  explicit ScenarioReader(std::string file) : file_(std::move(file)) {
    directory_ = fs::absolute(fs::path(file_)).parent_path();
  }

  Scenario Read(const YAML::Node& root) {
    CFPLAN_THROW_UNLESS(root.IsMap(), Where(file_, root),
                        ": a scenario must be a mapping with keys 'moving' and 'fixed'");
    CheckKeys(root, "",
              {"name", "description", "units", "moving", "fixed", "start", "goal", "roots",
               "compliant", "snap", "tolerance"});
    Scenario scenario;
    scenario.path = fs::absolute(fs::path(file_)).lexically_normal().string();
    scenario.name = root["name"] ? String(root["name"], "name") : fs::path(file_).stem().string();
    if (root["description"]) scenario.description = String(root["description"], "description");
    if (root["units"]) {
      scenario.units = String(root["units"], "units");
      const bool known = scenario.units == "m" || scenario.units == "cm" ||
                         scenario.units == "mm" || scenario.units == "in";
      CFPLAN_THROW_UNLESS(known, Where(file_, root["units"]), ": units: '", scenario.units,
                          "' is not one of m, cm, mm, in");
    }
    scenario.moving = Part(Required(root, "moving", ""), "moving");
    scenario.fixed = Part(Required(root, "fixed", ""), "fixed");
    if (root["start"]) scenario.start = State(root["start"], "start");
    if (root["goal"]) scenario.goal = State(root["goal"], "goal");
    if (root["compliant"]) scenario.compliant = Bool(root["compliant"], "compliant");
    if (root["snap"]) {
      scenario.snap =
          Positive(root["snap"], "snap", std::numeric_limits<double>::max(), " (model units)");
      scenario.snap_where = Where(file_, root["snap"]) + ": snap";
    }
    if (const YAML::Node roots = root["roots"]) scenario.roots = Roots(roots);
    if (const YAML::Node tolerance = root["tolerance"]) {
      CFPLAN_THROW_UNLESS(tolerance.IsMap(), Where(file_, tolerance),
                          ": tolerance: expected a mapping with keys contact, import, angle");
      CheckKeys(tolerance, "tolerance", {"contact", "import", "angle"});
      if (tolerance["contact"]) {
        scenario.relative_contact_tolerance =
            Positive(tolerance["contact"], "tolerance.contact", kMaxRelativeContactTolerance,
                     " (relative to the larger bounding-box diagonal)");
      }
      if (tolerance["import"]) {
        scenario.relative_import_tolerance =
            Positive(tolerance["import"], "tolerance.import", kMaxRelativeImportTolerance,
                     " (relative to each mesh's bounding-box diagonal)");
      }
      if (tolerance["angle"]) {
        scenario.angular_tolerance =
            Positive(tolerance["angle"], "tolerance.angle", kMaxAngularTolerance, " rad");
      }
    }
    return scenario;
  }

 private:
  void CheckKeys(const YAML::Node& map, const std::string& prefix,
                 std::initializer_list<const char*> allowed) const {
    for (const auto& entry : map) {
      const std::string key = entry.first.IsScalar() ? entry.first.Scalar() : "<non-scalar key>";
      bool known = false;
      std::string list;
      for (const char* name : allowed) {
        known = known || key == name;
        list += list.empty() ? name : std::string(", ") + name;
      }
      CFPLAN_THROW_UNLESS(known, Where(file_, entry.first), ": unknown key '", prefix,
                          prefix.empty() ? "" : ".", key, "' (expected one of ", list, ")");
    }
  }

  YAML::Node Required(const YAML::Node& map, const char* key, const std::string& prefix) const {
    const YAML::Node node = map[key];
    CFPLAN_THROW_UNLESS(node, Where(file_, map), ": missing key '",
                        prefix.empty() ? std::string(key) : prefix + "." + key, "'");
    return node;
  }

  std::string String(const YAML::Node& node, const std::string& key) const {
    CFPLAN_THROW_UNLESS(node.IsScalar(), Where(file_, node), ": ", key, ": expected a string");
    return node.Scalar();
  }

  double Number(const YAML::Node& node, const std::string& key) const {
    CFPLAN_THROW_UNLESS(node.IsScalar(), Where(file_, node), ": ", key, ": expected a number");
    // The one number grammar of cfplan (number_text.h), as in the CLI's options.
    return ParseReal(node.Scalar(), Where(file_, node) + ": " + key);
  }

  bool Bool(const YAML::Node& node, const std::string& key) const {
    const bool known = node.IsScalar() && (node.Scalar() == "true" || node.Scalar() == "false");
    CFPLAN_THROW_UNLESS(known, Where(file_, node), ": ", key, ": expected true or false",
                        node.IsScalar() ? ", got '" + node.Scalar() + "'" : "");
    return node.Scalar() == "true";
  }

  // A number in (0, max), the name of its unit or reference after it in messages.
  double Positive(const YAML::Node& node, const std::string& key, double max,
                  const char* unit) const {
    const double value = Number(node, key);
    CFPLAN_THROW_UNLESS(value > 0.0, Where(file_, node), ": ", key, ": ", node.Scalar(),
                        " must be positive");
    CFPLAN_THROW_UNLESS(value < max, Where(file_, node), ": ", key, ": ", node.Scalar(),
                        " is too large: the range is (0, ", CompactNumber(max), ")", unit);
    return value;
  }

  Eigen::Isometry3d Pose(const YAML::Node& node, const std::string& key) const {
    CFPLAN_THROW_UNLESS(node.IsSequence() && node.size() == 7, Where(file_, node), ": ", key,
                        ": expected a list of 7 numbers [x, y, z, qw, qx, qy, qz]",
                        node.IsSequence() ? internal::StrCat(", got ", node.size()) : "");
    PoseArray values;
    for (std::size_t i = 0; i < values.size(); ++i) {
      values[i] = Number(node[i], internal::StrCat(key, "[", i, "]"));
    }
    return PoseFromArray(values, Where(file_, node) + ": " + key);
  }

  ScenarioPart Part(const YAML::Node& node, const std::string& key) const {
    CFPLAN_THROW_UNLESS(node.IsMap(), Where(file_, node), ": ", key,
                        ": expected a mapping with key 'mesh'");
    CheckKeys(node, key, {"mesh", "pose", "scale"});
    ScenarioPart part;
    const YAML::Node mesh = Required(node, "mesh", key);
    const std::string relative = String(mesh, key + ".mesh");
    CFPLAN_THROW_UNLESS(!relative.empty(), Where(file_, mesh), ": ", key, ".mesh: empty path");
    part.mesh = (directory_ / fs::path(relative)).lexically_normal().string();
    std::error_code error;
    CFPLAN_THROW_UNLESS(fs::is_regular_file(part.mesh, error), Where(file_, mesh), ": ", key,
                        ".mesh: no such file '", part.mesh, "'");
    if (node["pose"]) {
      part.X_PM = Pose(node["pose"], key + ".pose");
      part.pose_where = Where(file_, node["pose"]) + ": " + key + ".pose";
    }
    if (const YAML::Node scale = node["scale"]) {
      part.scale = Number(scale, key + ".scale");
      CFPLAN_THROW_UNLESS(part.scale >= kMinPartScale && part.scale <= kMaxPartScale,
                          Where(file_, scale), ": ", key, ".scale: ", scale.Scalar(),
                          " is outside [", CompactNumber(kMinPartScale), ", ",
                          CompactNumber(kMaxPartScale), "]");
    }
    return part;
  }

  ScenarioState State(const YAML::Node& node, const std::string& key) const {
    CFPLAN_THROW_UNLESS(node.IsMap(), Where(file_, node), ": ", key,
                        ": expected a mapping with keys 'pose' and/or 'cf'");
    CheckKeys(node, key, {"pose", "cf"});
    ScenarioState state;
    if (node["pose"]) {
      state.X_BA = Pose(node["pose"], key + ".pose");
      state.pose_where = Where(file_, node["pose"]) + ": " + key + ".pose";
    }
    if (const YAML::Node cf = node["cf"]) {
      const std::string text = String(cf, key + ".cf");
      state.cf_where = Where(file_, cf) + ": " + key + ".cf";
      try {
        state.cf = ContactFormation::Parse(text);
      } catch (const InputError& e) {
        throw InputError(internal::StrCat(Where(file_, cf), ": ", key, ".cf: ", e.what()));
      }
    }
    return state;
  }

  // `roots`: a list of states, each with a pose.
  std::vector<ScenarioState> Roots(const YAML::Node& node) const {
    CFPLAN_THROW_UNLESS(node.IsSequence(), Where(file_, node),
                        ": roots: expected a list of mappings with key 'pose'");
    std::vector<ScenarioState> roots;
    for (std::size_t i = 0; i < node.size(); ++i) {
      const std::string key = internal::StrCat("roots[", i, "]");
      ScenarioState state = State(node[i], key);
      CFPLAN_THROW_UNLESS(state.X_BA.has_value(), Where(file_, node[i]), ": missing key '", key,
                          ".pose'");
      roots.push_back(std::move(state));
    }
    return roots;
  }

  std::string file_;
  fs::path directory_;
};

// The polyhedron with every vertex moved by X; element indices are kept.
Polyhedron Transformed(const Polyhedron& P, const Eigen::Isometry3d& X) {
  std::vector<Eigen::Vector3d> points;
  points.reserve(P.vertices().size());
  for (const Vertex& v : P.vertices()) points.push_back(X * v.p_P);
  std::vector<std::vector<std::vector<int>>> faces;
  faces.reserve(P.faces().size());
  for (const Face& f : P.faces()) {
    std::vector<std::vector<int>> loops;
    for (const auto& loop : f.loops) loops.emplace_back(loop.begin(), loop.end());
    faces.push_back(std::move(loops));
  }
  return Polyhedron::FromPolygons(points, faces, P.name());
}

// A part's pose moves its mesh by at most kMaxPoseDistanceInDiagonals of the mesh's diagonal.
void CheckPartPoseRange(const ScenarioPart& part, const Polyhedron& P, const char* key) {
  const Eigen::Vector3d centre = P.bounding_box().center();
  const double moved = (part.X_PM * centre - centre).stableNorm();
  const double limit = kMaxPoseDistanceInDiagonals * P.diagonal();
  CFPLAN_THROW_UNLESS(moved <= limit, part.pose_where.empty() ? key : part.pose_where,
                      ": moves the mesh by ", CompactNumber(moved), ", more than ",
                      CompactNumber(kMaxPoseDistanceInDiagonals), " x its bounding-box diagonal (",
                      CompactNumber(P.diagonal()),
                      "); coordinates that large lose the contact tolerance to rounding");
}

Polyhedron LoadPart(const ScenarioPart& part, const Scenario& scenario, const char* key) {
  ImportOptions options;
  options.relative_tolerance = scenario.relative_import_tolerance;
  options.scale = part.scale;
  options.max_file_bytes = scenario.max_mesh_file_bytes;
  CheckInputFile(part.mesh, options.max_file_bytes, std::string(key) + ".mesh");
  Polyhedron P = LoadPolyhedron(part.mesh, options);
  if (!part.X_PM.isApprox(Eigen::Isometry3d::Identity(), 0.0)) {
    CheckPartPoseRange(part, P, key);
    P = Transformed(P, part.X_PM);
  }
  return P;
}

void CheckCfIndices(const Scenario& scenario, const ScenarioState& state, const char* key,
                    const Polyhedron& A, const Polyhedron& B) {
  if (!state.cf) return;
  try {
    ContactFormation::Parse(state.cf->ToString(), &A, &B);
  } catch (const InputError& e) {
    throw InputError(internal::StrCat(
        state.cf_where.empty() ? scenario.path + ": " + key + ".cf" : state.cf_where, ": ",
        e.what()));
  }
}

void CheckStatePose(const ContactPair& pair, const Scenario& scenario, const ScenarioState& state,
                    const char* key) {
  if (!state.X_BA) return;
  CheckPoseRange(
      pair, *state.X_BA,
      state.pose_where.empty() ? scenario.path + ": " + key + ".pose" : state.pose_where);
}

}  // namespace

Scenario ParseScenario(const std::string& yaml_text, const std::string& path) {
  YAML::Node root;
  try {
    internal::CheckScenarioStructure(yaml_text, path);
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw InputError(internal::StrCat(path, ":", e.mark.line + 1, ":", e.mark.column + 1,
                                      ": YAML syntax error: ", e.msg));
  }
  Scenario scenario = ScenarioReader(path).Read(root);
  Logger().debug("scenario {}: moving {}, fixed {}", scenario.path, scenario.moving.mesh,
                 scenario.fixed.mesh);
  return scenario;
}

Scenario LoadScenario(const std::string& path, const ScenarioLoadOptions& options) {
  const std::string text = ReadInputFile(path, options.max_file_bytes, "scenario file");
  Scenario scenario = ParseScenario(text, path);
  scenario.max_mesh_file_bytes = options.max_mesh_file_bytes;
  return scenario;
}

ContactPair ScenarioContactPair(const Scenario& scenario) {
  Polyhedron A = LoadPart(scenario.moving, scenario, "moving");
  Polyhedron B = LoadPart(scenario.fixed, scenario, "fixed");
  CheckCfIndices(scenario, scenario.start, "start", A, B);
  CheckCfIndices(scenario, scenario.goal, "goal", A, B);
  for (std::size_t i = 0; i < scenario.roots.size(); ++i) {
    CheckCfIndices(scenario, scenario.roots[i], internal::StrCat("roots[", i, "]").c_str(), A, B);
  }
  ContactPairOptions options;
  options.relative_contact_tolerance = scenario.relative_contact_tolerance;
  options.angular_tolerance = scenario.angular_tolerance;
  ContactPair pair(std::move(A), std::move(B), options);
  CheckStatePose(pair, scenario, scenario.start, "start");
  CheckStatePose(pair, scenario, scenario.goal, "goal");
  return pair;
}

void CheckPoseRange(const ContactPair& pair, const Eigen::Isometry3d& X_BA,
                    const std::string& what) {
  const Eigen::Vector3d c_A = X_BA * pair.moving().bounding_box().center();
  const double distance = (c_A - pair.fixed().bounding_box().center()).stableNorm();
  const double diagonal = std::max(pair.moving().diagonal(), pair.fixed().diagonal());
  const double limit = kMaxPoseDistanceInDiagonals * diagonal;
  CFPLAN_THROW_UNLESS(distance <= limit, what, ": puts A ", CompactNumber(distance),
                      " from B (between the bounding-box centres), more than ",
                      CompactNumber(kMaxPoseDistanceInDiagonals),
                      " x the larger bounding-box diagonal (", CompactNumber(diagonal),
                      "); contacts cannot be decided that far out");
}

}  // namespace cfplan
