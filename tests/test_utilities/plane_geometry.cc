#include "test_utilities/plane_geometry.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

namespace cfplan::testing {
namespace {

double Cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

double SignedArea(const ConvexPolygon2& polygon) {
  double twice = 0.0;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    twice += Cross(polygon[i], polygon[(i + 1) % polygon.size()]);
  }
  return 0.5 * twice;
}

}  // namespace

PlaneFrame PlaneFrame::Of(const Eigen::Vector3d& n, double offset) {
  PlaneFrame frame;
  frame.n = n.normalized();
  frame.u = frame.n.unitOrthogonal();
  frame.v = frame.n.cross(frame.u);
  frame.offset = offset;
  return frame;
}

ConvexPolygon2 ClipConvex(const ConvexPolygon2& subject, const ConvexPolygon2& clip) {
  ConvexPolygon2 out = subject;
  for (std::size_t k = 0; k < clip.size() && !out.empty(); ++k) {
    const Eigen::Vector2d& c0 = clip[k];
    const Eigen::Vector2d edge = clip[(k + 1) % clip.size()] - c0;
    auto inside = [&](const Eigen::Vector2d& p) { return Cross(edge, p - c0); };
    ConvexPolygon2 next;
    for (std::size_t i = 0; i < out.size(); ++i) {
      const Eigen::Vector2d& p = out[i];
      const Eigen::Vector2d& q = out[(i + 1) % out.size()];
      const double sp = inside(p), sq = inside(q);
      if (sp >= 0.0) next.push_back(p);
      if ((sp >= 0.0) != (sq >= 0.0)) next.push_back(p + (sp / (sp - sq)) * (q - p));
    }
    out = std::move(next);
  }
  return out;
}

double Area(const ConvexPolygon2& polygon) { return std::abs(SignedArea(polygon)); }

std::optional<std::pair<double, double>> ClipSegment(const Eigen::Vector2d& a,
                                                     const Eigen::Vector2d& b,
                                                     const ConvexPolygon2& polygon) {
  double t0 = 0.0, t1 = 1.0;
  const Eigen::Vector2d d = b - a;
  for (std::size_t k = 0; k < polygon.size(); ++k) {
    const Eigen::Vector2d& c0 = polygon[k];
    const Eigen::Vector2d edge = polygon[(k + 1) % polygon.size()] - c0;
    // inside: cross(edge, a + t d - c0) >= 0, i.e. s0 + t ds >= 0.
    const double s0 = Cross(edge, a - c0);
    const double ds = Cross(edge, d);
    if (ds == 0.0) {
      if (s0 < 0.0) return std::nullopt;
      continue;
    }
    const double t = -s0 / ds;
    if (ds > 0.0)
      t0 = std::max(t0, t);
    else
      t1 = std::min(t1, t);
    if (t0 > t1) return std::nullopt;
  }
  return std::make_pair(t0, t1);
}

double DistanceToSegment(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                         const Eigen::Vector2d& b) {
  const Eigen::Vector2d d = b - a;
  const double t = std::clamp(d.dot(p - a) / d.squaredNorm(), 0.0, 1.0);
  return (a + t * d - p).norm();
}

std::optional<std::pair<double, double>> LineCrossing(const Eigen::Vector2d& a,
                                                      const Eigen::Vector2d& b,
                                                      const Eigen::Vector2d& c,
                                                      const Eigen::Vector2d& d) {
  const Eigen::Vector2d r = b - a, s = d - c;
  const double denominator = Cross(r, s);
  if (std::abs(denominator) <= 1e-6 * r.norm() * s.norm()) return std::nullopt;
  const double t = Cross(c - a, s) / denominator;
  const double u = Cross(c - a, r) / denominator;
  return std::make_pair(t, u);
}

ConvexPolygon2 CounterClockwise(ConvexPolygon2 polygon) {
  if (SignedArea(polygon) < 0.0) std::reverse(polygon.begin(), polygon.end());
  return polygon;
}

}  // namespace cfplan::testing
