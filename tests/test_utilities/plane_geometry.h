#pragma once
/// @file
/// Small, independent 2-D geometry in a plane of 3-D space, for constructing contact cases: convex
/// clipping, areas, segment clipping and distances. Deliberately not the library's predicates:
/// the constructed cases must not share code with what they test.

#include <optional>
#include <utility>
#include <vector>

#include <Eigen/Core>

namespace cfplan::testing {

/// A convex polygon, counter-clockwise.
using ConvexPolygon2 = std::vector<Eigen::Vector2d>;

/// An orthonormal frame of the plane n . x = offset: u, v span it, n = u x v.
struct PlaneFrame {
  Eigen::Vector3d n, u, v;
  double offset = 0.0;
  static PlaneFrame Of(const Eigen::Vector3d& n, double offset);
  Eigen::Vector2d To2d(const Eigen::Vector3d& p) const { return {u.dot(p), v.dot(p)}; }
  Eigen::Vector3d To3d(const Eigen::Vector2d& q) const {
    return u * q.x() + v * q.y() + n * offset;
  }
  double Height(const Eigen::Vector3d& p) const { return n.dot(p) - offset; }
};

/// `subject` clipped by the convex polygon `clip` (Sutherland-Hodgman); both counter-clockwise.
ConvexPolygon2 ClipConvex(const ConvexPolygon2& subject, const ConvexPolygon2& clip);

/// Area of a simple polygon (absolute).
double Area(const ConvexPolygon2& polygon);

/// The parameter interval [t0, t1] of the segment a + t (b - a), t in [0, 1], inside the convex
/// polygon, or nullopt when it misses it.
std::optional<std::pair<double, double>> ClipSegment(const Eigen::Vector2d& a,
                                                     const Eigen::Vector2d& b,
                                                     const ConvexPolygon2& polygon);

/// Distance from p to the segment [a, b].
double DistanceToSegment(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                         const Eigen::Vector2d& b);

/// The crossing point parameters (s on [a, b], t on [c, d]) of two non-parallel segments, or
/// nullopt when their lines are parallel (|sin| below 1e-6).
std::optional<std::pair<double, double>> LineCrossing(const Eigen::Vector2d& a,
                                                      const Eigen::Vector2d& b,
                                                      const Eigen::Vector2d& c,
                                                      const Eigen::Vector2d& d);

/// The convex polygon made counter-clockwise (reversed when clockwise).
ConvexPolygon2 CounterClockwise(ConvexPolygon2 polygon);

}  // namespace cfplan::testing
