#pragma once
/// @file
/// The geometric predicates of cfplan, in one place (CONTRIBUTING.md, Conventions: predicates).
///
/// Tolerance policy (one policy for every predicate here and every contact test built on them):
/// - Every predicate takes an absolute length tolerance `tol` [model units], normally
///   `ContactPair::tolerances().length`. A distance d counts as zero when |d| <= tol; "strictly
///   inside" means at a distance > tol from the boundary; "on the boundary" means within tol.
/// - Parameters along segments are judged in length units (parameter × segment length), never
///   as raw fractions, so that the same tol applies to short and long elements.
/// - Directions are parallel when the sine of the angle between them is <= sin(angle_tol).
/// - Areas are positive when they exceed `tol × scale` (a strip of width tol across the model).
/// - Polygons are 2-D, given as loops: loops[0] the outer boundary (counter-clockwise), loops[1..]
///   the holes (clockwise). Inside/outside uses the even-odd rule over all loops, so holes are
///   outside.

#include <array>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace cfplan {

/// A 2-D polygon with holes: loops[0] outer (counter-clockwise), loops[1..] holes (clockwise).
using Polygon2d = std::vector<std::vector<Eigen::Vector2d>>;

/// Where a point lies relative to a polygon, within a tolerance.
enum class PointLocation { kInside, kOnBoundary, kOutside };

/// Signed distance of point p from the plane {x : n.dot(x) == offset}, positive on n's side.
/// @param n unit normal; @param offset plane offset; @param p point, same frame as n.
inline double SignedDistanceToPlane(const Eigen::Vector3d& n, double offset,
                                    const Eigen::Vector3d& p) {
  return n.dot(p) - offset;
}

/// Twice the signed area of the triangle (a, b, c): > 0 when counter-clockwise.
inline double Orient2d(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                       const Eigen::Vector2d& c) {
  return (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
}

/// Signed area of a closed loop (shoelace), > 0 when counter-clockwise.
double SignedArea(const std::vector<Eigen::Vector2d>& loop);

/// Signed area of a polygon with holes (outer area minus hole areas when oriented as documented).
double SignedArea(const Polygon2d& polygon);

/// Distance from point p to the segment [a, b] (2-D).
double DistanceToSegment(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                         const Eigen::Vector2d& b);

/// Distance from point p to the segment [a, b] (3-D).
double DistanceToSegment(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                         const Eigen::Vector3d& b);

/// Distance from p to the nearest boundary edge of any loop of `polygon`.
double DistanceToBoundary(const Polygon2d& polygon, const Eigen::Vector2d& p);

/// Locates p in `polygon` (with holes, possibly non-convex): kOnBoundary within tol of any loop,
/// else kInside or kOutside by the even-odd rule (points in a hole are outside).
/// @param tol absolute length tolerance >= 0.
PointLocation LocatePoint(const Polygon2d& polygon, const Eigen::Vector2d& p, double tol);

/// Parameter intervals [s0, s1] (0 <= s0 < s1 <= 1, sorted, disjoint, maximal) of the segment
/// a + s (b - a) that lie strictly inside `polygon` (every point of an interval's interior is
/// inside, not on the boundary, within tol). Portions running along the boundary are excluded.
/// @param tol absolute length tolerance >= 0.
std::vector<std::array<double, 2>> ClipSegmentToPolygonInterior(const Polygon2d& polygon,
                                                                const Eigen::Vector2d& a,
                                                                const Eigen::Vector2d& b,
                                                                double tol);

/// Intersection of two convex polygons (each a counter-clockwise loop), counter-clockwise;
/// empty when they do not overlap (Sutherland-Hodgman clipping).
std::vector<Eigen::Vector2d> IntersectConvexPolygons(const std::vector<Eigen::Vector2d>& subject,
                                                     const std::vector<Eigen::Vector2d>& clip);

/// Area of the intersection of two triangles (each counter-clockwise), without allocating;
/// when `corners` is non-null the intersection's vertices are appended to it.
double TriangleOverlapArea(const std::array<Eigen::Vector2d, 3>& a,
                           const std::array<Eigen::Vector2d, 3>& b,
                           std::vector<Eigen::Vector2d>* corners = nullptr);

/// Intersection of two general polygons with holes (Boost.Geometry), as a list of polygons in
/// the orientation documented for Polygon2d, largest area first. Used for contact regions, not
/// for decisions (decisions use triangle clipping, which is robust for coincident edges).
/// Empty when the inputs are invalid for Boost.Geometry or do not overlap.
std::vector<Polygon2d> IntersectPolygons(const Polygon2d& p, const Polygon2d& q);

/// Convex hull of points, counter-clockwise, without collinear points (Andrew's monotone chain).
std::vector<Eigen::Vector2d> ConvexHull(std::vector<Eigen::Vector2d> points);

/// Closest points of two 3-D segments p0-p1 and q0-q1.
struct SegmentClosestPoints {
  /// Parameter on p0-p1 in [0, 1] and on q0-q1 in [0, 1].
  double s = 0.0;
  double t = 0.0;
  /// The closest points.
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  Eigen::Vector3d q = Eigen::Vector3d::Zero();
  /// |p - q|.
  double distance = 0.0;
};

/// Closest points between segments [p0, p1] and [q0, q1] (clamped; for parallel segments one of
/// the closest pairs). Degenerate (zero-length) segments are handled as points.
SegmentClosestPoints ClosestPointsOfSegments(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                                             const Eigen::Vector3d& q0, const Eigen::Vector3d& q1);

/// True when p lies within tol of the segment [a, b] and farther than tol (along it) from both
/// ends: a point strictly inside an edge, under the tolerance policy of this header.
bool PointInsideSegment(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                        const Eigen::Vector3d& b, double tol);

/// True when p lies within tol of the segment [a, b] and projects strictly between its ends
/// (parameter 0 < t < 1 along a + t (b - a), with no margin at the ends, unlike
/// PointInsideSegment): a point on an edge that splits it. When `t` is non-null it receives the
/// parameter, whatever the answer.
/// @pre a != b.
bool PointBetweenSegmentEnds(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                             const Eigen::Vector3d& b, double tol, double* t = nullptr);

/// Area vector of the closed 3-D loop points[loop[0]], points[loop[1]], ... by Newell's method:
/// twice the loop's area times its unit normal (counter-clockwise about it), summed from
/// `origin` (any point; one near the loop keeps the rounding small).
Eigen::Vector3d NewellVector(const std::vector<Eigen::Vector3d>& points,
                             const std::vector<int>& loop, const Eigen::Vector3d& origin);

/// True when the directions u and v (non-zero, any length) are parallel or antiparallel within
/// `angle_tol` [rad].
bool AreParallel(const Eigen::Vector3d& u, const Eigen::Vector3d& v, double angle_tol);

/// A right-handed orthonormal basis (u, v) of the plane with unit normal n (u × v = n), so that
/// loops counter-clockwise about n map to counter-clockwise 2-D loops under (u.dot(x), v.dot(x)).
/// Deterministic in n.
std::array<Eigen::Vector3d, 2> PlaneBasis(const Eigen::Vector3d& n);

}  // namespace cfplan
