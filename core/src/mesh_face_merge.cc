// Face merging for mesh import: the boundary of one plane group (T-junctions split, opposite
// edges cancelled), chained into loops; outer loops take the holes they contain. Sorted edge
// lists and a point grid keep it near-linear in the group's size.

#include <algorithm>
#include <cmath>
#include <utility>

#include "cfplan/core/constants.h"
#include "cfplan/core/error.h"
#include "cfplan/core/predicates.h"
#include "mesh_import_internal.h"
#include "mesh_point_grid.h"

namespace cfplan {
namespace internal {
namespace {

using Vector2 = Eigen::Vector2d;
using Vector3 = Eigen::Vector3d;
using DirectedEdge = std::pair<int, int>;
using CountedEdges = std::vector<std::pair<DirectedEdge, int>>;  // Sorted, distinct edges.

std::string DescribePoint(const Vector3& p) {
  return StrCat("(", p.x(), ", ", p.y(), ", ", p.z(), ")");
}

CountedEdges CountEdges(std::vector<DirectedEdge> edges) {
  std::sort(edges.begin(), edges.end());
  CountedEdges counted;
  for (const DirectedEdge& e : edges) {
    if (!counted.empty() && counted.back().first == e) {
      ++counted.back().second;
    } else {
      counted.push_back({e, 1});
    }
  }
  return counted;
}

int CountOf(const CountedEdges& edges, const DirectedEdge& e) {
  const auto it = std::lower_bound(edges.begin(), edges.end(), std::make_pair(e, 0));
  return it != edges.end() && it->first == e ? it->second : 0;
}

// Triangle edges of the group, unmatched ones split at group vertices lying on them
// (T-junctions), opposite pairs cancelled: the directed boundary edges, sorted.
std::vector<DirectedEdge> BoundaryEdges(const TriangleMesh& mesh, const std::vector<int>& members) {
  std::vector<DirectedEdge> edges;
  std::vector<int> group_vertices;
  for (int t : members) {
    for (int k = 0; k < 3; ++k) {
      edges.emplace_back(mesh.triangles[t][k], mesh.triangles[t][(k + 1) % 3]);
      group_vertices.push_back(mesh.triangles[t][k]);
    }
  }
  std::sort(group_vertices.begin(), group_vertices.end());
  group_vertices.erase(std::unique(group_vertices.begin(), group_vertices.end()),
                       group_vertices.end());
  const CountedEdges count = CountEdges(std::move(edges));
  std::vector<const std::pair<DirectedEdge, int>*> unmatched;
  double unmatched_length = 0.0;
  for (const auto& entry : count) {
    if (CountOf(count, {entry.first.second, entry.first.first}) > 0) continue;
    unmatched.push_back(&entry);
    const auto& [a, b] = entry.first;
    unmatched_length += (mesh.vertices[a] - mesh.vertices[b]).norm();
  }
  const double cell =
      GridCellSize(mesh.tolerance, unmatched.empty() ? 0.0 : unmatched_length / unmatched.size());
  PointGrid grid(mesh.vertices, mesh.vertices[group_vertices.front()] - Vector3::Constant(cell),
                 cell);
  for (int v : group_vertices) grid.Insert(v);
  std::vector<DirectedEdge> split;
  for (const auto& entry : count) {
    const DirectedEdge edge = entry.first;  // not a structured binding: lambdas capture it below
    const int c = entry.second;
    const bool matched = CountOf(count, {edge.second, edge.first}) > 0;
    std::vector<std::pair<double, int>> on_edge;
    const Vector3& a = mesh.vertices[edge.first];
    const Vector3& b = mesh.vertices[edge.second];
    if (!matched) {
      grid.ForEachNearSegment(a, b, mesh.tolerance, [&](int v) {
        if (v == edge.first || v == edge.second) return;
        double t = 0.0;
        if (PointBetweenSegmentEnds(mesh.vertices[v], a, b, mesh.tolerance, &t)) {
          on_edge.emplace_back(t, v);
        }
      });
      std::sort(on_edge.begin(), on_edge.end());
    }
    int from = edge.first;
    for (const auto& [t, v] : on_edge) {
      for (int k = 0; k < c; ++k) split.emplace_back(from, v);
      from = v;
    }
    for (int k = 0; k < c; ++k) split.emplace_back(from, edge.second);
  }
  const CountedEdges split_count = CountEdges(std::move(split));
  std::vector<DirectedEdge> boundary;
  for (const auto& [edge, c] : split_count) {
    const int net = c - CountOf(split_count, {edge.second, edge.first});
    if (net <= 0) continue;
    CFPLAN_THROW_UNLESS(net == 1, mesh.name, ": not manifold: overlapping triangles in the plane ",
                        "of the face near ", DescribePoint(mesh.vertices[edge.first]), " - ",
                        DescribePoint(mesh.vertices[edge.second]));
    boundary.push_back(edge);
  }
  return boundary;
}

// Chains boundary edges into loops, turning as far left as possible at each vertex; each loop
// starts at the first unused edge in sorted order, i.e. at its smallest vertex.
std::vector<Loop> ChainLoops(const TriangleMesh& mesh, const std::vector<DirectedEdge>& boundary,
                             const std::vector<Vector2>& pts, const Plane& plane) {
  // Boundary edges are sorted by their start vertex: the outgoing ones of v are a range.
  auto outgoing = [&](int v) {
    const auto first = std::lower_bound(boundary.begin(), boundary.end(), DirectedEdge(v, -1));
    auto last = first;
    while (last != boundary.end() && last->first == v) ++last;
    return std::make_pair(first - boundary.begin(), last - boundary.begin());
  };
  std::vector<bool> used(boundary.size(), false);
  std::vector<Loop> loops;
  for (std::size_t start = 0; start < boundary.size(); ++start) {
    if (used[start]) continue;
    Loop loop;
    std::size_t e = start;
    used[e] = true;
    const int start_vertex = boundary[start].first;
    while (true) {
      loop.push_back(boundary[e].first);
      CFPLAN_DEMAND(loop.size() <= boundary.size(), "boundary chaining does not terminate");
      const int from = boundary[e].first;
      const int at = boundary[e].second;
      std::ptrdiff_t best = -1;
      double best_angle = -1.0;
      const auto [first, last] = outgoing(at);
      for (std::ptrdiff_t candidate = first; candidate < last; ++candidate) {
        if (used[candidate] &&
            !(candidate == static_cast<std::ptrdiff_t>(start) && at == start_vertex)) {
          continue;
        }
        const Vector2& next = pts[boundary[candidate].second];
        double angle = std::atan2(Orient2d(pts[at], pts[from], next),
                                  (pts[from] - pts[at]).dot(next - pts[at]));
        if (angle <= 0.0) angle += 2.0 * kPi;
        if (angle > best_angle) {
          best_angle = angle;
          best = candidate;
        }
      }
      CFPLAN_THROW_UNLESS(best >= 0, mesh.name, ": not closed: the boundary of the face with ",
                          "normal ", DescribePoint(plane.n), " ends at ",
                          DescribePoint(mesh.vertices[at]));
      if (best == static_cast<std::ptrdiff_t>(start)) break;
      used[best] = true;
      e = static_cast<std::size_t>(best);
    }
    loops.push_back(std::move(loop));
  }
  return loops;
}

std::vector<Vector2> LoopPoints(const std::vector<Vector2>& pts, const Loop& loop) {
  std::vector<Vector2> points;
  points.reserve(loop.size());
  for (int v : loop) points.push_back(pts[v]);
  return points;
}

// The smallest outer loop containing p (-1 when none does).
int SmallestOuterContaining(const std::vector<Polygon2d>& outers, const std::vector<double>& areas,
                            const Vector2& p) {
  int best = -1;
  for (std::size_t o = 0; o < outers.size(); ++o) {
    if (LocatePoint(outers[o], p, 0.0) != PointLocation::kInside) continue;
    if (best < 0 || areas[o] < areas[best]) best = static_cast<int>(o);
  }
  return best;
}

}  // namespace

void MergeGroup(const TriangleMesh& mesh, const std::vector<int>& members, const Plane& plane,
                int group, std::vector<Eigen::Vector2d>* scratch, std::vector<MergedFace>* faces) {
  const std::vector<DirectedEdge> boundary = BoundaryEdges(mesh, members);
  const auto [u, w] = PlaneBasis(plane.n);
  std::vector<Vector2>& pts = *scratch;  // Only the boundary's entries are written and read.
  pts.resize(mesh.vertices.size());
  for (const DirectedEdge& e : boundary) {
    for (int v : {e.first, e.second}) {
      pts[v] = Vector2(mesh.vertices[v].dot(u), mesh.vertices[v].dot(w));
    }
  }
  std::vector<Loop> outers, holes;
  for (Loop& loop : ChainLoops(mesh, boundary, pts, plane)) {
    (SignedArea(LoopPoints(pts, loop)) > 0.0 ? outers : holes).push_back(std::move(loop));
  }
  std::vector<Polygon2d> outer_polygons;
  std::vector<double> outer_areas;
  std::vector<MergedFace> group_faces(outers.size());
  for (std::size_t o = 0; o < outers.size(); ++o) {
    outer_polygons.push_back({LoopPoints(pts, outers[o])});
    outer_areas.push_back(SignedArea(outer_polygons.back()[0]));
    group_faces[o].loops.push_back(outers[o]);
    group_faces[o].normal = plane.n;
    group_faces[o].group = group;
  }
  // Each hole goes to the smallest outer loop containing a hole corner that is not one of the
  // outer loop's corners.
  for (const Loop& hole : holes) {
    int best = -1;
    for (std::size_t o = 0; o < outers.size(); ++o) {
      const auto corner = std::find_if(hole.begin(), hole.end(), [&](int v) {
        return std::find(outers[o].begin(), outers[o].end(), v) == outers[o].end();
      });
      if (corner == hole.end() ||
          LocatePoint(outer_polygons[o], pts[*corner], 0.0) != PointLocation::kInside) {
        continue;
      }
      if (best < 0 || outer_areas[o] < outer_areas[best]) best = static_cast<int>(o);
    }
    CFPLAN_THROW_UNLESS(best >= 0, mesh.name, ": a clockwise boundary loop at ",
                        DescribePoint(mesh.vertices[hole[0]]),
                        " lies in no face (inconsistent triangle orientation)");
    group_faces[best].loops.push_back(hole);
  }
  // Each face's first triangle: the smallest index among those whose centroid it contains.
  for (int t : members) {
    int best = 0;
    if (outers.size() > 1) {
      Vector2 centroid = Vector2::Zero();
      for (int v : mesh.triangles[t]) {
        centroid += Vector2(mesh.vertices[v].dot(u), mesh.vertices[v].dot(w)) / 3.0;
      }
      best = SmallestOuterContaining(outer_polygons, outer_areas, centroid);
    }
    if (best >= 0 && best < static_cast<int>(group_faces.size()) &&
        (group_faces[best].first_triangle < 0 || t < group_faces[best].first_triangle)) {
      group_faces[best].first_triangle = t;
    }
  }
  for (MergedFace& face : group_faces) faces->push_back(std::move(face));
}

}  // namespace internal
}  // namespace cfplan
