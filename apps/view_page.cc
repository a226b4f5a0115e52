#include "view_page.h"

#include <algorithm>
#include <filesystem>
#include <utility>
#include <vector>

#include "cfplan/core/error.h"
#include "cfplan/core/pose.h"
#include "cli_common.h"
#include "viewer_assets.h"

namespace cfplan::app {
namespace {

using nlohmann::json;

json PartJson(const Polyhedron& P) {
  json vertices = json::array();
  for (const Vertex& v : P.vertices()) {
    for (int k = 0; k < 3; ++k) vertices.push_back(v.p_P[k]);
  }
  json faces = json::array();
  json normals = json::array();
  for (const Face& f : P.faces()) {
    json triangles = json::array();
    for (const auto& t : f.triangles) {
      for (const VertexIndex v : t) triangles.push_back(v.value());
    }
    faces.push_back(triangles);
    for (int k = 0; k < 3; ++k) normals.push_back(f.n_P[k]);
  }
  json edges = json::array();
  json convex = json::array();
  for (const Edge& e : P.edges()) {
    edges.push_back(e.v0.value());
    edges.push_back(e.v1.value());
    convex.push_back(e.convex);
  }
  return {{"name", std::filesystem::path(P.name()).filename().string()},
          {"vertices", vertices},
          {"faces", faces},
          {"normals", normals},
          {"edges", edges},
          {"convex", convex}};
}

std::string FileName(const std::string& path) {
  return std::filesystem::path(path).filename().string();
}

json FramesJson(const std::vector<ViewFrame>& frames) {
  json out = json::array();
  for (const ViewFrame& f : frames) out.push_back({{"cf", f.cf}, {"pose", PoseJson(f.X_BA)}});
  return out;
}

json GraphJson(const ViewGraph& graph) {
  json nodes = json::array();
  for (const ViewGraphNode& n : graph.nodes) {
    nodes.push_back({{"cf", n.seed.cf},
                     {"types", n.types},
                     {"dof", {n.dof.total, n.dof.translational, n.dof.rotational}},
                     {"seed", PoseJson(n.seed.X_BA)},
                     {"goal", n.goal}});
  }
  json edges = json::array();
  for (const ViewGraphEdge& e : graph.edges) edges.push_back({e.parent, e.child, e.kind});
  return {{"file", FileName(graph.path)}, {"nodes", nodes}, {"edges", edges}};
}

// The page template with each `{{NAME}}` replaced by `values` (one pass over the template, so
// inserted text is never searched).
std::string FillTemplate(std::string_view page,
                         const std::vector<std::pair<std::string, std::string_view>>& values) {
  std::string out;
  std::size_t at = 0;
  while (true) {
    const std::size_t open = page.find("{{", at);
    if (open == std::string_view::npos) break;
    const std::size_t close = page.find("}}", open);
    CFPLAN_DEMAND(close != std::string_view::npos, "viewer page: unclosed placeholder");
    const std::string_view name = page.substr(open + 2, close - open - 2);
    const auto value =
        std::find_if(values.begin(), values.end(), [&](const auto& v) { return v.first == name; });
    CFPLAN_DEMAND(value != values.end(), "viewer page: unknown placeholder ", name);
    out.append(page.substr(at, open - at));
    out.append(value->second);
    at = close + 2;
  }
  out.append(page.substr(at));
  return out;
}

std::string EscapeHtml(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '&': out += "&amp;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

}  // namespace

json ViewerSceneJson(const Scenario& scenario, const ContactPair& pair,
                     const ViewContent& content) {
  json scene = {
      {"scenario", {{"name", scenario.name}, {"units", scenario.units}, {"path", scenario.path}}},
      {"parts", {{"A", PartJson(pair.moving())}, {"B", PartJson(pair.fixed())}}},
      {"pose", PoseJson(content.X_BA)},
      {"plan", nullptr},
      {"graph", nullptr},
      {"samples", nullptr}};
  if (content.plan) {
    scene["plan"] = {{"file", FileName(content.plan->path)},
                     {"cf_sequence", content.plan->cf_sequence},
                     {"frames", FramesJson(content.plan->frames)}};
  }
  if (content.graph) scene["graph"] = GraphJson(*content.graph);
  if (content.samples) {
    json poses = json::array();
    for (const Eigen::Isometry3d& X : content.samples->poses) poses.push_back(PoseJson(X));
    scene["samples"] = {
        {"file", FileName(content.samples->path)}, {"cf", content.samples->cf}, {"poses", poses}};
  }
  return scene;
}

std::string ViewerHtml(const json& scene, const std::string& title) {
  std::string data = scene.dump();
  // In a <script> element "</" could end it early; "<\/" is the same JSON string.
  for (std::size_t at = data.find("</"); at != std::string::npos; at = data.find("</", at + 3)) {
    data.replace(at, 2, "<\\/");
  }
  const std::string escaped_title = EscapeHtml(title);
  CFPLAN_DEMAND(ViewerVendorLicences().find("--") == std::string_view::npos,
                "the licences go in an HTML comment");
  return FillTemplate(ViewerPage(), {{"TITLE", escaped_title},
                                     {"LICENCES", ViewerVendorLicences()},
                                     {"STYLE", ViewerStyle()},
                                     {"VENDOR", ViewerVendorScript()},
                                     {"SCENE", data},
                                     {"SCRIPT", ViewerScript()}});
}

}  // namespace cfplan::app
