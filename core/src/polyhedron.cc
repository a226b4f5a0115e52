#include "cfplan/core/polyhedron.h"
#include "cfplan/core/logging.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <unordered_map>
#include <utility>

#include <spdlog/spdlog.h>

#include "cfplan/core/error.h"
#include "cfplan/core/predicates.h"
#include "cfplan/core/tolerances.h"
#include "cfplan/core/triangulation.h"

namespace cfplan {
namespace {

using Vector3 = Eigen::Vector3d;
using Loops = std::vector<std::vector<int>>;

std::string Describe(const std::vector<Vector3>& points, int i) {
  const Vector3& p = points[i];
  return internal::StrCat("point ", i, " (", p.x(), ", ", p.y(), ", ", p.z(), ")");
}

// One use of a point by a face boundary: face f, loop l, position k in the loop.
struct Corner {
  int face;
  int loop;
  int position;
};

// A unit vector perpendicular to unit n, from the loop's first edge when possible.
Vector3 InPlaneAxis(const Vector3& n, const Vector3& along) {
  Vector3 x = along - along.dot(n) * n;
  if (x.norm() == 0.0) x = n.unitOrthogonal();
  return x.normalized();
}

struct PairHash {
  std::size_t operator()(const std::pair<int, int>& p) const noexcept {
    return std::hash<long long>()((static_cast<long long>(p.first) << 32) ^
                                  static_cast<unsigned>(p.second));
  }
};

class UnionFind {
 public:
  explicit UnionFind(int n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), 0); }
  int Find(int i) {
    while (parent_[i] != i) i = parent_[i] = parent_[parent_[i]];
    return i;
  }
  void Unite(int a, int b) { parent_[Find(a)] = Find(b); }

 private:
  std::vector<int> parent_;
};

}  // namespace

namespace internal {

// Builds a Polyhedron from polygonal faces in phases, each checking what it relies on.
class PolyhedronBuilder {
 public:
  PolyhedronBuilder(const std::vector<Vector3>& points, const std::vector<Loops>& faces,
                    const std::string& name)
      : points_(points), faces_(faces), model_(name.empty() ? "<unnamed polyhedron>" : name),
        num_points_(static_cast<int>(points.size())), num_faces_(static_cast<int>(faces.size())) {
    result_.name_ = name;
  }

  Polyhedron Build() {
    CheckNumbersAndSizes();
    CollectCorners();
    DropCollinearPoints();
    for (int f = 0; f < num_faces_; ++f) BuildFace(f);
    BuildEdges();
    BuildVertices();
    CheckConnected();
    ComputeBoxAndVolume();
    Logger().debug("Polyhedron '{}': {} vertices, {} edges, {} faces, genus {}", model_,
                   result_.num_vertices(), result_.num_edges(), num_faces_, result_.genus());
    return std::move(result_);
  }

 private:
  // --- Numbers and sizes.
  void CheckNumbersAndSizes() {
    for (int i = 0; i < num_points_; ++i) {
      CFPLAN_THROW_UNLESS(points_[i].allFinite(), model_, ": non-finite coordinate in ",
                          Describe(points_, i));
    }
    CFPLAN_THROW_UNLESS(num_points_ >= 4, model_, ": a polyhedron needs at least 4 vertices, got ",
                        num_points_, " points");
    CFPLAN_THROW_UNLESS(num_faces_ >= 4, model_, ": a polyhedron needs at least 4 faces, got ",
                        num_faces_);
    Eigen::AlignedBox3d box;
    for (const Vector3& p : points_) box.extend(p);
    diagonal_ = box.diagonal().norm();
    CFPLAN_THROW_UNLESS(diagonal_ > 0.0, model_, ": all points coincide");
    tolerance_ = kRelativePolyhedronTolerance * diagonal_;
    center_ = box.center();
  }

  // --- Loops: indices in range, no repeated point within a face, no zero-length edge.
  void CollectCorners() {
    corners_.assign(num_points_, {});
    for (int f = 0; f < num_faces_; ++f) {
      CFPLAN_THROW_UNLESS(!faces_[f].empty(), model_, ": face ", f, " has no boundary loop");
      for (int l = 0; l < static_cast<int>(faces_[f].size()); ++l) {
        const std::vector<int>& loop = faces_[f][l];
        CFPLAN_THROW_UNLESS(loop.size() >= 3, model_, ": face ", f, " loop ", l, " has ",
                            loop.size(), " points, fewer than 3 (zero-area face)");
        for (int k = 0; k < static_cast<int>(loop.size()); ++k) {
          const int i = loop[k];
          CheckPointIndex(f, l, i);
          for (const Corner& c : corners_[i]) {
            CFPLAN_THROW_UNLESS(c.face != f, model_, ": face ", f, " visits ", Describe(points_, i),
                                " twice (not manifold)");
          }
          corners_[i].push_back({f, l, k});
          const int j = loop[(k + 1) % loop.size()];
          CheckPointIndex(f, l, j);
          CFPLAN_THROW_UNLESS((points_[i] - points_[j]).norm() > tolerance_, model_, ": face ", f,
                              " has a zero-length edge from ", Describe(points_, i), " to ",
                              Describe(points_, j));
        }
      }
    }
    for (int i = 0; i < num_points_; ++i) {
      CFPLAN_THROW_UNLESS(!corners_[i].empty(), model_, ": ", Describe(points_, i),
                          " is used by no face");
    }
  }

  void CheckPointIndex(int f, int l, int i) const {
    CFPLAN_THROW_UNLESS(i >= 0 && i < num_points_, model_, ": face ", f, " loop ", l,
                        " refers to point ", i, ", but there are ", num_points_, " points");
  }

  // --- Drop collinear mid-edge points: used by exactly two faces, straight in both, and
  // between the same two neighbours.
  void DropCollinearPoints() {
    auto neighbours = [&](const Corner& c) {
      const std::vector<int>& loop = faces_[c.face][c.loop];
      const int n = static_cast<int>(loop.size());
      return std::make_pair(loop[(c.position + n - 1) % n], loop[(c.position + 1) % n]);
    };
    keep_.assign(num_points_, true);
    for (int i = 0; i < num_points_; ++i) {
      if (corners_[i].size() != 2) continue;
      const auto [p0, n0] = neighbours(corners_[i][0]);
      const auto [p1, n1] = neighbours(corners_[i][1]);
      if (!(p0 == n1 && n0 == p1)) continue;
      if (PointBetweenSegmentEnds(points_[i], points_[p0], points_[n0], tolerance_)) {
        keep_[i] = false;
      }
    }
    vertex_of_point_.assign(num_points_, VertexIndex());
    for (int i = 0; i < num_points_; ++i) {
      if (!keep_[i]) continue;
      vertex_of_point_[i] = VertexIndex(static_cast<int>(point_of_vertex_.size()));
      point_of_vertex_.push_back(i);
    }
    const int num_vertices = static_cast<int>(point_of_vertex_.size());
    CFPLAN_THROW_UNLESS(num_vertices >= 4, model_, ": a polyhedron needs at least 4 vertices, ",
                        "got ", num_vertices, " after dropping collinear mid-edge points");
    result_.vertices_.resize(num_vertices);
    for (int v = 0; v < num_vertices; ++v) result_.vertices_[v].p_P = points_[point_of_vertex_[v]];
    result_.faces_.resize(num_faces_);
    kept_loops_.assign(num_faces_, {});
    kept_position_.assign(num_faces_, {});
    for (int f = 0; f < num_faces_; ++f) {
      for (int l = 0; l < static_cast<int>(faces_[f].size()); ++l) {
        std::vector<int> loop;
        std::vector<int> position;
        for (int i : faces_[f][l]) {
          position.push_back(keep_[i] ? static_cast<int>(loop.size()) : -1);
          if (keep_[i]) loop.push_back(i);
        }
        CFPLAN_THROW_UNLESS(loop.size() >= 3, model_, ": face ", f, " loop ", l,
                            " has fewer than 3 corners once collinear points are dropped "
                            "(zero-area face)");
        kept_loops_[f].push_back(std::move(loop));
        kept_position_[f].push_back(std::move(position));
      }
    }
  }

  // --- Face plane, orientation, planarity, triangulation.
  void BuildFace(int f) {
    Face& face = result_.faces_[f];
    Vector3 area_vector = Vector3::Zero();
    for (const std::vector<int>& loop : kept_loops_[f]) {
      area_vector += NewellVector(points_, loop, center_);
    }
    const double newell_area = 0.5 * area_vector.norm();
    CFPLAN_THROW_UNLESS(newell_area > tolerance_ * diagonal_, model_, ": face ", f,
                        " has zero area (starts at ", Describe(points_, kept_loops_[f][0][0]), ")");
    face.n_P = area_vector.normalized();
    double offset_sum = 0.0;
    int count = 0;
    for (const std::vector<int>& loop : kept_loops_[f]) {
      for (int i : loop) {
        offset_sum += face.n_P.dot(points_[i] - center_);
        ++count;
      }
    }
    const double offset_from_center = offset_sum / count;
    face.offset = offset_from_center + face.n_P.dot(center_);
    for (const std::vector<int>& loop : kept_loops_[f]) {
      for (int i : loop) {
        const double distance = face.n_P.dot(points_[i] - center_) - offset_from_center;
        CFPLAN_THROW_UNLESS(std::abs(distance) <= tolerance_, model_, ": face ", f,
                            " is not planar: ", Describe(points_, i), " is ", distance,
                            " from the face's plane (tolerance ", tolerance_, ")");
      }
    }
    for (int l = 0; l < static_cast<int>(kept_loops_[f].size()); ++l) {
      const double signed_area =
          0.5 * NewellVector(points_, kept_loops_[f][l], center_).dot(face.n_P);
      if (l == 0) {
        CFPLAN_THROW_UNLESS(signed_area > 0.0, model_, ": face ", f,
                            " outer loop is not counter-clockwise about the face normal");
      } else {
        CFPLAN_THROW_UNLESS(signed_area < 0.0, model_, ": face ", f, " hole loop ", l,
                            " is not clockwise about the face normal");
      }
    }
    for (const std::vector<int>& loop : kept_loops_[f]) {
      std::vector<VertexIndex> vertex_loop;
      for (int i : loop) vertex_loop.push_back(vertex_of_point_[i]);
      face.loops.push_back(std::move(vertex_loop));
    }
    TriangulateFace(f, newell_area);
  }

  // Triangulates face f in its own frame and checks the triangles cover its area.
  void TriangulateFace(int f, double newell_area) {
    Face& face = result_.faces_[f];
    const Vector3 origin = points_[kept_loops_[f][0][0]];
    const Vector3 x_axis = InPlaneAxis(face.n_P, points_[kept_loops_[f][0][1]] - origin);
    const Vector3 y_axis = face.n_P.cross(x_axis);
    std::vector<std::vector<Eigen::Vector2d>> loops_2d;
    std::vector<VertexIndex> flat;
    for (const std::vector<int>& loop : kept_loops_[f]) {
      std::vector<Eigen::Vector2d> loop_2d;
      for (int i : loop) {
        const Vector3 d = points_[i] - origin;
        loop_2d.emplace_back(d.dot(x_axis), d.dot(y_axis));
        flat.push_back(vertex_of_point_[i]);
      }
      loops_2d.push_back(std::move(loop_2d));
    }
    std::vector<std::array<int, 3>> triangles;
    try {
      triangles = TriangulatePolygon(loops_2d);
    } catch (const InputError& e) {
      throw InputError(
          internal::StrCat(model_, ": face ", f, " cannot be triangulated: ", e.what()));
    }
    face.area = 0.0;
    for (const auto& t : triangles) {
      face.triangles.push_back({flat[t[0]], flat[t[1]], flat[t[2]]});
      const Vector3& a = result_.vertices_[flat[t[0]]].p_P;
      const Vector3& b = result_.vertices_[flat[t[1]]].p_P;
      const Vector3& c = result_.vertices_[flat[t[2]]].p_P;
      face.area += 0.5 * (b - a).cross(c - a).norm();
    }
    CFPLAN_THROW_UNLESS(std::abs(face.area - newell_area) <= tolerance_ * diagonal_, model_,
                        ": face ", f, " is self-intersecting (triangulated area ", face.area,
                        " differs from its boundary's area ", newell_area, ")");
  }

  // --- Edges from matched directed boundary segments.
  void BuildEdges() {
    std::unordered_map<std::pair<int, int>, int, PairHash> face_of_segment;  // (a, b) -> face.
    for (int f = 0; f < num_faces_; ++f) {
      for (const std::vector<int>& loop : kept_loops_[f]) {
        for (std::size_t k = 0; k < loop.size(); ++k) {
          const std::pair<int, int> key(loop[k], loop[(k + 1) % loop.size()]);
          const auto [it, inserted] = face_of_segment.emplace(key, f);
          CFPLAN_THROW_UNLESS(inserted, model_, ": not manifold: faces ", it->second, " and ", f,
                              " both run from ", Describe(points_, key.first), " to ",
                              Describe(points_, key.second),
                              " (an edge shared by more than two faces, or inconsistent "
                              "orientation)");
        }
      }
    }
    std::unordered_map<std::pair<int, int>, EdgeIndex, PairHash> edge_of_segment;
    for (int f = 0; f < num_faces_; ++f) {
      for (const std::vector<int>& loop : kept_loops_[f]) {
        for (std::size_t k = 0; k < loop.size(); ++k) {
          const int a = loop[k];
          const int b = loop[(k + 1) % loop.size()];
          const auto found = edge_of_segment.find({a, b});
          if (found != edge_of_segment.end()) {
            result_.faces_[f].edges.push_back(found->second);
            continue;
          }
          const auto opposite = face_of_segment.find({b, a});
          CFPLAN_THROW_UNLESS(opposite != face_of_segment.end(), model_,
                              ": not closed: the edge from ", Describe(points_, a), " to ",
                              Describe(points_, b), " bounds only face ", f);
          const EdgeIndex e = AddEdge(a, b, f, opposite->second);
          edge_of_segment[{a, b}] = e;
          edge_of_segment[{b, a}] = e;
          result_.faces_[f].edges.push_back(e);
        }
      }
    }
  }

  EdgeIndex AddEdge(int a, int b, int f, int g) {
    CFPLAN_THROW_UNLESS(g != f, model_, ": face ", f, " runs both ways along the edge between ",
                        Describe(points_, a), " and ", Describe(points_, b));
    Edge edge;
    edge.v0 = vertex_of_point_[a];
    edge.v1 = vertex_of_point_[b];
    edge.left = FaceIndex(f);
    edge.right = FaceIndex(g);
    const Vector3 d = points_[b] - points_[a];
    edge.length = d.norm();
    edge.direction_P = d / edge.length;
    const Vector3& n_left = result_.faces_[f].n_P;
    const Vector3& n_right = result_.faces_[g].n_P;
    const Vector3 normal_sum = n_left + n_right;
    const Vector3 cross = n_left.cross(n_right);
    CFPLAN_THROW_UNLESS(cross.norm() > std::sin(kDefaultAngularTolerance), model_, ": faces ", f,
                        " and ", g, " meet at the edge between ", Describe(points_, a), " and ",
                        Describe(points_, b),
                        normal_sum.norm() > 1.0 ? " and are coplanar (merge them into one face)"
                                                : " with opposite normals (zero thickness)");
    // Made exactly perpendicular to the edge, so that the edge frame has +X along the edge and
    // +Z along n_P (the faces are planar only to the tolerance).
    edge.n_P = (normal_sum - normal_sum.dot(edge.direction_P) * edge.direction_P).normalized();
    edge.convex = cross.dot(edge.direction_P) > 0.0;
    const EdgeIndex e(static_cast<int>(result_.edges_.size()));
    result_.edges_.push_back(edge);
    return e;
  }

  // --- Vertex incidence, links, normals.
  void BuildVertices() {
    for (int e = 0; e < static_cast<int>(result_.edges_.size()); ++e) {
      const Edge& edge = result_.edges_[e];
      result_.vertices_[edge.v0].edges.push_back(EdgeIndex(e));
      result_.vertices_[edge.v1].edges.push_back(EdgeIndex(e));
    }
    for (int v = 0; v < result_.num_vertices(); ++v) BuildVertex(v);
  }

  void BuildVertex(int v) {
    Vertex& vertex = result_.vertices_[v];
    const int i = point_of_vertex_[v];
    std::sort(vertex.edges.begin(), vertex.edges.end());
    // Each face corner at the vertex joins its incoming neighbour to its outgoing one; going
    // round a manifold vertex, the corners form one cycle (the vertex's link is a single disk).
    std::map<int, std::pair<int, int>> corner_by_incoming;  // incoming point -> (outgoing, face).
    for (const Corner& c : corners_[i]) {
      const std::vector<int>& loop = kept_loops_[c.face][c.loop];
      const int at = kept_position_[c.face][c.loop][c.position];
      CFPLAN_DEMAND(at >= 0, "kept vertex missing from its loop");
      const std::size_t k = static_cast<std::size_t>(at);
      const int incoming = loop[(k + loop.size() - 1) % loop.size()];
      const int outgoing = loop[(k + 1) % loop.size()];
      corner_by_incoming[incoming] = {outgoing, c.face};
      vertex.faces.push_back(FaceIndex(c.face));
    }
    std::sort(vertex.faces.begin(), vertex.faces.end());
    CFPLAN_THROW_UNLESS(vertex.faces.size() >= 3, model_, ": ", Describe(points_, i),
                        " is a corner of only ", vertex.faces.size(), " faces");
    std::size_t cycle_length = 0;
    int at = corner_by_incoming.begin()->first;
    do {
      const auto it = corner_by_incoming.find(at);
      if (it == corner_by_incoming.end()) break;
      at = it->second.first;
      ++cycle_length;
    } while (at != corner_by_incoming.begin()->first && cycle_length <= corners_[i].size());
    CFPLAN_THROW_UNLESS(
        cycle_length == corners_[i].size() && at == corner_by_incoming.begin()->first, model_,
        ": not manifold at ", Describe(points_, i),
        ": its faces do not form a single fan (vertex link is not a disk)");
    Vector3 sum = Vector3::Zero();
    for (FaceIndex f : vertex.faces) sum += result_.faces_[f].n_P;
    CFPLAN_THROW_UNLESS(sum.norm() > 0.0, model_, ": the face normals at ", Describe(points_, i),
                        " cancel out");
    vertex.n_P = sum.normalized();
  }

  // --- One connected surface.
  void CheckConnected() const {
    UnionFind components(num_faces_);
    for (const Edge& edge : result_.edges_) components.Unite(edge.left, edge.right);
    for (int f = 1; f < num_faces_; ++f) {
      CFPLAN_THROW_UNLESS(components.Find(f) == components.Find(0), model_,
                          ": the faces form more than one connected surface (face ", f,
                          " is not connected to face 0)");
    }
  }

  // --- Bounding box and volume (divergence theorem over the face triangulations).
  void ComputeBoxAndVolume() {
    result_.bounding_box_.setEmpty();
    for (const Vertex& vertex : result_.vertices_) result_.bounding_box_.extend(vertex.p_P);
    double six_volume = 0.0;
    for (const Face& face : result_.faces_) {
      for (const auto& t : face.triangles) {
        const Vector3 a = result_.vertices_[t[0]].p_P - center_;
        const Vector3 b = result_.vertices_[t[1]].p_P - center_;
        const Vector3 c = result_.vertices_[t[2]].p_P - center_;
        six_volume += a.dot(b.cross(c));
      }
    }
    result_.volume_ = six_volume / 6.0;
    CFPLAN_THROW_UNLESS(result_.volume_ > 0.0, model_, ": the enclosed volume is ", result_.volume_,
                        " <= 0: the faces are oriented inward (loops must be ",
                        "counter-clockwise seen from outside)");
  }

  const std::vector<Vector3>& points_;
  const std::vector<Loops>& faces_;
  const std::string model_;
  const int num_points_;
  const int num_faces_;
  double diagonal_ = 0.0;
  double tolerance_ = 0.0;
  Vector3 center_ = Vector3::Zero();
  std::vector<std::vector<Corner>> corners_;  // Per point, its uses by face loops.
  std::vector<bool> keep_;                    // Per point: not a collinear mid-edge point.
  std::vector<VertexIndex> vertex_of_point_;
  std::vector<int> point_of_vertex_;
  std::vector<std::vector<std::vector<int>>> kept_loops_;     // Point indices, collinear dropped.
  std::vector<std::vector<std::vector<int>>> kept_position_;  // Input position -> kept, or -1.
  Polyhedron result_;
};

}  // namespace internal

Polyhedron Polyhedron::FromPolygons(const std::vector<Eigen::Vector3d>& points,
                                    const std::vector<std::vector<std::vector<int>>>& faces,
                                    const std::string& name) {
  return internal::PolyhedronBuilder(points, faces, name).Build();
}

EdgeIndex Polyhedron::FindEdge(VertexIndex a, VertexIndex b) const {
  if (!a.is_valid() || !b.is_valid() || a.value() >= num_vertices() ||
      b.value() >= num_vertices()) {
    return EdgeIndex();
  }
  for (EdgeIndex e : vertices_[a].edges) {
    const Edge& edge = edges_[e];
    if ((edge.v0 == a && edge.v1 == b) || (edge.v0 == b && edge.v1 == a)) return e;
  }
  return EdgeIndex();
}

Eigen::Isometry3d Polyhedron::VertexFrame(VertexIndex v) const {
  Eigen::Isometry3d X_PV = Eigen::Isometry3d::Identity();
  X_PV.translation() = vertices_[v].p_P;
  return X_PV;
}

Eigen::Isometry3d Polyhedron::EdgeFrame(EdgeIndex e) const {
  const Edge& edge = edges_[e];
  const Vector3& z = edge.n_P;
  const Vector3& x = edge.direction_P;
  Eigen::Isometry3d X_PE = Eigen::Isometry3d::Identity();
  X_PE.linear().col(0) = x;
  X_PE.linear().col(1) = z.cross(x);
  X_PE.linear().col(2) = z;
  X_PE.translation() = vertices_[edge.v0].p_P;
  return X_PE;
}

Eigen::Isometry3d Polyhedron::FaceFrame(FaceIndex f) const {
  const Face& face = faces_[f];
  const Vector3& origin = vertices_[face.loops[0][0]].p_P;
  const Vector3 z = face.n_P;
  const Vector3 x = InPlaneAxis(z, vertices_[face.loops[0][1]].p_P - origin);
  Eigen::Isometry3d X_PF = Eigen::Isometry3d::Identity();
  X_PF.linear().col(0) = x;
  X_PF.linear().col(1) = z.cross(x);
  X_PF.linear().col(2) = z;
  X_PF.translation() = origin;
  return X_PF;
}

int Polyhedron::num_hole_loops() const {
  int holes = 0;
  for (const Face& face : faces_) holes += static_cast<int>(face.loops.size()) - 1;
  return holes;
}

int Polyhedron::genus() const {
  const int euler = num_vertices() - num_edges() + num_faces() - num_hole_loops();
  return 1 - euler / 2;
}

}  // namespace cfplan
