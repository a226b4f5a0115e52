#include "mesh_self_intersection.h"

#include <algorithm>
#include <cmath>

#include "cfplan/core/error.h"

namespace cfplan {
namespace internal {
namespace {

using Vector3 = Eigen::Vector3d;

// True when x (on the face's plane) lies inside the face, farther than `tolerance` from its
// boundary.
bool StrictlyInsideFace(const Polyhedron& P, const Face& face, const Vector3& x, double tolerance) {
  for (const auto& loop : face.loops) {
    for (std::size_t i = 0; i < loop.size(); ++i) {
      const Vector3& a = P.vertex(loop[i]).p_P;
      const Vector3& b = P.vertex(loop[(i + 1) % loop.size()]).p_P;
      const Vector3 ab = b - a;
      const double t = std::clamp((x - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
      if ((a + t * ab - x).norm() <= tolerance) return false;
    }
  }
  // Winding number about the face normal: the boundary's subtended angles sum to 2 pi for a point
  // inside (outer loop +2 pi, holes around it 0) and to 0 outside or inside a hole.
  double winding = 0.0;
  for (const auto& loop : face.loops) {
    for (std::size_t i = 0; i < loop.size(); ++i) {
      const Vector3 a = P.vertex(loop[i]).p_P - x;
      const Vector3 b = P.vertex(loop[(i + 1) % loop.size()]).p_P - x;
      winding += std::atan2(a.cross(b).dot(face.n_P), a.dot(b));
    }
  }
  return std::abs(winding) > M_PI;
}

bool SharesVertex(const Face& f, const Face& g) {
  for (const auto& lf : f.loops) {
    for (VertexIndex v : lf) {
      for (const auto& lg : g.loops) {
        if (std::find(lg.begin(), lg.end(), v) != lg.end()) return true;
      }
    }
  }
  return false;
}

// An edge of face `f` crossing face `g`'s interior, with the crossing point.
bool EdgeOfFaceCrosses(const Polyhedron& P, const Face& f, const Face& g, double tolerance,
                       Vector3* crossing) {
  for (EdgeIndex e : f.edges) {
    const Edge& edge = P.edge(e);
    const Vector3& p0 = P.vertex(edge.v0).p_P;
    const Vector3& p1 = P.vertex(edge.v1).p_P;
    const double d0 = g.n_P.dot(p0) - g.offset;
    const double d1 = g.n_P.dot(p1) - g.offset;
    if (!((d0 > tolerance && d1 < -tolerance) || (d0 < -tolerance && d1 > tolerance))) continue;
    const Vector3 x = p0 + d0 / (d0 - d1) * (p1 - p0);
    if (StrictlyInsideFace(P, g, x, tolerance)) {
      *crossing = x;
      return true;
    }
  }
  return false;
}

}  // namespace

void ThrowIfSelfIntersecting(const Polyhedron& P, double tolerance) {
  const int n = P.num_faces();
  std::vector<Eigen::AlignedBox3d> boxes(n);
  for (int f = 0; f < n; ++f) {
    for (const auto& loop : P.face(FaceIndex(f)).loops) {
      for (VertexIndex v : loop) boxes[f].extend(P.vertex(v).p_P);
    }
    boxes[f].min().array() -= tolerance;
    boxes[f].max().array() += tolerance;
  }
  for (int f = 0; f < n; ++f) {
    for (int g = f + 1; g < n; ++g) {
      if (!boxes[f].intersects(boxes[g])) continue;
      const Face& face_f = P.face(FaceIndex(f));
      const Face& face_g = P.face(FaceIndex(g));
      if (SharesVertex(face_f, face_g)) continue;
      Vector3 x;
      const bool crosses = EdgeOfFaceCrosses(P, face_f, face_g, tolerance, &x) ||
                           EdgeOfFaceCrosses(P, face_g, face_f, tolerance, &x);
      CFPLAN_THROW_UNLESS(!crosses, P.name(), ": self-intersecting: faces ", f, " and ", g,
                          " cross at (", x.x(), ", ", x.y(), ", ", x.z(), ")");
    }
  }
}

}  // namespace internal
}  // namespace cfplan
