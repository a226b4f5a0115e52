#include "cfplan/core/triangle_contact.h"

#include "cfplan/core/predicates.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

namespace cfplan {
namespace {

using Vec3 = Eigen::Vector3d;
using Vec2 = Eigen::Vector2d;
using Points = std::array<Vec3, 3>;

double Clamp01(double x) { return std::clamp(x, 0.0, 1.0); }

// Unit normal from the vertex order, or zero for a zero-area triangle.
Vec3 UnitNormal(const Points& t) {
  const Vec3 n = (t[1] - t[0]).cross(t[2] - t[0]);
  const double norm = n.norm();
  if (!(norm > 0.0) || !std::isfinite(norm)) return Vec3::Zero();
  return n / norm;
}

// Distance from a segment to a triangle: endpoints and edges, plus the point where the segment
// meets the triangle's plane (0 when the segment pierces the triangle).
double SegmentTriangleDistance(const Vec3& s0, const Vec3& s1, const Points& t, const Vec3& n) {
  double best = std::min(PointTriangleDistance(s0, t), PointTriangleDistance(s1, t));
  for (int k = 0; k < 3; ++k) {
    best = std::min(best, SegmentSegmentDistance(s0, s1, t[k], t[(k + 1) % 3]));
  }
  if (n.squaredNorm() > 0.0) {
    const double d0 = n.dot(s0 - t[0]);
    const double d1 = n.dot(s1 - t[0]);
    if (((d0 <= 0.0 && d1 >= 0.0) || (d0 >= 0.0 && d1 <= 0.0)) && d0 != d1) {
      const Vec3 x = s0 + (d0 / (d0 - d1)) * (s1 - s0);
      best = std::min(best, PointTriangleDistance(x, t));
    }
  }
  return best;
}

// Signed distances of t's vertices to the plane through `origin` with unit normal n.
std::array<double, 3> SignedDistances(const Points& t, const Vec3& n, const Vec3& origin) {
  return {n.dot(t[0] - origin), n.dot(t[1] - origin), n.dot(t[2] - origin)};
}

// The interval, along direction u, of the section of triangle t by the plane whose signed
// vertex distances are d. @pre the section is non-empty.
std::pair<double, double> SectionInterval(const Points& t, const std::array<double, 3>& d,
                                          const Vec3& u) {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  auto add = [&](const Vec3& x) {
    const double s = u.dot(x);
    lo = std::min(lo, s);
    hi = std::max(hi, s);
  };
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3;
    if (d[i] == 0.0) add(t[i]);
    if ((d[i] < 0.0 && d[j] > 0.0) || (d[i] > 0.0 && d[j] < 0.0)) {
      add(t[i] + (d[i] / (d[i] - d[j])) * (t[j] - t[i]));
    }
  }
  return {lo, hi};
}

// Rule 3 of TriangleContact::kCrossing: triangle a lies on the inner side of b's plane, with
// points strictly inside, and its vertices on b's plane (a vertex or an edge) touch b farther
// than tol inside b's face boundary edges. Diagonals of the face's triangulation are not face
// boundary: there the margin is 0 (a slack beyond them would reach, near a diagonal's end, the
// tol-band of the neighbouring triangle's boundary edge).
bool Dips(const OrientedTriangle& a, const std::array<double, 3>& d_a, const OrientedTriangle& b,
          const Vec3& n_b, double tol) {
  const double max_d = std::max({d_a[0], d_a[1], d_a[2]});
  const double min_d = std::min({d_a[0], d_a[1], d_a[2]});
  if (max_d > tol || !(min_d < -tol)) return false;
  std::vector<Vec3> on_plane;
  for (int i = 0; i < 3; ++i) {
    if (d_a[i] >= -tol) on_plane.push_back(a.p_F[i] - d_a[i] * n_b);
  }
  if (on_plane.empty()) return false;
  const Vec3 x0 = on_plane.front();
  const Vec3 x1 = on_plane.back();
  double t_lo = 0.0, t_hi = 1.0;
  for (int k = 0; k < 3; ++k) {
    const Vec3& b0 = b.p_F[k];
    const Vec3 edge = b.p_F[(k + 1) % 3] - b0;
    const Vec3 inward = n_b.cross(edge).normalized();
    const double margin = b.on_face_boundary[k] ? tol : 0.0;
    // s(t) = s0 + t (s1 - s0) >= margin on the segment x0 + t (x1 - x0).
    const double s0 = inward.dot(x0 - b0) - margin;
    const double s1 = inward.dot(x1 - b0) - margin;
    if (s0 < 0.0 && s1 < 0.0) return false;
    if (s0 < 0.0) t_lo = std::max(t_lo, s0 / (s0 - s1));
    if (s1 < 0.0) t_hi = std::min(t_hi, s0 / (s0 - s1));
    if (t_lo > t_hi) return false;
  }
  // b's vertices are corners of its face's boundary: the contact must also pass farther than
  // tol from them (where two diagonals meet at a vertex, the margins above are 0).
  std::vector<std::pair<double, double>> near_vertex;
  const Vec3 d = x1 - x0;
  const double dd = d.squaredNorm();
  for (const Vec3& c : b.p_F) {
    if (dd == 0.0) {
      if ((x0 - c).norm() <= tol) return false;
      continue;
    }
    // |x0 + t d - c|^2 <= tol^2.
    const double t_mid = d.dot(c - x0) / dd;
    const double squared_gap = (x0 + t_mid * d - c).squaredNorm();
    if (squared_gap > tol * tol) continue;
    const double half = std::sqrt((tol * tol - squared_gap) / dd);
    near_vertex.emplace_back(t_mid - half, t_mid + half);
  }
  std::sort(near_vertex.begin(), near_vertex.end());
  double reached = t_lo;  // [t_lo, reached] is covered by near_vertex when `covered`
  bool covered = false;
  for (const auto& [start, end] : near_vertex) {
    if (end < reached) continue;
    if (start > reached && (!covered || reached < t_hi)) return true;
    reached = std::max(reached, end);
    covered = true;
    if (reached >= t_hi) return false;
  }
  return !covered || reached < t_hi;
}

// Keeps the part of the convex polygon where m . y >= c.
std::vector<Vec2> ClipHalfPlane(const std::vector<Vec2>& polygon, const Vec2& m, double c) {
  std::vector<Vec2> out;
  const int n = static_cast<int>(polygon.size());
  for (int i = 0; i < n; ++i) {
    const Vec2& p = polygon[i];
    const Vec2& q = polygon[(i + 1) % n];
    const double sp = m.dot(p) - c;
    const double sq = m.dot(q) - c;
    if (sp >= 0.0) out.push_back(p);
    if ((sp >= 0.0) != (sq >= 0.0)) out.push_back(p + (sp / (sp - sq)) * (q - p));
  }
  return out;
}

double PolygonArea(const std::vector<Vec2>& polygon) {
  double twice = 0.0;
  const int n = static_cast<int>(polygon.size());
  for (int i = 0; i < n; ++i) {
    const Vec2& p = polygon[i];
    const Vec2& q = polygon[(i + 1) % n];
    twice += p.x() * q.y() - p.y() * q.x();
  }
  return 0.5 * std::abs(twice);
}

// Rule 2 of TriangleContact::kCrossing: coplanar triangles with the same orientation whose
// tol-shrunk copies overlap with positive area. Works in the plane with unit normal n.
bool CoplanarInteriorsOverlap(const Points& a, const Points& b, const Vec3& n, double tol) {
  const Vec3 u = n.unitOrthogonal();
  const Vec3 v = n.cross(u);
  auto project = [&](const Points& t) {
    std::array<Vec2, 3> q;
    for (int i = 0; i < 3; ++i) q[i] = Vec2(u.dot(t[i]), v.dot(t[i]));
    return q;
  };
  const std::array<Vec2, 3> a2 = project(a);
  const std::array<Vec2, 3> b2 = project(b);
  std::vector<Vec2> polygon(a2.begin(), a2.end());
  for (const auto* t : {&a2, &b2}) {
    const double orientation = ((*t)[1] - (*t)[0]).x() * ((*t)[2] - (*t)[0]).y() -
                               ((*t)[1] - (*t)[0]).y() * ((*t)[2] - (*t)[0]).x();
    if (orientation == 0.0) return false;
    const double sign = orientation > 0.0 ? 1.0 : -1.0;
    for (int k = 0; k < 3 && !polygon.empty(); ++k) {
      const Vec2 e = (*t)[(k + 1) % 3] - (*t)[k];
      const Vec2 inward = sign * Vec2(-e.y(), e.x()).normalized();
      polygon = ClipHalfPlane(polygon, inward, inward.dot((*t)[k]) + tol);
    }
  }
  return polygon.size() >= 3 && PolygonArea(polygon) > tol * tol;
}

}  // namespace

const char* TriangleContactName(TriangleContact contact) {
  switch (contact) {
    case TriangleContact::kSeparate: return "separate";
    case TriangleContact::kTouching: return "touching";
    case TriangleContact::kCrossing: return "crossing";
  }
  return "?";
}

TriangleClosestPoint ClosestPointOnTriangle(const Vec3& p, const Points& t) {
  const Vec3& a = t[0];
  const Vec3& b = t[1];
  const Vec3& c = t[2];
  const Vec3 ab = b - a;
  const Vec3 ac = c - a;
  if (!(ab.cross(ac).squaredNorm() > 0.0)) {
    TriangleClosestPoint best{a, 4};
    double best_distance = std::numeric_limits<double>::infinity();
    for (int k = 0; k < 3; ++k) {
      const Vec3 d = t[(k + 1) % 3] - t[k];
      const double dd = d.squaredNorm();
      const double s = dd > 0.0 ? Clamp01(d.dot(p - t[k]) / dd) : 0.0;
      const Vec3 x = t[k] + s * d;
      if ((x - p).norm() < best_distance) {
        best_distance = (x - p).norm();
        best = {x, s == 0.0 ? 4 + k : s == 1.0 ? 4 + (k + 1) % 3 : 1 + k};
      }
    }
    return best;
  }
  const Vec3 ap = p - a;
  const double d1 = ab.dot(ap);
  const double d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return {a, 4};
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp);
  const double d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return {b, 5};
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) return {a + (d1 / (d1 - d3)) * ab, 1};
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp);
  const double d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return {c, 6};
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) return {a + (d2 / (d2 - d6)) * ac, 3};
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return {b + w * (c - b), 2};
  }
  const double denominator = va + vb + vc;
  return {a + ab * (vb / denominator) + ac * (vc / denominator), 0};
}

double PointTriangleDistance(const Vec3& p, const Points& t) {
  return (ClosestPointOnTriangle(p, t).point - p).norm();
}

double SegmentSegmentDistance(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1) {
  return ClosestPointsOfSegments(p0, p1, q0, q1).distance;
}

double TriangleDistance(const Points& a, const Points& b) {
  // Two closed triangles that intersect have an edge of one meeting the other; disjoint ones
  // realise their distance at a vertex-triangle or an edge-edge pair.
  const Vec3 n_a = UnitNormal(a);
  const Vec3 n_b = UnitNormal(b);
  double best = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3; ++k) {
    best = std::min(best, SegmentTriangleDistance(a[k], a[(k + 1) % 3], b, n_b));
    best = std::min(best, SegmentTriangleDistance(b[k], b[(k + 1) % 3], a, n_a));
  }
  return best;
}

Eigen::Vector3d TriangleUnitNormal(const std::array<Eigen::Vector3d, 3>& t) {
  return UnitNormal(t);
}

bool TrianglesCross(const OrientedTriangle& a, const OrientedTriangle& b, double tolerance) {
  return TrianglesCross(a, UnitNormal(a.p_F), b, UnitNormal(b.p_F), tolerance);
}

bool TrianglesCross(const OrientedTriangle& a, const Eigen::Vector3d& n_a,
                    const OrientedTriangle& b, const Eigen::Vector3d& n_b, double tolerance) {
  const double tol = tolerance;
  if (n_a.squaredNorm() == 0.0 || n_b.squaredNorm() == 0.0) return false;

  const std::array<double, 3> d_a = SignedDistances(a.p_F, n_b, b.p_F[0]);  // a vs b's plane
  const std::array<double, 3> d_b = SignedDistances(b.p_F, n_a, a.p_F[0]);  // b vs a's plane
  const double min_a = std::min({d_a[0], d_a[1], d_a[2]});
  const double max_a = std::max({d_a[0], d_a[1], d_a[2]});
  const double min_b = std::min({d_b[0], d_b[1], d_b[2]});
  const double max_b = std::max({d_b[0], d_b[1], d_b[2]});
  if (min_a > tol || max_a < -tol || min_b > tol || max_b < -tol) return false;

  const bool a_in_plane_b = std::max(max_a, -min_a) <= tol;
  const bool b_in_plane_a = std::max(max_b, -min_b) <= tol;
  if (a_in_plane_b || b_in_plane_a) {
    return n_a.dot(n_b) > 0.0 &&
           CoplanarInteriorsOverlap(a.p_F, b.p_F, a_in_plane_b ? n_b : n_a, tol);
  }

  if (max_a > tol && min_a < -tol && max_b > tol && min_b < -tol) {
    const Vec3 cross = n_a.cross(n_b);
    if (cross.squaredNorm() > 0.0) {
      const Vec3 u = cross.normalized();
      const auto [lo_a, hi_a] = SectionInterval(a.p_F, d_a, u);
      const auto [lo_b, hi_b] = SectionInterval(b.p_F, d_b, u);
      if (std::min(hi_a, hi_b) - std::max(lo_a, lo_b) > tol) return true;
    }
  }
  return Dips(a, d_a, b, n_b, tol) || Dips(b, d_b, a, n_a, tol);
}

TriangleContact ClassifyTrianglePair(const OrientedTriangle& a, const OrientedTriangle& b,
                                     double tolerance) {
  if (TrianglesCross(a, b, tolerance)) return TriangleContact::kCrossing;
  return TriangleDistance(a.p_F, b.p_F) <= tolerance ? TriangleContact::kTouching
                                                     : TriangleContact::kSeparate;
}

}  // namespace cfplan
