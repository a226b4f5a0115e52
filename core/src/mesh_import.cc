#include "cfplan/core/mesh_import.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <numeric>
#include <unordered_map>

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <assimp/Importer.hpp>
#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <spdlog/spdlog.h>

#include "cfplan/core/error.h"
#include "mesh_self_intersection.h"

namespace cfplan {
namespace {

using Vector3 = Eigen::Vector3d;
using Vector2 = Eigen::Vector2d;
using Loop = std::vector<int>;

std::string DescribePoint(const Vector3& p) {
  return internal::StrCat("(", p.x(), ", ", p.y(), ", ", p.z(), ")");
}

// --- Reading -------------------------------------------------------------------------------------

void CollectNode(const aiScene& scene, const aiNode& node, const aiMatrix4x4& parent,
                 std::vector<Vector3>* points, std::vector<std::array<int, 3>>* triangles,
                 const std::string& path) {
  const aiMatrix4x4 transform = parent * node.mTransformation;
  for (unsigned i = 0; i < node.mNumMeshes; ++i) {
    const aiMesh& mesh = *scene.mMeshes[node.mMeshes[i]];
    const int base = static_cast<int>(points->size());
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
      const aiVector3D p = transform.IsIdentity() ? mesh.mVertices[v] : transform * mesh.mVertices[v];
      points->emplace_back(p.x, p.y, p.z);
    }
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      CFPLAN_THROW_UNLESS(face.mNumIndices == 3, path, ": mesh '", mesh.mName.C_Str(),
                          "' element ", f, " is a point or a line (", face.mNumIndices,
                          " corners), not a surface polygon");
      triangles->push_back({base + static_cast<int>(face.mIndices[0]),
                            base + static_cast<int>(face.mIndices[1]),
                            base + static_cast<int>(face.mIndices[2])});
    }
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c) {
    CollectNode(scene, *node.mChildren[c], transform, points, triangles, path);
  }
}

// --- Welding ------------------------------------------------------------------------------------

struct CellHash {
  std::size_t operator()(const std::array<std::int64_t, 3>& c) const noexcept {
    std::size_t h = 1469598103934665603ull;
    for (std::int64_t x : c) h = (h ^ static_cast<std::size_t>(x)) * 1099511628211ull;
    return h;
  }
};

// Greedy welding in input order: a point joins the first representative within `tolerance`,
// else becomes one. Representatives are pairwise farther apart than `tolerance`.
// Cells are counted from `origin` (the bounding box's minimum corner), so their indices stay
// below diagonal / tolerance whatever the coordinates' magnitude.
std::vector<int> Weld(const std::vector<Vector3>& points, const std::vector<bool>& used,
                      const Vector3& origin, double tolerance, std::vector<Vector3>* welded) {
  std::unordered_map<std::array<std::int64_t, 3>, std::vector<int>, CellHash> grid;
  auto cell = [&](const Vector3& p) {
    const Vector3 q = (p - origin) / tolerance;
    return std::array<std::int64_t, 3>{static_cast<std::int64_t>(std::floor(q.x())),
                                       static_cast<std::int64_t>(std::floor(q.y())),
                                       static_cast<std::int64_t>(std::floor(q.z()))};
  };
  std::vector<int> map(points.size(), -1);
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!used[i]) continue;
    const Vector3& p = points[i];
    const auto c = cell(p);
    int found = -1;
    double best = tolerance;
    for (std::int64_t dx = -1; dx <= 1; ++dx) {
      for (std::int64_t dy = -1; dy <= 1; ++dy) {
        for (std::int64_t dz = -1; dz <= 1; ++dz) {
          const auto it = grid.find({c[0] + dx, c[1] + dy, c[2] + dz});
          if (it == grid.end()) continue;
          for (int r : it->second) {
            const double d = ((*welded)[r] - p).norm();
            if (d <= best && (found < 0 || d < best || r < found)) {
              best = d;
              found = r;
            }
          }
        }
      }
    }
    if (found < 0) {
      found = static_cast<int>(welded->size());
      welded->push_back(p);
      grid[c].push_back(found);
    }
    map[i] = found;
  }
  return map;
}

// --- Planes -------------------------------------------------------------------------------------

struct Plane {
  Vector3 n;      // Unit normal.
  double d = 0;   // n.dot(x) == d on the plane.
  double Distance(const Vector3& x) const { return n.dot(x) - d; }
};

// Least-squares plane through points, its normal on the side of `reference`.
Plane FitPlane(const std::vector<Vector3>& pts, const Vector3& reference) {
  Vector3 centroid = Vector3::Zero();
  for (const Vector3& p : pts) centroid += p;
  centroid /= static_cast<double>(pts.size());
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (const Vector3& p : pts) covariance += (p - centroid) * (p - centroid).transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance);
  Vector3 n = solver.eigenvectors().col(0).normalized();
  if (n.dot(reference) < 0.0) n = -n;
  return {n, n.dot(centroid)};
}

double Cross2(const Vector2& a, const Vector2& b) { return a.x() * b.y() - a.y() * b.x(); }

double SignedArea2(const std::vector<Vector2>& pts, const Loop& loop) {
  double sum = 0.0;
  for (std::size_t i = 0; i < loop.size(); ++i) {
    sum += Cross2(pts[loop[i]], pts[loop[(i + 1) % loop.size()]]);
  }
  return 0.5 * sum;
}

// Strictly inside the loop (crossing number); points on the boundary are not reliably classified.
bool InsideLoop(const std::vector<Vector2>& pts, const Loop& loop, const Vector2& p) {
  bool inside = false;
  for (std::size_t i = 0, j = loop.size() - 1; i < loop.size(); j = i++) {
    const Vector2& a = pts[loop[i]];
    const Vector2& b = pts[loop[j]];
    if ((a.y() > p.y()) != (b.y() > p.y()) &&
        p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x()) {
      inside = !inside;
    }
  }
  return inside;
}

// Parameter of the projection of p on segment [a, b] and its distance to the segment's line.
std::pair<double, double> ProjectOnSegment(const Vector3& a, const Vector3& b, const Vector3& p) {
  const Vector3 ab = b - a;
  const double t = (p - a).dot(ab) / ab.squaredNorm();
  return {t, (a + t * ab - p).norm()};
}

struct MergedFace {
  std::vector<Loop> loops;  // Welded vertex indices; loops[0] outer.
  Vector3 normal;           // The group's normal, then the face's fitted normal.
  int first_triangle = -1;  // Smallest index of the triangles it was merged from.
};

class Importer {
 public:
  Importer(std::vector<Vector3> vertices, std::vector<std::array<int, 3>> triangles,
           std::string name, double tolerance, double diagonal, bool drop_degenerate)
      : vertices_(std::move(vertices)),
        triangles_(std::move(triangles)),
        name_(std::move(name)),
        tolerance_(tolerance),
        diagonal_(diagonal),
        drop_degenerate_(drop_degenerate) {}

  Polyhedron Run() {
    ComputeTriangleGeometry();
    GroupByPlane();
    for (std::size_t g = 0; g < groups_.size(); ++g) MergeGroup(g);
    OrderFacesAsInFile();
    SimplifyLoops();
    SnapToPlanes();
    std::vector<Vector3> points;
    std::vector<std::vector<std::vector<int>>> faces;
    std::vector<int> index_of(vertices_.size(), -1);
    for (std::size_t v = 0; v < vertices_.size(); ++v) {
      if (!kept_[v]) continue;
      index_of[v] = static_cast<int>(points.size());
      points.push_back(vertices_[v]);
    }
    for (const MergedFace& face : faces_) {
      std::vector<std::vector<int>> loops;
      for (const Loop& loop : face.loops) {
        std::vector<int> mapped;
        for (int v : loop) mapped.push_back(index_of[v]);
        loops.push_back(std::move(mapped));
      }
      faces.push_back(std::move(loops));
    }
    std::vector<Vector3> normals;
    for (const MergedFace& face : faces_) normals.push_back(face.normal);
    internal::ThrowIfSelfIntersecting(points, faces, normals, name_, tolerance_);
    Polyhedron result = Polyhedron::FromPolygons(points, faces, name_);
    spdlog::debug("Imported '{}': {} triangles -> {} faces, {} edges, {} vertices", name_,
                  triangles_.size(), result.num_faces(), result.num_edges(),
                  result.num_vertices());
    return result;
  }

 private:
  void ComputeTriangleGeometry() {
    if (drop_degenerate_) DropDegenerateTriangles();
    const int n = static_cast<int>(triangles_.size());
    normals_.resize(n);
    areas_.resize(n);
    for (int t = 0; t < n; ++t) {
      const auto& tri = triangles_[t];
      const Vector3& a = vertices_[tri[0]];
      const Vector3& b = vertices_[tri[1]];
      const Vector3& c = vertices_[tri[2]];
      CFPLAN_THROW_UNLESS(tri[0] != tri[1] && tri[1] != tri[2] && tri[2] != tri[0], name_,
                          ": zero-area triangle ", t, ": two of its corners coincide at ",
                          DescribePoint(tri[0] == tri[1] ? a : c), " (within the weld tolerance ",
                          tolerance_, ")");
      const Vector3 cross = (b - a).cross(c - a);
      const double longest = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
      const double height = cross.norm() / longest;
      CFPLAN_THROW_UNLESS(height > tolerance_, name_, ": zero-area triangle ", t, " with corners ",
                          DescribePoint(a), ", ", DescribePoint(b), ", ", DescribePoint(c),
                          " (height ", height, " <= tolerance ", tolerance_, ")");
      areas_[t] = 0.5 * cross.norm();
      normals_[t] = cross.normalized();
    }
  }

  // Height of a triangle over its longest side (0 when two corners coincide).
  double Height(const std::array<int, 3>& tri) const {
    const Vector3& a = vertices_[tri[0]];
    const Vector3& b = vertices_[tri[1]];
    const Vector3& c = vertices_[tri[2]];
    const double longest = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
    return longest > 0.0 ? (b - a).cross(c - a).norm() / longest : 0.0;
  }

  void DropDegenerateTriangles() {
    std::vector<std::array<int, 3>> kept;
    for (const auto& tri : triangles_) {
      if (Height(tri) > tolerance_) kept.push_back(tri);
    }
    spdlog::debug("Import '{}': dropped {} degenerate triangles", name_,
                  triangles_.size() - kept.size());
    CFPLAN_THROW_UNLESS(!kept.empty(), name_, ": every triangle has zero area");
    triangles_ = std::move(kept);
  }

  bool OnPlane(const Plane& plane, int t) const {
    for (int v : triangles_[t]) {
      if (std::abs(plane.Distance(vertices_[v])) > tolerance_) return false;
    }
    return true;
  }

  // Seeds planes at the largest ungrouped triangle; a triangle joins when its three corners lie
  // within the tolerance of the plane and it faces the same way (normal noise of small triangles
  // does not matter).
  void GroupByPlane() {
    const int n = static_cast<int>(triangles_.size());
    std::vector<int> order(n);
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(),
                     [&](int a, int b) { return areas_[a] > areas_[b]; });
    group_of_.assign(n, -1);
    for (int seed : order) {
      if (group_of_[seed] >= 0) continue;
      Plane plane{normals_[seed], normals_[seed].dot(vertices_[triangles_[seed][0]])};
      std::vector<int> members;
      // Refitting can admit more triangles (a small seed's normal may be tilted by noise): repeat
      // until the membership no longer changes.
      for (int pass = 0; pass < kMaxGroupingPasses; ++pass) {
        const std::size_t previous_size = members.size();
        members.clear();
        for (int t : order) {
          if (group_of_[t] >= 0 || normals_[t].dot(plane.n) <= 0.0) continue;
          if (t == seed || OnPlane(plane, t)) members.push_back(t);
        }
        // Refit on the members' corners; the area-weighted normal sets the orientation.
        Vector3 weighted = Vector3::Zero();
        for (int t : members) weighted += areas_[t] * normals_[t];
        std::vector<Vector3> corners;
        for (int t : members) {
          for (int v : triangles_[t]) corners.push_back(vertices_[v]);
        }
        plane = FitPlane(corners, weighted);
        if (members.size() == previous_size) break;
      }
      const int g = static_cast<int>(groups_.size());
      spdlog::trace("Import '{}': plane group {}: {} triangles, normal ({}, {}, {}), offset {}",
                    name_, g, members.size(), plane.n.x(), plane.n.y(), plane.n.z(), plane.d);
      for (int t : members) group_of_[t] = g;
      groups_.push_back(members);
      planes_.push_back(plane);
    }
  }

  // Boundary loops of one plane group: triangle edges split at T-junctions, opposite pairs
  // cancelled, the rest chained into loops; outer loops (counter-clockwise about the normal)
  // take the holes they contain.
  void MergeGroup(std::size_t g) {
    const std::vector<int>& members = groups_[g];
    const Plane& plane = planes_[g];
    const Vector3 u = plane.n.unitOrthogonal();
    const Vector3 w = plane.n.cross(u);
    std::vector<int> group_vertices;
    for (int t : members) group_vertices.insert(group_vertices.end(), triangles_[t].begin(),
                                                triangles_[t].end());
    std::sort(group_vertices.begin(), group_vertices.end());
    group_vertices.erase(std::unique(group_vertices.begin(), group_vertices.end()),
                         group_vertices.end());

    std::map<std::pair<int, int>, int> count;
    for (int t : members) {
      for (int k = 0; k < 3; ++k) ++count[{triangles_[t][k], triangles_[t][(k + 1) % 3]}];
    }
    // Split unmatched edges at group vertices lying on them (T-junctions).
    std::map<std::pair<int, int>, int> split_count;
    for (const auto& [edge, c] : count) {
      const auto opposite = count.find({edge.second, edge.first});
      if (opposite != count.end()) {
        split_count[edge] += c;
        continue;
      }
      const Vector3& a = vertices_[edge.first];
      const Vector3& b = vertices_[edge.second];
      std::vector<std::pair<double, int>> on_edge;
      for (int v : group_vertices) {
        if (v == edge.first || v == edge.second) continue;
        const auto [t, distance] = ProjectOnSegment(a, b, vertices_[v]);
        if (t > 0.0 && t < 1.0 && distance <= tolerance_) on_edge.emplace_back(t, v);
      }
      std::sort(on_edge.begin(), on_edge.end());
      int from = edge.first;
      for (const auto& [t, v] : on_edge) {
        split_count[{from, v}] += c;
        from = v;
      }
      split_count[{from, edge.second}] += c;
    }
    std::vector<std::pair<int, int>> boundary;
    for (const auto& [edge, c] : split_count) {
      const auto opposite = split_count.find({edge.second, edge.first});
      const int net = c - (opposite == split_count.end() ? 0 : opposite->second);
      if (net <= 0) continue;
      CFPLAN_THROW_UNLESS(net == 1, name_, ": not manifold: overlapping triangles in the plane of ",
                          "the face near ", DescribePoint(vertices_[edge.first]), " - ",
                          DescribePoint(vertices_[edge.second]));
      boundary.push_back(edge);
    }

    std::vector<Vector2> pts(vertices_.size(), Vector2::Zero());
    for (int v : group_vertices) pts[v] = Vector2(vertices_[v].dot(u), vertices_[v].dot(w));
    std::map<int, std::vector<int>> outgoing;  // vertex -> boundary edge indices
    for (int e = 0; e < static_cast<int>(boundary.size()); ++e) {
      outgoing[boundary[e].first].push_back(e);
    }
    std::vector<bool> used(boundary.size(), false);
    std::vector<Loop> outers, holes;
    for (int start = 0; start < static_cast<int>(boundary.size()); ++start) {
      if (used[start]) continue;
      Loop loop;
      int e = start;
      used[e] = true;
      const int start_vertex = boundary[start].first;
      while (true) {
        loop.push_back(boundary[e].first);
        CFPLAN_DEMAND(loop.size() <= boundary.size(), "boundary chaining does not terminate");
        const int from = boundary[e].first;
        const int at = boundary[e].second;
        const Vector2 back = pts[from] - pts[at];
        int best = -1;
        double best_angle = -1.0;
        auto consider = [&](int candidate) {
          const Vector2 d = pts[boundary[candidate].second] - pts[at];
          double angle = std::atan2(Cross2(back, d), back.dot(d));
          if (angle <= 0.0) angle += 2.0 * M_PI;
          if (angle > best_angle) {
            best_angle = angle;
            best = candidate;
          }
        };
        const auto it = outgoing.find(at);
        if (it != outgoing.end()) {
          for (int candidate : it->second) {
            if (!used[candidate] || (candidate == start && at == start_vertex)) consider(candidate);
          }
        }
        CFPLAN_THROW_UNLESS(best >= 0, name_, ": not closed: the boundary of the face with normal ",
                            DescribePoint(plane.n), " ends at ", DescribePoint(vertices_[at]));
        if (best == start) break;
        used[best] = true;
        e = best;
      }
      const double area = SignedArea2(pts, loop);
      if (area > 0.0) {
        outers.push_back(std::move(loop));
      } else {
        holes.push_back(std::move(loop));
      }
    }
    // Each hole goes to the smallest outer loop containing it.
    std::vector<MergedFace> group_faces(outers.size());
    for (std::size_t o = 0; o < outers.size(); ++o) {
      group_faces[o].loops.push_back(outers[o]);
      group_faces[o].normal = plane.n;
    }
    for (const Loop& hole : holes) {
      int best = -1;
      double best_area = 0.0;
      for (std::size_t o = 0; o < outers.size(); ++o) {
        // Test a hole corner that is not a corner of the outer loop.
        bool inside = false;
        for (int v : hole) {
          if (std::find(outers[o].begin(), outers[o].end(), v) != outers[o].end()) continue;
          inside = InsideLoop(pts, outers[o], pts[v]);
          break;
        }
        const double area = SignedArea2(pts, outers[o]);
        if (inside && (best < 0 || area < best_area)) {
          best = static_cast<int>(o);
          best_area = area;
        }
      }
      CFPLAN_THROW_UNLESS(best >= 0, name_, ": a clockwise boundary loop at ",
                          DescribePoint(vertices_[hole[0]]),
                          " lies in no face (inconsistent triangle orientation)");
      group_faces[best].loops.push_back(hole);
    }
    // Each triangle belongs to the smallest outer loop containing its centroid.
    for (int t : members) {
      int best = outers.size() == 1 ? 0 : -1;
      double best_area = 0.0;
      const Vector2 centroid = (pts[triangles_[t][0]] + pts[triangles_[t][1]] +
                                pts[triangles_[t][2]]) / 3.0;
      for (std::size_t o = 0; o < outers.size() && outers.size() > 1; ++o) {
        const double area = SignedArea2(pts, outers[o]);
        if (InsideLoop(pts, outers[o], centroid) && (best < 0 || area < best_area)) {
          best = static_cast<int>(o);
          best_area = area;
        }
      }
      if (best >= 0 && (group_faces[best].first_triangle < 0 ||
                        t < group_faces[best].first_triangle)) {
        group_faces[best].first_triangle = t;
      }
    }
    for (MergedFace& face : group_faces) faces_.push_back(std::move(face));
  }

  // Numbers faces in file order: by their first triangle (then by smallest vertex, which is
  // also in file order, for a face no triangle centroid fell in).
  void OrderFacesAsInFile() {
    auto key = [](const MergedFace& face) {
      const Loop& outer = face.loops[0];
      return std::make_pair(face.first_triangle < 0 ? std::numeric_limits<int>::max()
                                                    : face.first_triangle,
                            *std::min_element(outer.begin(), outer.end()));
    };
    std::stable_sort(faces_.begin(), faces_.end(),
                     [&](const MergedFace& a, const MergedFace& b) { return key(a) < key(b); });
  }

  // Drops loop points that are straight (collinear mid-edge points) in every loop that uses them,
  // then inserts kept vertices that lie on a loop's edge, so that adjacent faces agree.
  void SimplifyLoops() {
    kept_.assign(vertices_.size(), false);
    for (const MergedFace& face : faces_) {
      for (const Loop& loop : face.loops) {
        const std::size_t n = loop.size();
        for (std::size_t k = 0; k < n; ++k) {
          const Vector3& a = vertices_[loop[(k + n - 1) % n]];
          const Vector3& b = vertices_[loop[(k + 1) % n]];
          const auto [t, distance] = ProjectOnSegment(a, b, vertices_[loop[k]]);
          if (!(t > 0.0 && t < 1.0 && distance <= tolerance_)) kept_[loop[k]] = true;
        }
      }
    }
    std::vector<int> kept_list;
    for (std::size_t v = 0; v < vertices_.size(); ++v) {
      if (kept_[v]) kept_list.push_back(static_cast<int>(v));
    }
    for (MergedFace& face : faces_) {
      for (Loop& loop : face.loops) {
        Loop corners;
        for (int v : loop) {
          if (kept_[v]) corners.push_back(v);
        }
        Loop result;
        for (std::size_t k = 0; k < corners.size(); ++k) {
          const int a = corners[k];
          const int b = corners[(k + 1) % corners.size()];
          result.push_back(a);
          std::vector<std::pair<double, int>> on_edge;
          for (int v : kept_list) {
            if (v == a || v == b) continue;
            const auto [t, distance] = ProjectOnSegment(vertices_[a], vertices_[b], vertices_[v]);
            if (t > 0.0 && t < 1.0 && distance <= tolerance_) on_edge.emplace_back(t, v);
          }
          std::sort(on_edge.begin(), on_edge.end());
          for (const auto& [t, v] : on_edge) result.push_back(v);
        }
        CFPLAN_THROW_UNLESS(result.size() >= 3, name_, ": zero-area face: a boundary loop of the ",
                            "face with normal ", DescribePoint(face.normal), " near ",
                            DescribePoint(vertices_[loop[0]]),
                            " has fewer than 3 corners once collinear points are dropped");
        loop = std::move(result);
      }
    }
  }

  // Fits one plane per face and moves every kept vertex onto the intersection of its faces'
  // planes (least squares, minimum-norm correction); repeats while that improves the fit.
  void SnapToPlanes() {
    std::vector<std::vector<int>> faces_of(vertices_.size());
    for (int f = 0; f < static_cast<int>(faces_.size()); ++f) {
      for (const Loop& loop : faces_[f].loops) {
        for (int v : loop) faces_of[v].push_back(f);
      }
    }
    std::vector<Plane> planes(faces_.size());
    double previous = std::numeric_limits<double>::infinity();
    for (int iteration = 0; iteration < kMaxSnapIterations; ++iteration) {
      for (std::size_t f = 0; f < faces_.size(); ++f) {
        std::vector<Vector3> pts;
        for (const Loop& loop : faces_[f].loops) {
          for (int v : loop) pts.push_back(vertices_[v]);
        }
        planes[f] = FitPlane(pts, faces_[f].normal);
      }
      double residual = 0.0;
      for (std::size_t v = 0; v < vertices_.size(); ++v) {
        if (!kept_[v] || faces_of[v].empty()) continue;
        Eigen::MatrixXd N(faces_of[v].size(), 3);
        Eigen::VectorXd r(faces_of[v].size());
        for (std::size_t k = 0; k < faces_of[v].size(); ++k) {
          const Plane& plane = planes[faces_of[v][k]];
          N.row(k) = plane.n.transpose();
          r(k) = -plane.Distance(vertices_[v]);
        }
        Eigen::JacobiSVD<Eigen::MatrixXd> svd(N, Eigen::ComputeThinU | Eigen::ComputeThinV);
        svd.setThreshold(kDefaultRankTolerance);
        const Vector3 delta = svd.solve(r);
        vertices_[v] += delta;
        for (int f : faces_of[v]) {
          residual = std::max(residual, std::abs(planes[f].Distance(vertices_[v])));
        }
      }
      spdlog::trace("Import '{}': plane snap iteration {}, residual {}", name_, iteration,
                    residual);
      if (residual <= kSnapTargetRelativeResidual * diagonal_ || residual >= previous) break;
      previous = residual;
    }
    for (std::size_t f = 0; f < faces_.size(); ++f) faces_[f].normal = planes[f].n;
  }

  // At most this many collect-and-refit rounds when growing one plane group.
  static constexpr int kMaxGroupingPasses = 32;
  // At most this many plane-fit / vertex-projection rounds.
  static constexpr int kMaxSnapIterations = 20;
  // Stop once every vertex is this close to its faces' planes (relative to the diagonal).
  static constexpr double kSnapTargetRelativeResidual = 1e-14;

  std::vector<Vector3> vertices_;
  std::vector<std::array<int, 3>> triangles_;
  std::string name_;
  double tolerance_;
  double diagonal_;
  bool drop_degenerate_;
  std::vector<Vector3> normals_;
  std::vector<double> areas_;
  std::vector<int> group_of_;
  std::vector<std::vector<int>> groups_;
  std::vector<Plane> planes_;
  std::vector<MergedFace> faces_;
  std::vector<bool> kept_;
};

}  // namespace

Polyhedron PolyhedronFromTriangles(const std::vector<Eigen::Vector3d>& points,
                                   const std::vector<std::array<int, 3>>& triangles,
                                   const std::string& name, const ImportParams& params) {
  CFPLAN_THROW_UNLESS(std::isfinite(params.scale) && params.scale > 0.0, name,
                      ": import scale must be finite and > 0, got ", params.scale);
  CFPLAN_THROW_UNLESS(std::isfinite(params.relative_tolerance) && params.relative_tolerance > 0.0,
                      name, ": import relative tolerance must be finite and > 0, got ",
                      params.relative_tolerance);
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
    scaled[i] = params.scale * points[i];
    box.extend(scaled[i]);
  }
  const double diagonal = box.diagonal().norm();
  CFPLAN_THROW_UNLESS(std::isfinite(diagonal), name,
                      ": non-finite bounding box (coordinates too large)");
  CFPLAN_THROW_UNLESS(diagonal > 0.0, name, ": fewer than 4 vertices: all vertices coincide");
  const double tolerance = params.relative_tolerance * diagonal;
  std::vector<Vector3> welded;
  const std::vector<int> map = Weld(scaled, used, box.min(), tolerance, &welded);
  CFPLAN_THROW_UNLESS(welded.size() >= 4, name, ": fewer than 4 vertices (", welded.size(),
                      " distinct after welding)");
  std::vector<std::array<int, 3>> welded_triangles;
  welded_triangles.reserve(triangles.size());
  for (const auto& t : triangles) welded_triangles.push_back({map[t[0]], map[t[1]], map[t[2]]});
  Importer importer(std::move(welded), std::move(welded_triangles), name, tolerance, diagonal,
                    params.drop_degenerate_triangles);
  return importer.Run();
}

Polyhedron LoadPolyhedron(const std::string& path, const ImportParams& params) {
  std::error_code error;
  CFPLAN_THROW_UNLESS(std::filesystem::is_regular_file(path, error), path,
                      ": cannot read mesh: no such file (or not a regular file)");
  {
    std::ifstream probe(path, std::ios::binary);
    CFPLAN_THROW_UNLESS(probe.good(), path, ": cannot read mesh: the file cannot be opened");
  }
  CFPLAN_THROW_UNLESS(std::filesystem::file_size(path, error) > 0 && !error, path,
                      ": cannot read mesh: the file is empty");
  Assimp::Importer importer;
  importer.SetPropertyBool(AI_CONFIG_IMPORT_NO_SKELETON_MESHES, true);
  // Only positions matter: skip normals, texture coordinates and materials' effects.
  const aiScene* scene = importer.ReadFile(path, aiProcess_Triangulate);
  CFPLAN_THROW_UNLESS(scene != nullptr, path, ": cannot read mesh: ", importer.GetErrorString());
  CFPLAN_THROW_UNLESS(scene->mRootNode != nullptr && scene->mNumMeshes > 0, path,
                      ": cannot read mesh: the file contains no mesh");
  std::vector<Vector3> points;
  std::vector<std::array<int, 3>> triangles;
  CollectNode(*scene, *scene->mRootNode, aiMatrix4x4(), &points, &triangles, path);
  return PolyhedronFromTriangles(points, triangles, path, params);
}

}  // namespace cfplan
