#include "cfplan/core/predicates.h"
#include "cfplan/core/logging.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>

// Boost 1.74 rescales coordinates to an integer grid by default, which moves output vertices by
// ~1e-7 of the extent; contact regions need full precision. The point type below lives in an
// anonymous namespace, so every Boost.Geometry instantiation here is private to this file.
#define BOOST_GEOMETRY_NO_ROBUSTNESS
#include <spdlog/spdlog.h>
#include <boost/geometry.hpp>
#include <boost/geometry/geometries/polygon.hpp>
#include <boost/geometry/geometries/register/point.hpp>

namespace cfplan {
namespace {
struct BoostPoint {
  BoostPoint() = default;
  BoostPoint(double x_in, double y_in) : x(x_in), y(y_in) {}
  double x = 0.0;
  double y = 0.0;
};
}  // namespace
}  // namespace cfplan

BOOST_GEOMETRY_REGISTER_POINT_2D(cfplan::BoostPoint, double, boost::geometry::cs::cartesian, x, y)

namespace cfplan {
namespace {

namespace bg = boost::geometry;
// Counter-clockwise outer rings, open (last point not repeated).
using BoostPolygon = bg::model::polygon<BoostPoint, /*ClockWise=*/false, /*Closed=*/false>;
using BoostMultiPolygon = bg::model::multi_polygon<BoostPolygon>;

double Cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

BoostPolygon ToBoost(const Polygon2d& polygon) {
  BoostPolygon out;
  if (polygon.empty()) return out;
  for (const Eigen::Vector2d& p : polygon[0]) out.outer().emplace_back(p.x(), p.y());
  for (std::size_t h = 1; h < polygon.size(); ++h) {
    out.inners().emplace_back();
    for (const Eigen::Vector2d& p : polygon[h]) out.inners().back().emplace_back(p.x(), p.y());
  }
  bg::correct(out);
  return out;
}

template <typename Ring>
std::vector<Eigen::Vector2d> FromBoostRing(const Ring& ring) {
  std::vector<Eigen::Vector2d> loop;
  loop.reserve(ring.size());
  for (const BoostPoint& p : ring) loop.emplace_back(p.x, p.y);
  // Open rings are expected; drop a repeated closing point if any.
  if (loop.size() > 1 && loop.front() == loop.back()) loop.pop_back();
  return loop;
}

// True when the horizontal ray from p toward +x crosses segment [a, b] (half-open rule).
bool RayCrosses(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  if ((a.y() > p.y()) == (b.y() > p.y())) return false;
  const double x = a.x() + (p.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
  return x > p.x();
}

}  // namespace

double SignedArea(const std::vector<Eigen::Vector2d>& loop) {
  const std::size_t n = loop.size();
  if (n < 3) return 0.0;
  double twice = 0.0;
  for (std::size_t i = 0; i < n; ++i) twice += Cross(loop[i], loop[(i + 1) % n]);
  return 0.5 * twice;
}

double SignedArea(const Polygon2d& polygon) {
  double area = 0.0;
  for (const auto& loop : polygon) area += SignedArea(loop);
  return area;
}

double DistanceToSegment(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                         const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  double s = len2 > 0.0 ? (p - a).dot(ab) / len2 : 0.0;
  s = std::clamp(s, 0.0, 1.0);
  return (a + s * ab - p).norm();
}

double DistanceToSegment(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                         const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double len2 = ab.squaredNorm();
  double s = len2 > 0.0 ? (p - a).dot(ab) / len2 : 0.0;
  s = std::clamp(s, 0.0, 1.0);
  return (a + s * ab - p).norm();
}

double DistanceToBoundary(const Polygon2d& polygon, const Eigen::Vector2d& p) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& loop : polygon) {
    const std::size_t n = loop.size();
    for (std::size_t i = 0; i < n; ++i) {
      best = std::min(best, DistanceToSegment(p, loop[i], loop[(i + 1) % n]));
    }
  }
  return best;
}

PointLocation LocatePoint(const Polygon2d& polygon, const Eigen::Vector2d& p, double tol) {
  bool inside = false;
  for (const auto& loop : polygon) {
    const std::size_t n = loop.size();
    for (std::size_t i = 0; i < n; ++i) {
      const Eigen::Vector2d& a = loop[i];
      const Eigen::Vector2d& b = loop[(i + 1) % n];
      if (DistanceToSegment(p, a, b) <= tol) return PointLocation::kOnBoundary;
      if (RayCrosses(p, a, b)) inside = !inside;
    }
  }
  return inside ? PointLocation::kInside : PointLocation::kOutside;
}

std::vector<std::array<double, 2>> ClipSegmentToPolygonInterior(const Polygon2d& polygon,
                                                                const Eigen::Vector2d& a,
                                                                const Eigen::Vector2d& b,
                                                                double tol) {
  std::vector<std::array<double, 2>> intervals;
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  if (len2 <= 0.0) return intervals;
  // Breakpoints: the ends, every crossing of a boundary edge's line within that edge, and the
  // projection of every boundary vertex near the segment (covers collinear overlaps).
  std::vector<double> breaks = {0.0, 1.0};
  for (const auto& loop : polygon) {
    const std::size_t n = loop.size();
    for (std::size_t i = 0; i < n; ++i) {
      const Eigen::Vector2d& c = loop[i];
      const Eigen::Vector2d& d = loop[(i + 1) % n];
      const Eigen::Vector2d cd = d - c;
      const double denom = Cross(ab, cd);
      if (denom != 0.0) {
        const double s = Cross(c - a, cd) / denom;
        const double u = Cross(c - a, ab) / denom;
        if (u >= 0.0 && u <= 1.0 && s > 0.0 && s < 1.0) breaks.push_back(s);
      }
      if (DistanceToSegment(c, a, b) <= tol) {
        const double s = (c - a).dot(ab) / len2;
        if (s > 0.0 && s < 1.0) breaks.push_back(s);
      }
    }
  }
  std::sort(breaks.begin(), breaks.end());
  breaks.erase(std::unique(breaks.begin(), breaks.end()), breaks.end());
  for (std::size_t k = 0; k + 1 < breaks.size(); ++k) {
    const double s0 = breaks[k];
    const double s1 = breaks[k + 1];
    const Eigen::Vector2d mid = a + 0.5 * (s0 + s1) * ab;
    if (LocatePoint(polygon, mid, tol) != PointLocation::kInside) continue;
    if (!intervals.empty() && intervals.back()[1] == s0) {
      intervals.back()[1] = s1;
    } else {
      intervals.push_back({s0, s1});
    }
  }
  return intervals;
}

std::vector<Eigen::Vector2d> IntersectConvexPolygons(const std::vector<Eigen::Vector2d>& subject,
                                                     const std::vector<Eigen::Vector2d>& clip) {
  std::vector<Eigen::Vector2d> output = subject;
  const std::size_t m = clip.size();
  for (std::size_t j = 0; j < m && !output.empty(); ++j) {
    const Eigen::Vector2d& c0 = clip[j];
    const Eigen::Vector2d& c1 = clip[(j + 1) % m];
    std::vector<Eigen::Vector2d> input;
    input.swap(output);
    const std::size_t n = input.size();
    for (std::size_t i = 0; i < n; ++i) {
      const Eigen::Vector2d& p = input[i];
      const Eigen::Vector2d& q = input[(i + 1) % n];
      const double dp = Orient2d(c0, c1, p);
      const double dq = Orient2d(c0, c1, q);
      if (dp >= 0.0) output.push_back(p);
      if ((dp >= 0.0) != (dq >= 0.0) && dp != dq) {
        const double s = dp / (dp - dq);
        output.push_back(p + s * (q - p));
      }
    }
  }
  if (output.size() < 3) output.clear();
  return output;
}

double TriangleOverlapArea(const std::array<Eigen::Vector2d, 3>& a,
                           const std::array<Eigen::Vector2d, 3>& b,
                           std::vector<Eigen::Vector2d>* corners) {
  // Sutherland-Hodgman of a against b's three edges; a convex polygon clipped by one half-plane
  // gains at most one vertex, so 3 + 3 vertices suffice.
  constexpr int kCapacity = 8;
  std::array<Eigen::Vector2d, kCapacity> buffer[2];
  int count = 3;
  for (int k = 0; k < 3; ++k) buffer[0][k] = a[k];
  int current = 0;
  for (int j = 0; j < 3 && count > 0; ++j) {
    const Eigen::Vector2d& c0 = b[j];
    const Eigen::Vector2d& c1 = b[(j + 1) % 3];
    const auto& in = buffer[current];
    auto& out = buffer[1 - current];
    int n = 0;
    for (int i = 0; i < count; ++i) {
      const Eigen::Vector2d& p = in[i];
      const Eigen::Vector2d& q = in[(i + 1) % count];
      const double dp = Orient2d(c0, c1, p);
      const double dq = Orient2d(c0, c1, q);
      if (dp >= 0.0 && n < kCapacity) out[n++] = p;
      if ((dp >= 0.0) != (dq >= 0.0) && dp != dq && n < kCapacity) {
        out[n++] = p + (dp / (dp - dq)) * (q - p);
      }
    }
    count = n;
    current = 1 - current;
  }
  if (count < 3) return 0.0;
  const auto& poly = buffer[current];
  double twice = 0.0;
  for (int i = 0; i < count; ++i) twice += Cross(poly[i], poly[(i + 1) % count]);
  if (corners != nullptr) corners->insert(corners->end(), poly.begin(), poly.begin() + count);
  return 0.5 * twice;
}

std::vector<Polygon2d> IntersectPolygons(const Polygon2d& p, const Polygon2d& q) {
  std::vector<Polygon2d> result;
  if (p.empty() || q.empty()) return result;
  BoostMultiPolygon overlap;
  try {
    bg::intersection(ToBoost(p), ToBoost(q), overlap);
  } catch (const std::exception& e) {
    Logger().debug("IntersectPolygons: Boost.Geometry failed ({})", e.what());
    return result;
  }
  for (const BoostPolygon& poly : overlap) {
    Polygon2d out;
    out.push_back(FromBoostRing(poly.outer()));
    for (const auto& inner : poly.inners()) out.push_back(FromBoostRing(inner));
    if (out[0].size() < 3) continue;
    result.push_back(std::move(out));
  }
  std::stable_sort(result.begin(), result.end(), [](const Polygon2d& x, const Polygon2d& y) {
    return SignedArea(x) > SignedArea(y);
  });
  return result;
}

std::vector<Eigen::Vector2d> ConvexHull(std::vector<Eigen::Vector2d> points) {
  std::sort(points.begin(), points.end(), [](const Eigen::Vector2d& x, const Eigen::Vector2d& y) {
    return x.x() != y.x() ? x.x() < y.x() : x.y() < y.y();
  });
  points.erase(std::unique(points.begin(), points.end()), points.end());
  if (points.size() < 3) return points;
  std::vector<Eigen::Vector2d> hull(2 * points.size());
  std::size_t k = 0;
  for (const Eigen::Vector2d& p : points) {
    while (k >= 2 && Orient2d(hull[k - 2], hull[k - 1], p) <= 0.0) --k;
    hull[k++] = p;
  }
  const std::size_t lower = k + 1;
  for (std::size_t i = points.size() - 1; i-- > 0;) {
    while (k >= lower && Orient2d(hull[k - 2], hull[k - 1], points[i]) <= 0.0) --k;
    hull[k++] = points[i];
  }
  hull.resize(k - 1);
  return hull;
}

bool PointInsideSegment(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                        const Eigen::Vector3d& b, double tol) {
  const Eigen::Vector3d d = b - a;
  const double length = d.norm();
  if (length <= 2.0 * tol) return false;
  const Eigen::Vector3d u = d / length;
  const Eigen::Vector3d r = p - a;
  const double s = u.dot(r);
  if (s <= tol || s >= length - tol) return false;
  return (r - s * u).norm() <= tol;
}

bool PointBetweenSegmentEnds(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                             const Eigen::Vector3d& b, double tol, double* t) {
  const Eigen::Vector3d ab = b - a;
  const double s = (p - a).dot(ab) / ab.squaredNorm();
  if (t) *t = s;
  return s > 0.0 && s < 1.0 && (a + s * ab - p).norm() <= tol;
}

Eigen::Vector3d NewellVector(const std::vector<Eigen::Vector3d>& points,
                             const std::vector<int>& loop, const Eigen::Vector3d& origin) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < loop.size(); ++i) {
    const Eigen::Vector3d p = points[loop[i]] - origin;
    const Eigen::Vector3d q = points[loop[(i + 1) % loop.size()]] - origin;
    sum += p.cross(q);
  }
  return sum;
}

SegmentClosestPoints ClosestPointsOfSegments(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                                             const Eigen::Vector3d& q0, const Eigen::Vector3d& q1) {
  // Ericson, Real-Time Collision Detection, §5.1.9, without an epsilon: exact zero tests only.
  const Eigen::Vector3d d1 = p1 - p0;
  const Eigen::Vector3d d2 = q1 - q0;
  const Eigen::Vector3d r = p0 - q0;
  const double a = d1.squaredNorm();
  const double e = d2.squaredNorm();
  const double f = d2.dot(r);
  double s = 0.0;
  double t = 0.0;
  if (a == 0.0 && e == 0.0) {
    s = t = 0.0;
  } else if (a == 0.0) {
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = d1.dot(r);
    if (e == 0.0) {
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = d1.dot(d2);
      const double denom = a * e - b * b;
      s = denom > 0.0 ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0.0) {
        t = 0.0;
        s = std::clamp(-c / a, 0.0, 1.0);
      } else if (t > 1.0) {
        t = 1.0;
        s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  SegmentClosestPoints out;
  out.s = s;
  out.t = t;
  out.p = p0 + s * d1;
  out.q = q0 + t * d2;
  out.distance = (out.p - out.q).norm();
  return out;
}

bool AreParallel(const Eigen::Vector3d& u, const Eigen::Vector3d& v, double angle_tol) {
  const double nu = u.norm();
  const double nv = v.norm();
  if (nu == 0.0 || nv == 0.0) return true;
  return u.cross(v).norm() <= std::sin(angle_tol) * nu * nv;
}

std::array<Eigen::Vector3d, 2> PlaneBasis(const Eigen::Vector3d& n) {
  int k = 0;
  if (std::abs(n.y()) < std::abs(n[k])) k = 1;
  if (std::abs(n.z()) < std::abs(n[k])) k = 2;
  const Eigen::Vector3d axis = Eigen::Vector3d::Unit(k);
  const Eigen::Vector3d u = (axis - n * n.dot(axis)).normalized();
  return {u, n.cross(u)};
}

}  // namespace cfplan
