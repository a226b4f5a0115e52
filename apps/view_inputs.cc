#include "view_inputs.h"

#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "cfplan/core/error.h"
#include "cfplan/core/identification.h"
#include "cfplan/core/pose.h"

namespace cfplan::app {
namespace {

using nlohmann::json;

// A JSON document read from a file, with accessors whose errors name the file and key path.
class JsonFile {
 public:
  explicit JsonFile(const std::string& path) : path_(path) {
    std::ifstream in(path, std::ios::binary);
    CFPLAN_THROW_UNLESS(in.good(), path, ": cannot open the file");
    std::ostringstream text;
    text << in.rdbuf();
    try {
      document_ = json::parse(text.str());
    } catch (const json::parse_error& e) {
      throw InputError(internal::StrCat(path, ": not valid JSON: ", e.what()));
    }
    CFPLAN_THROW_UNLESS(document_.is_object(), path, ": the document is not a JSON object");
  }

  const json& root() const { return document_; }

  // `value[key]`, which must exist and have the JSON type `type` (e.g. json::value_t::array).
  const json& At(const json& value, const std::string& key, const std::string& where,
                 json::value_t type) const {
    const std::string name = where.empty() ? key : where + "." + key;
    CFPLAN_THROW_UNLESS(value.is_object() && value.contains(key), path_, ": ", name,
                        ": missing key");
    const json& item = value.at(key);
    const bool number = type == json::value_t::number_float;
    CFPLAN_THROW_UNLESS(number ? item.is_number() : item.type() == type, path_, ": ", name,
                        ": expected ", number ? "a number" : json(type).type_name(), ", got ",
                        item.type_name());
    return item;
  }

  std::string String(const json& value, const std::string& key, const std::string& where) const {
    return At(value, key, where, json::value_t::string).get<std::string>();
  }

  int Integer(const json& value, const std::string& key, const std::string& where) const {
    const json& item = At(value, key, where, json::value_t::number_float);
    const std::string name = where.empty() ? key : where + "." + key;
    CFPLAN_THROW_UNLESS(item.is_number_integer(), path_, ": ", name, ": expected an integer");
    return item.get<int>();
  }

  Eigen::Isometry3d Pose(const json& value, const std::string& name) const {
    CFPLAN_THROW_UNLESS(value.is_array() && value.size() == 7, path_, ": ", name,
                        ": expected a pose [x, y, z, qw, qx, qy, qz] (7 numbers)");
    PoseArray numbers{};
    for (int i = 0; i < 7; ++i) {
      CFPLAN_THROW_UNLESS(value[i].is_number(), path_, ": ", name, "[", i, "]: expected a number");
      numbers[i] = value[i].get<double>();
    }
    try {
      return PoseFromArray(numbers, name);
    } catch (const InputError& e) {
      throw InputError(internal::StrCat(path_, ": ", e.what()));
    }
  }

  // The CF text at `name`, parsed against the parts and checked to hold at X_BA.
  // With check_holds false only the elements are checked.
  std::string HoldingCf(const std::string& text, const std::string& name, const ContactPair& pair,
                        const Eigen::Isometry3d& X_BA, const std::string& pose_name,
                        bool check_holds = true) const {
    ContactFormation cf;
    try {
      cf = ContactFormation::Parse(text, &pair.moving(), &pair.fixed());
    } catch (const InputError& e) {
      throw InputError(internal::StrCat(path_, ": ", name, ": ", e.what(),
                                        " (a file made for another scenario's meshes?)"));
    }
    for (const PrincipalContact& pc : cf.pcs()) {
      if (!check_holds) break;
      CFPLAN_THROW_UNLESS(PrincipalContactHolds(pair, pc, X_BA), path_, ": ", name, ": PC ",
                          pc.ToString(), " of '", text, "' does not hold at ", pose_name,
                          " with these meshes (a file made for another scenario's meshes?)");
    }
    return cf.ToString();
  }

 private:
  std::string path_;
  json document_;
};

std::string Indexed(const std::string& key, std::size_t i) {
  return internal::StrCat(key, "[", i, "]");
}

}  // namespace

ViewPlan ReadViewPlan(const std::string& path, const ContactPair& pair) {
  const JsonFile file(path);
  ViewPlan plan;
  plan.path = path;
  // The dense path when the file has one, else the waypoints (each within the resolution).
  const std::string key = file.root().contains("path") ? "path" : "waypoints";
  const json& waypoints = file.At(file.root(), key, "", json::value_t::array);
  CFPLAN_THROW_UNLESS(!waypoints.empty(), path, ": ", key, ": the plan has no configurations");
  for (std::size_t i = 0; i < waypoints.size(); ++i) {
    const std::string name = Indexed(key, i);
    ViewFrame frame;
    frame.X_BA =
        file.Pose(file.At(waypoints[i], "pose", name, json::value_t::array), name + ".pose");
    frame.cf = file.HoldingCf(file.String(waypoints[i], "cf", name), name + ".cf", pair, frame.X_BA,
                              name + ".pose");
    plan.frames.push_back(frame);
  }
  const json& sequence = file.At(file.root(), "cf_sequence", "", json::value_t::array);
  for (std::size_t i = 0; i < sequence.size(); ++i) {
    CFPLAN_THROW_UNLESS(sequence[i].is_string(), path, ": ", Indexed("cf_sequence", i),
                        ": expected a string");
    plan.cf_sequence.push_back(sequence[i].get<std::string>());
  }
  return plan;
}

ViewGraph ReadViewGraph(const std::string& path, const ContactPair& pair) {
  const JsonFile file(path);
  ViewGraph graph;
  graph.path = path;
  const json& nodes = file.At(file.root(), "nodes", "", json::value_t::array);
  CFPLAN_THROW_UNLESS(!nodes.empty(), path, ": nodes: the graph has no nodes");
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const std::string name = Indexed("nodes", i);
    CFPLAN_THROW_UNLESS(file.Integer(nodes[i], "id", name) == static_cast<int>(i), path, ": ", name,
                        ".id: expected ", i, " (nodes are listed by id)");
    ViewGraphNode node;
    node.seed.X_BA =
        file.Pose(file.At(nodes[i], "seed", name, json::value_t::array), name + ".seed");
    node.seed.cf = file.HoldingCf(file.String(nodes[i], "cf", name), name + ".cf", pair,
                                  node.seed.X_BA, name + ".seed");
    node.types = file.String(nodes[i], "types", name);
    const json& dof = file.At(nodes[i], "dof", name, json::value_t::object);
    node.dof.total = file.Integer(dof, "total", name + ".dof");
    node.dof.translational = file.Integer(dof, "t", name + ".dof");
    node.dof.rotational = file.Integer(dof, "r", name + ".dof");
    node.goal = file.At(nodes[i], "goal", name, json::value_t::boolean).get<bool>();
    graph.nodes.push_back(node);
  }
  const json& edges = file.At(file.root(), "edges", "", json::value_t::array);
  for (std::size_t i = 0; i < edges.size(); ++i) {
    const std::string name = Indexed("edges", i);
    ViewGraphEdge edge;
    edge.parent = file.Integer(edges[i], "parent", name);
    edge.child = file.Integer(edges[i], "child", name);
    edge.kind = file.String(edges[i], "kind", name);
    const int n = static_cast<int>(graph.nodes.size());
    CFPLAN_THROW_UNLESS(edge.parent >= 0 && edge.parent < n && edge.child >= 0 && edge.child < n,
                        path, ": ", name, ": node index out of range [0, ", n, ")");
    graph.edges.push_back(edge);
  }
  return graph;
}

ViewSamples ReadViewSamples(const std::string& path, const ContactPair& pair) {
  const JsonFile file(path);
  ViewSamples samples;
  samples.path = path;
  const std::string cf = file.String(file.root(), "cf", "");
  const json& poses = file.At(file.root(), "samples", "", json::value_t::array);
  // The CF's elements are checked even without samples (it holds at no pose then).
  samples.cf = file.HoldingCf(cf, "cf", pair, Eigen::Isometry3d::Identity(), "", false);
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const std::string name = Indexed("samples", i);
    const Eigen::Isometry3d X_BA = file.Pose(poses[i], name);
    file.HoldingCf(cf, "cf", pair, X_BA, name);
    samples.poses.push_back(X_BA);
  }
  return samples;
}

}  // namespace cfplan::app
