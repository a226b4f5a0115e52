// `cfplan inspect MESH`: the elements of an imported mesh (counts, faces with their edges and
// normals, edge convexity, vertices, bounding box).

#include <sstream>

#include "cfplan/core/input_file.h"
#include "cfplan/core/mesh_import.h"
#include "cfplan/core/polyhedron.h"
#include "cli_common.h"
#include "command_registry.h"

namespace cfplan::app {
namespace {

nlohmann::json VectorJson(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

template <typename Index>
nlohmann::json IndexListJson(const std::vector<Index>& indices) {
  nlohmann::json list = nlohmann::json::array();
  for (Index i : indices) list.push_back(i.value());
  return list;
}

std::string VectorText(const Eigen::Vector3d& v) {
  std::ostringstream out;
  out << "(" << v.x() << ", " << v.y() << ", " << v.z() << ")";
  return out.str();
}

class InspectCommand final : public Command {
 public:
  void Configure(CLI::App& app) override {
    app.add_option("MESH", mesh_, "Mesh file (OBJ, STL, OFF, PLY)")->required();
    AddRealOption(app, "--import-tolerance", &import_options_.relative_tolerance,
                  "Weld/coplanarity tolerance relative to the bounding-box diagonal",
                  {0.0, kMaxRelativeImportTolerance, true, true});
    AddRealOption(app, "--scale", &import_options_.scale, "Uniform scale applied at import",
                  {kMinPartScale, kMaxPartScale});
    AddOutputOptions(app, &output_);
  }

  int Run(const CommonOptions& common) override {
    OutputTransaction outputs;
    StagedFile* out = StageOutput(outputs, output_.out, "--out");
    if (common.max_file_bytes) import_options_.max_file_bytes = *common.max_file_bytes;
    CheckInputFile(mesh_, import_options_.max_file_bytes, "mesh file");
    const Polyhedron P = LoadPolyhedron(mesh_, import_options_);
    int convex_edges = 0;
    for (const Edge& e : P.edges()) convex_edges += e.convex ? 1 : 0;
    const Eigen::AlignedBox3d& box = P.bounding_box();

    nlohmann::json document;
    document["mesh"] = mesh_;
    document["counts"] = {{"vertices", P.num_vertices()},
                          {"edges", P.num_edges()},
                          {"faces", P.num_faces()},
                          {"convex_edges", convex_edges},
                          {"concave_edges", P.num_edges() - convex_edges},
                          {"hole_loops", P.num_hole_loops()}};
    document["genus"] = P.genus();
    document["volume"] = P.volume();
    document["bounding_box"] = {
        {"min", VectorJson(box.min())}, {"max", VectorJson(box.max())}, {"diagonal", P.diagonal()}};
    nlohmann::json vertices = nlohmann::json::array();
    for (const Vertex& v : P.vertices()) {
      vertices.push_back({{"p", VectorJson(v.p_P)},
                          {"n", VectorJson(v.n_P)},
                          {"edges", IndexListJson(v.edges)},
                          {"faces", IndexListJson(v.faces)}});
    }
    nlohmann::json edges = nlohmann::json::array();
    for (const Edge& e : P.edges()) {
      edges.push_back({{"v0", e.v0.value()},
                       {"v1", e.v1.value()},
                       {"left", e.left.value()},
                       {"right", e.right.value()},
                       {"convex", e.convex},
                       {"length", e.length},
                       {"n", VectorJson(e.n_P)}});
    }
    nlohmann::json faces = nlohmann::json::array();
    for (const Face& f : P.faces()) {
      nlohmann::json loops = nlohmann::json::array();
      for (const auto& loop : f.loops) loops.push_back(IndexListJson(loop));
      faces.push_back({{"n", VectorJson(f.n_P)},
                       {"offset", f.offset},
                       {"area", f.area},
                       {"edges", IndexListJson(f.edges)},
                       {"loops", loops}});
    }
    document["vertices"] = vertices;
    document["edges"] = edges;
    document["faces"] = faces;

    std::ostringstream text;
    text << "mesh: " << mesh_ << "\n"
         << "vertices " << P.num_vertices() << ", edges " << P.num_edges() << " (convex "
         << convex_edges << ", concave " << P.num_edges() - convex_edges << "), faces "
         << P.num_faces() << ", hole loops " << P.num_hole_loops() << ", genus " << P.genus()
         << "\n"
         << "volume " << P.volume() << "\n"
         << "bounding box " << VectorText(box.min()) << " - " << VectorText(box.max())
         << ", diagonal " << P.diagonal() << "\n"
         << "faces:\n";
    for (int i = 0; i < P.num_faces(); ++i) {
      const Face& f = P.faces()[i];
      text << "  f" << i << ": n " << VectorText(f.n_P) << ", area " << f.area << ", edges";
      for (EdgeIndex e : f.edges) text << " e" << e.value();
      if (f.loops.size() > 1) text << ", holes " << f.loops.size() - 1;
      text << "\n";
    }
    text << "edges:\n";
    for (int i = 0; i < P.num_edges(); ++i) {
      const Edge& e = P.edges()[i];
      text << "  e" << i << ": v" << e.v0.value() << "-v" << e.v1.value() << ", faces f"
           << e.left.value() << " f" << e.right.value() << ", " << (e.convex ? "convex" : "concave")
           << ", length " << e.length << "\n";
    }
    Emit(output_, outputs, out, document, text.str());
    return kExitSuccess;
  }

 private:
  std::string mesh_;
  ImportOptions import_options_;
  OutputOptions output_;
};

}  // namespace
}  // namespace cfplan::app

CFPLAN_REGISTER_COMMAND(cfplan::app::InspectCommand, "inspect",
                        "Show the elements of a mesh: faces, edges, convexity, bounding box")
