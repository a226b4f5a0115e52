#include "test_utilities/model_fixtures.h"

#include "cfplan/core/primitives.h"

#include <algorithm>
#include <filesystem>

#include "cfplan/core/mesh_generators.h"
#include "cfplan/core/mesh_import.h"

namespace cfplan {
namespace testing {

namespace {
std::filesystem::path ModelsDir() { return std::filesystem::path(CFPLAN_DATA_DIR) / "models"; }
}  // namespace

std::string ModelPath(const std::string& name) { return (ModelsDir() / name).string(); }

Polyhedron LoadModel(const std::string& name) { return LoadPolyhedron(ModelPath(name)); }

std::vector<std::string> AllModelNames() {
  std::vector<std::string> names;
  const std::filesystem::path root = ModelsDir();
  for (const auto& entry : std::filesystem::recursive_directory_iterator(root)) {
    if (!entry.is_regular_file()) continue;
    std::string extension = entry.path().extension().string();
    std::transform(extension.begin(), extension.end(), extension.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (extension == ".obj" || extension == ".stl" || extension == ".off" || extension == ".ply") {
      names.push_back(std::filesystem::relative(entry.path(), root).generic_string());
    }
  }
  std::sort(names.begin(), names.end());
  return names;
}

Polyhedron MakeBox(const Eigen::Vector3d& size, const Eigen::Vector3d& center) {
  return cfplan::MakeBox(size, center);
}

Polyhedron MakePrism(const std::vector<Eigen::Vector2d>& profile_xz, double depth,
                     const std::string& name) {
  return cfplan::MakePrism(profile_xz, depth, name);
}

Polyhedron Icosphere(int frequency, double radius) {
  const TriangleSoup soup = GenerateIcosphere(frequency, radius);
  return PolyhedronFromTriangles(soup.points, soup.triangles, "icosphere");
}

Polyhedron Torus(int major, int minor, double major_radius, double minor_radius) {
  const TriangleSoup soup = GenerateTorus(major, minor, major_radius, minor_radius);
  return PolyhedronFromTriangles(soup.points, soup.triangles, "torus");
}

}  // namespace testing
}  // namespace cfplan
