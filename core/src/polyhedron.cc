#include "cfplan/core/polyhedron.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <utility>

#include <spdlog/spdlog.h>

#include "cfplan/core/error.h"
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

// Area vector (twice the area times the unit normal) of a closed loop, by Newell's method.
Vector3 NewellVector(const std::vector<Vector3>& points, const std::vector<int>& loop,
                     const Vector3& origin) {
  Vector3 sum = Vector3::Zero();
  for (std::size_t i = 0; i < loop.size(); ++i) {
    const Vector3 p = points[loop[i]] - origin;
    const Vector3 q = points[loop[(i + 1) % loop.size()]] - origin;
    sum += p.cross(q);
  }
  return sum;
}

// A unit vector perpendicular to unit n, from the loop's first edge when possible.
Vector3 InPlaneAxis(const Vector3& n, const Vector3& along) {
  Vector3 x = along - along.dot(n) * n;
  if (x.norm() == 0.0) x = n.unitOrthogonal();
  return x.normalized();
}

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

Polyhedron Polyhedron::FromPolygons(const std::vector<Eigen::Vector3d>& points,
                                    const std::vector<std::vector<std::vector<int>>>& faces,
                                    const std::string& name) {
  const std::string model = name.empty() ? std::string("<unnamed polyhedron>") : name;
  const int num_points = static_cast<int>(points.size());

  // --- Numbers and sizes.
  for (int i = 0; i < num_points; ++i) {
    CFPLAN_THROW_UNLESS(points[i].allFinite(), model, ": non-finite coordinate in ",
                        Describe(points, i));
  }
  CFPLAN_THROW_UNLESS(num_points >= 4, model, ": a polyhedron needs at least 4 vertices, got ",
                      num_points, " points");
  CFPLAN_THROW_UNLESS(faces.size() >= 4, model, ": a polyhedron needs at least 4 faces, got ",
                      faces.size());
  Eigen::AlignedBox3d box;
  for (const Vector3& p : points) box.extend(p);
  const double diagonal = box.diagonal().norm();
  CFPLAN_THROW_UNLESS(diagonal > 0.0, model, ": all points coincide");
  const double tolerance = kRelativePolyhedronTolerance * diagonal;
  const Vector3 center = box.center();

  // --- Loops: indices in range, no repeated point within a face, no zero-length edge.
  const int num_faces = static_cast<int>(faces.size());
  std::vector<std::vector<Corner>> corners(num_points);
  for (int f = 0; f < num_faces; ++f) {
    CFPLAN_THROW_UNLESS(!faces[f].empty(), model, ": face ", f, " has no boundary loop");
    for (int l = 0; l < static_cast<int>(faces[f].size()); ++l) {
      const std::vector<int>& loop = faces[f][l];
      CFPLAN_THROW_UNLESS(loop.size() >= 3, model, ": face ", f, " loop ", l, " has ",
                          loop.size(), " points, fewer than 3 (zero-area face)");
      for (int k = 0; k < static_cast<int>(loop.size()); ++k) {
        const int i = loop[k];
        CFPLAN_THROW_UNLESS(i >= 0 && i < num_points, model, ": face ", f, " loop ", l,
                            " refers to point ", i, ", but there are ", num_points, " points");
        for (const Corner& c : corners[i]) {
          CFPLAN_THROW_UNLESS(c.face != f, model, ": face ", f, " visits ", Describe(points, i),
                              " twice (not manifold)");
        }
        corners[i].push_back({f, l, k});
        const int j = loop[(k + 1) % loop.size()];
        CFPLAN_THROW_UNLESS(j >= 0 && j < num_points, model, ": face ", f, " loop ", l,
                            " refers to point ", j, ", but there are ", num_points, " points");
        CFPLAN_THROW_UNLESS((points[i] - points[j]).norm() > tolerance, model, ": face ", f,
                            " has a zero-length edge from ", Describe(points, i), " to ",
                            Describe(points, j));
      }
    }
  }
  for (int i = 0; i < num_points; ++i) {
    CFPLAN_THROW_UNLESS(!corners[i].empty(), model, ": ", Describe(points, i),
                        " is used by no face");
  }

  // --- Drop collinear mid-edge points: used by exactly two faces, straight in both, and
  // between the same two neighbours.
  auto neighbours = [&](const Corner& c) {
    const std::vector<int>& loop = faces[c.face][c.loop];
    const int n = static_cast<int>(loop.size());
    return std::make_pair(loop[(c.position + n - 1) % n], loop[(c.position + 1) % n]);
  };
  std::vector<bool> keep(num_points, true);
  for (int i = 0; i < num_points; ++i) {
    if (corners[i].size() != 2) continue;
    const auto [p0, n0] = neighbours(corners[i][0]);
    const auto [p1, n1] = neighbours(corners[i][1]);
    if (!(p0 == n1 && n0 == p1)) continue;
    const Vector3& a = points[p0];
    const Vector3& b = points[n0];
    const Vector3 ab = b - a;
    const double t = (points[i] - a).dot(ab) / ab.squaredNorm();
    if (t <= 0.0 || t >= 1.0) continue;
    if ((a + t * ab - points[i]).norm() <= tolerance) keep[i] = false;
  }
  std::vector<VertexIndex> vertex_of_point(num_points);
  std::vector<int> point_of_vertex;
  for (int i = 0; i < num_points; ++i) {
    if (!keep[i]) continue;
    vertex_of_point[i] = VertexIndex(static_cast<int>(point_of_vertex.size()));
    point_of_vertex.push_back(i);
  }
  const int num_vertices = static_cast<int>(point_of_vertex.size());
  CFPLAN_THROW_UNLESS(num_vertices >= 4, model, ": a polyhedron needs at least 4 vertices, got ",
                      num_vertices, " after dropping collinear mid-edge points");

  Polyhedron result;
  result.name_ = name;
  result.vertices_.resize(num_vertices);
  for (int v = 0; v < num_vertices; ++v) result.vertices_[v].p_P = points[point_of_vertex[v]];
  result.faces_.resize(num_faces);
  std::vector<Loops> kept_loops(num_faces);  // Point indices, collinear points removed.
  for (int f = 0; f < num_faces; ++f) {
    for (int l = 0; l < static_cast<int>(faces[f].size()); ++l) {
      std::vector<int> loop;
      for (int i : faces[f][l]) {
        if (keep[i]) loop.push_back(i);
      }
      CFPLAN_THROW_UNLESS(loop.size() >= 3, model, ": face ", f, " loop ", l,
                          " has fewer than 3 corners once collinear points are dropped "
                          "(zero-area face)");
      kept_loops[f].push_back(std::move(loop));
    }
  }

  // --- Face planes, orientation, planarity, triangulation.
  for (int f = 0; f < num_faces; ++f) {
    Face& face = result.faces_[f];
    Vector3 area_vector = Vector3::Zero();
    for (const std::vector<int>& loop : kept_loops[f]) {
      area_vector += NewellVector(points, loop, center);
    }
    const double newell_area = 0.5 * area_vector.norm();
    CFPLAN_THROW_UNLESS(newell_area > tolerance * diagonal, model, ": face ", f,
                        " has zero area (starts at ", Describe(points, kept_loops[f][0][0]), ")");
    face.n_P = area_vector.normalized();
    double offset_sum = 0.0;
    int count = 0;
    for (const std::vector<int>& loop : kept_loops[f]) {
      for (int i : loop) {
        offset_sum += face.n_P.dot(points[i] - center);
        ++count;
      }
    }
    const double offset_from_center = offset_sum / count;
    face.offset = offset_from_center + face.n_P.dot(center);
    for (const std::vector<int>& loop : kept_loops[f]) {
      for (int i : loop) {
        const double distance = face.n_P.dot(points[i] - center) - offset_from_center;
        CFPLAN_THROW_UNLESS(std::abs(distance) <= tolerance, model, ": face ", f,
                            " is not planar: ", Describe(points, i), " is ", distance,
                            " from the face's plane (tolerance ", tolerance, ")");
      }
    }
    for (int l = 0; l < static_cast<int>(kept_loops[f].size()); ++l) {
      const double signed_area = 0.5 * NewellVector(points, kept_loops[f][l], center).dot(face.n_P);
      if (l == 0) {
        CFPLAN_THROW_UNLESS(signed_area > 0.0, model, ": face ", f,
                            " outer loop is not counter-clockwise about the face normal");
      } else {
        CFPLAN_THROW_UNLESS(signed_area < 0.0, model, ": face ", f, " hole loop ", l,
                            " is not clockwise about the face normal");
      }
    }
    for (const std::vector<int>& loop : kept_loops[f]) {
      std::vector<VertexIndex> vertex_loop;
      for (int i : loop) vertex_loop.push_back(vertex_of_point[i]);
      face.loops.push_back(std::move(vertex_loop));
    }
    // Triangulate in the face's own frame.
    const Vector3 origin = points[kept_loops[f][0][0]];
    const Vector3 x_axis = InPlaneAxis(face.n_P, points[kept_loops[f][0][1]] - origin);
    const Vector3 y_axis = face.n_P.cross(x_axis);
    std::vector<std::vector<Eigen::Vector2d>> loops_2d;
    std::vector<VertexIndex> flat;
    for (const std::vector<int>& loop : kept_loops[f]) {
      std::vector<Eigen::Vector2d> loop_2d;
      for (int i : loop) {
        const Vector3 d = points[i] - origin;
        loop_2d.emplace_back(d.dot(x_axis), d.dot(y_axis));
        flat.push_back(vertex_of_point[i]);
      }
      loops_2d.push_back(std::move(loop_2d));
    }
    std::vector<std::array<int, 3>> triangles;
    try {
      triangles = TriangulatePolygon(loops_2d);
    } catch (const InputError& e) {
      throw InputError(internal::StrCat(model, ": face ", f, " cannot be triangulated: ",
                                        e.what()));
    }
    face.area = 0.0;
    for (const auto& t : triangles) {
      face.triangles.push_back({flat[t[0]], flat[t[1]], flat[t[2]]});
      const Vector3& a = points[point_of_vertex[flat[t[0]]]];
      const Vector3& b = points[point_of_vertex[flat[t[1]]]];
      const Vector3& c = points[point_of_vertex[flat[t[2]]]];
      face.area += 0.5 * (b - a).cross(c - a).norm();
    }
    CFPLAN_THROW_UNLESS(std::abs(face.area - newell_area) <= tolerance * diagonal, model, ": face ", f, " is self-intersecting (triangulated area ",
                        face.area, " differs from its boundary's area ", newell_area, ")");
  }

  // --- Edges from matched directed boundary segments.
  std::map<std::pair<int, int>, std::pair<int, int>> directed;  // (a, b) -> (face, loop).
  for (int f = 0; f < num_faces; ++f) {
    for (int l = 0; l < static_cast<int>(kept_loops[f].size()); ++l) {
      const std::vector<int>& loop = kept_loops[f][l];
      for (std::size_t k = 0; k < loop.size(); ++k) {
        const std::pair<int, int> key(loop[k], loop[(k + 1) % loop.size()]);
        const auto [it, inserted] = directed.emplace(key, std::make_pair(f, l));
        CFPLAN_THROW_UNLESS(inserted, model, ": not manifold: faces ", it->second.first, " and ",
                            f, " both run from ", Describe(points, key.first), " to ",
                            Describe(points, key.second),
                            " (an edge shared by more than two faces, or inconsistent "
                            "orientation)");
      }
    }
  }
  std::map<std::pair<int, int>, EdgeIndex> edge_of_segment;
  for (int f = 0; f < num_faces; ++f) {
    Face& face = result.faces_[f];
    for (const std::vector<int>& loop : kept_loops[f]) {
      for (std::size_t k = 0; k < loop.size(); ++k) {
        const int a = loop[k];
        const int b = loop[(k + 1) % loop.size()];
        const auto found = edge_of_segment.find({a, b});
        if (found != edge_of_segment.end()) {
          face.edges.push_back(found->second);
          continue;
        }
        const auto opposite = directed.find({b, a});
        CFPLAN_THROW_UNLESS(opposite != directed.end(), model, ": not closed: the edge from ",
                            Describe(points, a), " to ", Describe(points, b),
                            " bounds only face ", f);
        const int g = opposite->second.first;
        CFPLAN_THROW_UNLESS(g != f, model, ": face ", f, " runs both ways along the edge between ",
                            Describe(points, a), " and ", Describe(points, b));
        Edge edge;
        edge.v0 = vertex_of_point[a];
        edge.v1 = vertex_of_point[b];
        edge.left = FaceIndex(f);
        edge.right = FaceIndex(g);
        const Vector3 d = points[b] - points[a];
        edge.length = d.norm();
        edge.direction_P = d / edge.length;
        const Vector3& n_left = face.n_P;
        const Vector3& n_right = result.faces_[g].n_P;
        const Vector3 normal_sum = n_left + n_right;
        const Vector3 cross = n_left.cross(n_right);
        CFPLAN_THROW_UNLESS(cross.norm() > std::sin(kDefaultAngularTolerance), model, ": faces ",
                            f, " and ", g, " meet at the edge between ", Describe(points, a),
                            " and ", Describe(points, b),
                            normal_sum.norm() > 1.0 ? " and are coplanar (merge them into one face)"
                                                    : " with opposite normals (zero thickness)");
        // Made exactly perpendicular to the edge, so that the edge frame has +X along the edge
        // and +Z along n_P (the faces are planar only to the tolerance).
        edge.n_P = (normal_sum - normal_sum.dot(edge.direction_P) * edge.direction_P).normalized();
        edge.convex = cross.dot(edge.direction_P) > 0.0;
        const EdgeIndex e(static_cast<int>(result.edges_.size()));
        result.edges_.push_back(edge);
        edge_of_segment[{a, b}] = e;
        edge_of_segment[{b, a}] = e;
        face.edges.push_back(e);
      }
    }
  }

  // --- Vertex incidence, links, normals.
  for (int e = 0; e < static_cast<int>(result.edges_.size()); ++e) {
    const Edge& edge = result.edges_[e];
    result.vertices_[edge.v0].edges.push_back(EdgeIndex(e));
    result.vertices_[edge.v1].edges.push_back(EdgeIndex(e));
  }
  for (int v = 0; v < num_vertices; ++v) {
    Vertex& vertex = result.vertices_[v];
    const int i = point_of_vertex[v];
    std::sort(vertex.edges.begin(), vertex.edges.end());
    // Each face corner at the vertex joins its incoming neighbour to its outgoing one; going round
    // a manifold vertex, the corners form one cycle (the vertex's link is a single disk).
    std::map<int, std::pair<int, int>> corner_by_incoming;  // incoming point -> (outgoing, face).
    for (const Corner& c : corners[i]) {
      const std::vector<int>& loop = kept_loops[c.face][c.loop];
      const auto at = std::find(loop.begin(), loop.end(), i);
      CFPLAN_DEMAND(at != loop.end(), "kept vertex missing from its loop");
      const std::size_t k = static_cast<std::size_t>(at - loop.begin());
      const int incoming = loop[(k + loop.size() - 1) % loop.size()];
      const int outgoing = loop[(k + 1) % loop.size()];
      corner_by_incoming[incoming] = {outgoing, c.face};
      vertex.faces.push_back(FaceIndex(c.face));
    }
    std::sort(vertex.faces.begin(), vertex.faces.end());
    CFPLAN_THROW_UNLESS(vertex.faces.size() >= 3, model, ": ", Describe(points, i),
                        " is a corner of only ", vertex.faces.size(), " faces");
    std::size_t cycle_length = 0;
    int at = corner_by_incoming.begin()->first;
    do {
      const auto it = corner_by_incoming.find(at);
      if (it == corner_by_incoming.end()) break;
      at = it->second.first;
      ++cycle_length;
    } while (at != corner_by_incoming.begin()->first && cycle_length <= corners[i].size());
    CFPLAN_THROW_UNLESS(cycle_length == corners[i].size() &&
                            at == corner_by_incoming.begin()->first,
                        model, ": not manifold at ", Describe(points, i),
                        ": its faces do not form a single fan (vertex link is not a disk)");
    Vector3 sum = Vector3::Zero();
    for (FaceIndex f : vertex.faces) sum += result.faces_[f].n_P;
    CFPLAN_THROW_UNLESS(sum.norm() > 0.0, model, ": the face normals at ", Describe(points, i),
                        " cancel out");
    vertex.n_P = sum.normalized();
  }

  // --- One connected surface.
  UnionFind components(num_faces);
  for (const Edge& edge : result.edges_) components.Unite(edge.left, edge.right);
  for (int f = 1; f < num_faces; ++f) {
    CFPLAN_THROW_UNLESS(components.Find(f) == components.Find(0), model,
                        ": the faces form more than one connected surface (face ", f,
                        " is not connected to face 0)");
  }

  // --- Bounding box and volume (divergence theorem over the face triangulations).
  result.bounding_box_.setEmpty();
  for (const Vertex& vertex : result.vertices_) result.bounding_box_.extend(vertex.p_P);
  double six_volume = 0.0;
  for (const Face& face : result.faces_) {
    for (const auto& t : face.triangles) {
      const Vector3 a = result.vertices_[t[0]].p_P - center;
      const Vector3 b = result.vertices_[t[1]].p_P - center;
      const Vector3 c = result.vertices_[t[2]].p_P - center;
      six_volume += a.dot(b.cross(c));
    }
  }
  result.volume_ = six_volume / 6.0;
  CFPLAN_THROW_UNLESS(result.volume_ > 0.0, model, ": the enclosed volume is ", result.volume_,
                      " <= 0: the faces are oriented inward (loops must be counter-clockwise "
                      "seen from outside)");
  spdlog::debug("Polyhedron '{}': {} vertices, {} edges, {} faces, genus {}", model, num_vertices,
                result.num_edges(), num_faces, result.genus());
  return result;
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
