// Mesh import: reads a polygon soup (mesh_reader.cc), triangulates its polygons, welds, groups
// triangles by plane, merges each group into faces, cleans the loops and snaps vertices onto the
// face planes (mesh_*.cc), then builds the Polyhedron.

#include "cfplan/core/mesh_import.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <spdlog/spdlog.h>

#include "cfplan/core/error.h"
#include "cfplan/core/logging.h"
#include "cfplan/core/predicates.h"
#include "cfplan/core/tolerances.h"
#include "cfplan/core/triangulation.h"
#include "mesh_import_internal.h"
#include "mesh_reader.h"

namespace cfplan {
namespace {

using Vector3 = Eigen::Vector3d;
using internal::MergedFace;
using internal::TriangleMesh;

std::string DescribePoint(const Vector3& p) {
  return internal::StrCat("(", p.x(), ", ", p.y(), ", ", p.z(), ")");
}

// Triangles of the file's polygons, in file order (each polygon triangulated in its own plane).
std::vector<std::array<int, 3>> TriangulateSoup(const internal::PolygonSoup& soup,
                                                const std::string& path) {
  std::vector<std::array<int, 3>> triangles;
  triangles.reserve(soup.polygons.size());
  for (std::size_t f = 0; f < soup.polygons.size(); ++f) {
    const std::vector<int>& polygon = soup.polygons[f];
    if (polygon.size() == 3) {
      triangles.push_back({polygon[0], polygon[1], polygon[2]});
      continue;
    }
    const Vector3 newell = NewellVector(soup.points, polygon, soup.points[polygon[0]]);
    CFPLAN_THROW_UNLESS(newell.norm() > 0.0, path, ": zero-area face: polygon ", f,
                        " of the file has no area");
    const auto [u, w] = PlaneBasis(newell.normalized());
    std::vector<Eigen::Vector2d> loop;
    for (int i : polygon) loop.emplace_back(soup.points[i].dot(u), soup.points[i].dot(w));
    try {
      for (const auto& t : TriangulatePolygon({loop})) {
        triangles.push_back({polygon[t[0]], polygon[t[1]], polygon[t[2]]});
      }
    } catch (const InputError& e) {
      throw InputError(internal::StrCat(path, ": polygon ", f, " of the file (", polygon.size(),
                                        " corners) cannot be triangulated: ", e.what()));
    }
  }
  return triangles;
}

// Renumbers the soup's points in order of first use by its polygons (the documented vertex
// order; unused points are dropped).
internal::PolygonSoup RenumberByFirstUse(internal::PolygonSoup soup) {
  std::vector<int> index_of(soup.points.size(), -1);
  std::vector<Vector3> points;
  points.reserve(soup.points.size());
  for (std::vector<int>& polygon : soup.polygons) {
    for (int& i : polygon) {
      if (index_of[i] < 0) {
        index_of[i] = static_cast<int>(points.size());
        points.push_back(soup.points[i]);
      }
      i = index_of[i];
    }
  }
  soup.points = std::move(points);
  return soup;
}

class Importer {
 public:
  Importer(TriangleMesh mesh, bool drop_degenerate)
      : mesh_(std::move(mesh)), welded_(mesh_.vertices), drop_degenerate_(drop_degenerate) {}

  Polyhedron Run() {
    ComputeTriangleGeometry();
    std::vector<std::vector<int>> singles(mesh_.triangles.size());
    for (std::size_t t = 0; t < singles.size(); ++t) singles[t] = {static_cast<int>(t)};
    atoms_ = internal::GroupByPlane(mesh_, singles, kRelativeImportAtomTolerance * mesh_.diagonal);
    internal::PlaneGroups groups = internal::GroupByPlane(mesh_, atoms_.members, mesh_.tolerance);
    std::vector<double> residuals = BuildFaces(groups);
    const int failed = FallBackToAtoms(residuals, &groups);
    if (failed > 0) {
      Logger().debug(
          "Import '{}': {} faces could not be made planar within the tolerance; their "
          "groups fall back to their atoms",
          mesh_.name, failed);
      mesh_.vertices = welded_;
      BuildFaces(groups);
    }
    return Finish();
  }

 private:
  void ComputeTriangleGeometry() {
    if (drop_degenerate_) DropDegenerateTriangles();
    const int n = static_cast<int>(mesh_.triangles.size());
    mesh_.normals.resize(n);
    mesh_.areas.resize(n);
    for (int t = 0; t < n; ++t) {
      const auto& tri = mesh_.triangles[t];
      const Vector3& a = mesh_.vertices[tri[0]];
      const Vector3& b = mesh_.vertices[tri[1]];
      const Vector3& c = mesh_.vertices[tri[2]];
      CFPLAN_THROW_UNLESS(tri[0] != tri[1] && tri[1] != tri[2] && tri[2] != tri[0], mesh_.name,
                          ": zero-area triangle ", t, ": two of its corners coincide at ",
                          DescribePoint(tri[0] == tri[1] ? a : c), " (within the weld tolerance ",
                          mesh_.tolerance, ")");
      const Vector3 cross = (b - a).cross(c - a);
      const double height = Height(tri);
      CFPLAN_THROW_UNLESS(height > mesh_.tolerance, mesh_.name, ": zero-area triangle ", t,
                          " with corners ", DescribePoint(a), ", ", DescribePoint(b), ", ",
                          DescribePoint(c), " (height ", height, " <= tolerance ", mesh_.tolerance,
                          ")");
      mesh_.areas[t] = 0.5 * cross.norm();
      mesh_.normals[t] = cross.normalized();
    }
  }

  // Height of a triangle over its longest side (0 when two corners coincide).
  double Height(const std::array<int, 3>& tri) const {
    const Vector3& a = mesh_.vertices[tri[0]];
    const Vector3& b = mesh_.vertices[tri[1]];
    const Vector3& c = mesh_.vertices[tri[2]];
    const double longest = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
    return longest > 0.0 ? (b - a).cross(c - a).norm() / longest : 0.0;
  }

  void DropDegenerateTriangles() {
    std::vector<std::array<int, 3>> kept;
    for (const auto& tri : mesh_.triangles) {
      if (Height(tri) > mesh_.tolerance) kept.push_back(tri);
    }
    Logger().debug("Import '{}': dropped {} degenerate triangles", mesh_.name,
                   mesh_.triangles.size() - kept.size());
    CFPLAN_THROW_UNLESS(!kept.empty(), mesh_.name, ": every triangle has zero area");
    mesh_.triangles = std::move(kept);
  }

  // Merges, orders, simplifies and snaps the faces of `groups`; returns per face its residual.
  std::vector<double> BuildFaces(const internal::PlaneGroups& groups) {
    faces_.clear();
    std::vector<Eigen::Vector2d> scratch;
    for (std::size_t g = 0; g < groups.members.size(); ++g) {
      internal::MergeGroup(mesh_, groups.members[g], groups.planes[g], static_cast<int>(g),
                           &scratch, &faces_);
    }
    OrderFacesAsInFile();
    kept_ = internal::SimplifyLoops(mesh_, &faces_);
    return internal::SnapToPlanes(kept_, &faces_, &mesh_);
  }

  // Replaces every group with a face left non-planar by its atoms (each atom a group).
  // @returns the number of failed faces.
  int FallBackToAtoms(const std::vector<double>& residuals, internal::PlaneGroups* groups) const {
    int failed = 0;
    std::vector<bool> group_failed(groups->members.size(), false);
    for (std::size_t f = 0; f < faces_.size(); ++f) {
      if (residuals[f] <= kRelativeImportSnapFailure * mesh_.diagonal) continue;
      ++failed;
      group_failed[faces_[f].group] = true;
    }
    if (failed == 0) return 0;
    internal::PlaneGroups kept;
    for (std::size_t g = 0; g < groups->members.size(); ++g) {
      const std::vector<int> atoms = group_failed[g] ? groups->units[g] : std::vector<int>{};
      if (!group_failed[g]) {
        kept.members.push_back(std::move(groups->members[g]));
        kept.planes.push_back(groups->planes[g]);
        kept.units.push_back(std::move(groups->units[g]));
      }
      for (int a : atoms) {
        kept.members.push_back(atoms_.members[a]);
        kept.planes.push_back(atoms_.planes[a]);
        kept.units.push_back({a});
      }
    }
    *groups = std::move(kept);
    return failed;
  }

  // Numbers faces in file order: by their first triangle (then by smallest vertex, which is
  // also in file order, for a face no triangle centroid fell in).
  void OrderFacesAsInFile() {
    auto key = [](const MergedFace& face) {
      const internal::Loop& outer = face.loops[0];
      return std::make_pair(
          face.first_triangle < 0 ? std::numeric_limits<int>::max() : face.first_triangle,
          *std::min_element(outer.begin(), outer.end()));
    };
    std::stable_sort(faces_.begin(), faces_.end(),
                     [&](const MergedFace& a, const MergedFace& b) { return key(a) < key(b); });
  }

  Polyhedron Finish() const {
    std::vector<Vector3> points;
    std::vector<std::vector<std::vector<int>>> faces;
    std::vector<int> index_of(mesh_.vertices.size(), -1);
    for (std::size_t v = 0; v < mesh_.vertices.size(); ++v) {
      if (!kept_[v]) continue;
      index_of[v] = static_cast<int>(points.size());
      points.push_back(mesh_.vertices[v]);
    }
    std::vector<Vector3> normals;
    for (const MergedFace& face : faces_) {
      std::vector<std::vector<int>> loops;
      for (const internal::Loop& loop : face.loops) {
        std::vector<int> mapped;
        for (int v : loop) mapped.push_back(index_of[v]);
        loops.push_back(std::move(mapped));
      }
      faces.push_back(std::move(loops));
      normals.push_back(face.normal);
    }
    internal::ThrowIfSelfIntersecting(points, faces, normals, mesh_.name, mesh_.tolerance);
    Polyhedron result = Polyhedron::FromPolygons(points, faces, mesh_.name);
    Logger().debug("Imported '{}': {} triangles -> {} faces, {} edges, {} vertices", mesh_.name,
                   mesh_.triangles.size(), result.num_faces(), result.num_edges(),
                   result.num_vertices());
    return result;
  }

  TriangleMesh mesh_;
  std::vector<Vector3> welded_;  // Vertex positions before snapping.
  bool drop_degenerate_;
  internal::PlaneGroups atoms_;  // Groups of triangles coplanar to rounding.
  std::vector<MergedFace> faces_;
  std::vector<bool> kept_;
};

}  // namespace

Polyhedron PolyhedronFromTriangles(const std::vector<Eigen::Vector3d>& points,
                                   const std::vector<std::array<int, 3>>& triangles,
                                   const std::string& name, const ImportOptions& options) {
  CFPLAN_THROW_UNLESS(std::isfinite(options.scale) && options.scale > 0.0, name,
                      ": import scale must be finite and > 0, got ", options.scale);
  CFPLAN_THROW_UNLESS(std::isfinite(options.relative_tolerance) && options.relative_tolerance > 0.0,
                      name, ": import relative tolerance must be finite and > 0, got ",
                      options.relative_tolerance);
  CFPLAN_THROW_UNLESS(!triangles.empty(), name, ": the mesh has no triangles");
  std::vector<bool> used(points.size(), false);
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    for (int i : triangles[t]) {
      CFPLAN_THROW_UNLESS(i >= 0 && i < static_cast<int>(points.size()), name, ": triangle ", t,
                          " refers to vertex ", i, ", but there are ", points.size(), " vertices");
      used[i] = true;
    }
  }
  std::vector<Vector3> scaled(points.size());
  Eigen::AlignedBox3d box;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!used[i]) continue;
    CFPLAN_THROW_UNLESS(points[i].allFinite(), name, ": non-finite coordinate in vertex ", i, " ",
                        DescribePoint(points[i]));
    scaled[i] = options.scale * points[i];
    box.extend(scaled[i]);
  }
  const double diagonal = box.diagonal().norm();
  CFPLAN_THROW_UNLESS(std::isfinite(diagonal), name,
                      ": non-finite bounding box (coordinates too large: the diagonal overflows)");
  CFPLAN_THROW_UNLESS(diagonal > 0.0, name, ": fewer than 4 vertices: all vertices coincide");
  TriangleMesh mesh;
  mesh.name = name;
  mesh.diagonal = diagonal;
  mesh.tolerance = options.relative_tolerance * diagonal;
  const std::vector<int> map =
      internal::Weld(scaled, used, box.min(), mesh.tolerance, &mesh.vertices);
  CFPLAN_THROW_UNLESS(mesh.vertices.size() >= 4, name, ": fewer than 4 vertices (",
                      mesh.vertices.size(), " distinct after welding at ", mesh.tolerance, " = ",
                      options.relative_tolerance, " x the bounding-box diagonal ", diagonal, ")");
  mesh.triangles.reserve(triangles.size());
  for (const auto& t : triangles) mesh.triangles.push_back({map[t[0]], map[t[1]], map[t[2]]});
  Importer importer(std::move(mesh), options.drop_degenerate_triangles);
  return importer.Run();
}

Polyhedron LoadPolyhedron(const std::string& path, const ImportOptions& options) {
  const internal::PolygonSoup soup =
      RenumberByFirstUse(internal::ReadPolygonSoup(path, options.max_file_bytes));
  return PolyhedronFromTriangles(soup.points, TriangulateSoup(soup, path), path, options);
}

}  // namespace cfplan
