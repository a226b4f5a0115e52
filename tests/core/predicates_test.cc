#include "cfplan/core/predicates.h"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "test_utilities/expect.h"

namespace cfplan {
namespace {

constexpr double kTol = 1e-9;

// L-shaped outline (non-convex, reflex corner at (1, 1)).
Polygon2d LPolygon() { return {{{0, 0}, {3, 0}, {3, 1}, {1, 1}, {1, 3}, {0, 3}}}; }

// Square [0, 4]^2 with a square hole [1.5, 2.5]^2 (clockwise).
Polygon2d SquareWithHole() {
  return {{{0, 0}, {4, 0}, {4, 4}, {0, 4}}, {{1.5, 1.5}, {1.5, 2.5}, {2.5, 2.5}, {2.5, 1.5}}};
}

TEST(SignedDistanceToPlane, PositiveOnNormalSide) {
  const Eigen::Vector3d n(0, 0, 1);
  EXPECT_DOUBLE_EQ(SignedDistanceToPlane(n, 2.0, Eigen::Vector3d(5, -1, 3)), 1.0);
  EXPECT_DOUBLE_EQ(SignedDistanceToPlane(n, 2.0, Eigen::Vector3d(0, 0, 1.5)), -0.5);
}

TEST(SignedArea, OrientationAndHoles) {
  EXPECT_DOUBLE_EQ(SignedArea(LPolygon()[0]), 5.0);
  const Polygon2d L = LPolygon();
  std::vector<Eigen::Vector2d> reversed(L[0].rbegin(), L[0].rend());
  EXPECT_DOUBLE_EQ(SignedArea(reversed), -5.0);
  EXPECT_DOUBLE_EQ(SignedArea(SquareWithHole()), 15.0);
}

TEST(LocatePoint, NonConvexPolygonNearReflexCorner) {
  const Polygon2d L = LPolygon();
  EXPECT_EQ(LocatePoint(L, {0.9, 0.9}, kTol), PointLocation::kInside);
  EXPECT_EQ(LocatePoint(L, {1.0 - 1e-6, 1.0 - 1e-6}, kTol), PointLocation::kInside);
  EXPECT_EQ(LocatePoint(L, {1.1, 1.1}, kTol), PointLocation::kOutside);
  EXPECT_EQ(LocatePoint(L, {2.0, 2.0}, kTol), PointLocation::kOutside);
  EXPECT_EQ(LocatePoint(L, {1.0, 1.0}, kTol), PointLocation::kOnBoundary);
  EXPECT_EQ(LocatePoint(L, {2.0, 1.0 + 0.5 * kTol}, kTol), PointLocation::kOnBoundary);
  EXPECT_EQ(LocatePoint(L, {2.0, 1.0 + 2.0 * kTol}, kTol), PointLocation::kOutside);
  EXPECT_EQ(LocatePoint(L, {2.0, 1.0 - 2.0 * kTol}, kTol), PointLocation::kInside);
  // A ray through a vertex must not double count.
  EXPECT_EQ(LocatePoint(L, {0.5, 1.0}, kTol), PointLocation::kInside);
  EXPECT_EQ(LocatePoint(L, {-0.5, 1.0}, kTol), PointLocation::kOutside);
}

TEST(LocatePoint, PointsInHoleAreOutside) {
  const Polygon2d P = SquareWithHole();
  EXPECT_EQ(LocatePoint(P, {2.0, 2.0}, kTol), PointLocation::kOutside);
  EXPECT_EQ(LocatePoint(P, {1.0, 2.0}, kTol), PointLocation::kInside);
  EXPECT_EQ(LocatePoint(P, {1.5, 2.0}, kTol), PointLocation::kOnBoundary);
  EXPECT_EQ(LocatePoint(P, {3.0, 3.0}, kTol), PointLocation::kInside);
}

TEST(DistanceToBoundary, NearestLoopEdge) {
  EXPECT_NEAR(DistanceToBoundary(SquareWithHole(), {1.0, 2.0}), 0.5, 1e-15);
  // Nearest: the reflex corner (1, 1).
  EXPECT_NEAR(DistanceToBoundary(LPolygon(), {0.9, 0.9}), 0.1 * std::sqrt(2.0), 1e-15);
  EXPECT_NEAR(DistanceToBoundary(LPolygon(), {0.5, 2.0}), 0.5, 1e-15);
}

TEST(ClipSegmentToPolygonInterior, CrossesNonConvexPolygonTwice) {
  // Horizontal line y = 2 through the L: inside only for x in (0, 1).
  auto iv = ClipSegmentToPolygonInterior(LPolygon(), {-1, 2}, {4, 2}, kTol);
  ASSERT_EQ(iv.size(), 1u);
  EXPECT_NEAR(iv[0][0], 0.2, 1e-12);
  EXPECT_NEAR(iv[0][1], 0.4, 1e-12);
  iv = ClipSegmentToPolygonInterior(SquareWithHole(), {0.5, 2}, {3.5, 2}, kTol);
  ASSERT_EQ(iv.size(), 2u);
  EXPECT_NEAR(iv[0][0], 0.0, 1e-12);
  EXPECT_NEAR(iv[0][1], 1.0 / 3.0, 1e-12);
  EXPECT_NEAR(iv[1][0], 2.0 / 3.0, 1e-12);
  EXPECT_NEAR(iv[1][1], 1.0, 1e-12);
}

TEST(ClipSegmentToPolygonInterior, SegmentAlongBoundaryIsNotInside) {
  // Along the L's floor top y = 1 (boundary) and along the outer edge x = 0.
  EXPECT_TRUE(ClipSegmentToPolygonInterior(LPolygon(), {1.5, 1}, {2.5, 1}, kTol).empty());
  EXPECT_TRUE(ClipSegmentToPolygonInterior(LPolygon(), {0, -1}, {0, 4}, kTol).empty());
  // Partly along the boundary, partly inside: from (0.5, 1) to (2, 1): inside on (0.5, 1).
  const auto iv = ClipSegmentToPolygonInterior(LPolygon(), {0.5, 1}, {2, 1}, kTol);
  ASSERT_EQ(iv.size(), 1u);
  EXPECT_NEAR(iv[0][0], 0.0, 1e-12);
  EXPECT_NEAR(iv[0][1], 1.0 / 3.0, 1e-12);
  // Just inside by 2 tol: all of it is inside.
  const auto in =
      ClipSegmentToPolygonInterior(LPolygon(), {1.5, 1 - 2 * kTol}, {2.5, 1 - 2 * kTol}, kTol);
  ASSERT_EQ(in.size(), 1u);
  EXPECT_DOUBLE_EQ(in[0][1] - in[0][0], 1.0);
}

TEST(IntersectConvexPolygons, OverlapOfSquaresAndDisjoint) {
  const std::vector<Eigen::Vector2d> a = {{0, 0}, {2, 0}, {2, 2}, {0, 2}};
  const std::vector<Eigen::Vector2d> b = {{1, 1}, {3, 1}, {3, 3}, {1, 3}};
  EXPECT_NEAR(SignedArea(IntersectConvexPolygons(a, b)), 1.0, 1e-15);
  const std::vector<Eigen::Vector2d> c = {{5, 5}, {6, 5}, {6, 6}};
  EXPECT_TRUE(IntersectConvexPolygons(a, c).empty());
  // Sharing only an edge: zero area.
  const std::vector<Eigen::Vector2d> d = {{2, 0}, {3, 0}, {3, 2}, {2, 2}};
  EXPECT_NEAR(SignedArea(IntersectConvexPolygons(a, d)), 0.0, 1e-15);
}

TEST(TriangleOverlapArea, AgreesWithPolygonClipping) {
  const std::array<Eigen::Vector2d, 3> a = {{{0, 0}, {4, 0}, {0, 4}}};
  const std::array<Eigen::Vector2d, 3> b = {{{1, -1}, {3, 3}, {-1, 3}}};
  std::vector<Eigen::Vector2d> corners;
  const double area = TriangleOverlapArea(a, b, &corners);
  const double expected =
      SignedArea(IntersectConvexPolygons({a.begin(), a.end()}, {b.begin(), b.end()}));
  EXPECT_GT(expected, 0.0);
  EXPECT_NEAR(area, expected, 1e-12);
  EXPECT_NEAR(SignedArea(corners), expected, 1e-12);
  // Star of David: the overlap is a hexagon of 2/3 of each triangle's area.
  const std::array<Eigen::Vector2d, 3> up = {{{-1, -1}, {1, -1}, {0, 1}}};
  const std::array<Eigen::Vector2d, 3> down = {{{1, 1.0 / 3}, {-1, 1.0 / 3}, {0, -5.0 / 3}}};
  corners.clear();
  EXPECT_NEAR(TriangleOverlapArea(up, down, &corners), 2.0 * 2.0 / 3.0, 1e-12);
  EXPECT_EQ(corners.size(), 6u);
  // Disjoint and edge-sharing triangles.
  const std::array<Eigen::Vector2d, 3> far = {{{10, 10}, {11, 10}, {10, 11}}};
  EXPECT_EQ(TriangleOverlapArea(a, far), 0.0);
  const std::array<Eigen::Vector2d, 3> neighbour = {{{4, 0}, {4, 4}, {0, 4}}};
  EXPECT_NEAR(TriangleOverlapArea(a, neighbour), 0.0, 1e-12);
}

TEST(IntersectPolygons, NonConvexAndHoles) {
  // L with the square [0.5, 2] x [0.5, 2]: the overlap is an L of area 2.25 - 1 = 1.25.
  const Polygon2d square = {{{0.5, 0.5}, {2, 0.5}, {2, 2}, {0.5, 2}}};
  auto overlap = IntersectPolygons(LPolygon(), square);
  ASSERT_EQ(overlap.size(), 1u);
  EXPECT_NEAR(SignedArea(overlap[0]), 1.25, 1e-12);
  EXPECT_GT(SignedArea(overlap[0][0]), 0.0);  // outer counter-clockwise
  // The square with a hole and a covering square: one polygon with a hole.
  const Polygon2d cover = {{{1, 1}, {3, 1}, {3, 3}, {1, 3}}};
  overlap = IntersectPolygons(SquareWithHole(), cover);
  ASSERT_EQ(overlap.size(), 1u);
  ASSERT_EQ(overlap[0].size(), 2u);
  EXPECT_NEAR(SignedArea(overlap[0]), 3.0, 1e-12);
  EXPECT_LT(SignedArea(overlap[0][1]), 0.0);  // hole clockwise
}

TEST(ConvexHull, DropsInteriorAndCollinearPoints) {
  const auto hull = ConvexHull({{0, 0}, {1, 0}, {2, 0}, {2, 2}, {1, 1}, {0, 2}, {0, 0}});
  ASSERT_EQ(hull.size(), 4u);
  EXPECT_NEAR(SignedArea(hull), 4.0, 1e-15);
}

TEST(ClosestPointsOfSegments, CrossingSkewAndEndpoints) {
  // Skew: x-axis segment and a y-direction segment one unit above at x = 0.5.
  auto cp = ClosestPointsOfSegments({0, 0, 0}, {1, 0, 0}, {0.5, -1, 1}, {0.5, 1, 1});
  EXPECT_NEAR(cp.s, 0.5, 1e-15);
  EXPECT_NEAR(cp.t, 0.5, 1e-15);
  EXPECT_NEAR(cp.distance, 1.0, 1e-15);
  // Closest at an end of the first segment.
  cp = ClosestPointsOfSegments({0, 0, 0}, {1, 0, 0}, {2, -1, 0}, {2, 1, 0});
  EXPECT_DOUBLE_EQ(cp.s, 1.0);
  EXPECT_NEAR(cp.distance, 1.0, 1e-15);
  // Parallel segments.
  cp = ClosestPointsOfSegments({0, 0, 0}, {1, 0, 0}, {0.5, 2, 0}, {3, 2, 0});
  EXPECT_NEAR(cp.distance, 2.0, 1e-15);
  // Degenerate segment (a point).
  cp = ClosestPointsOfSegments({0, 0, 0}, {0, 0, 0}, {-1, 1, 0}, {1, 1, 0});
  EXPECT_NEAR(cp.t, 0.5, 1e-15);
  EXPECT_NEAR(cp.distance, 1.0, 1e-15);
}

TEST(PointBetweenSegmentEnds, StrictlyBetweenWithoutEndMargin) {
  const Eigen::Vector3d a(0.2, -1.2, 0.5), b(2.2, -1.2, 0.5);
  double t = -1.0;
  EXPECT_TRUE(PointBetweenSegmentEnds({0.7, -1.2, 0.5 + 0.5e-3}, a, b, 1e-3, &t));
  EXPECT_NEAR(t, 0.25, 1e-15);
  // Near an end is still between (unlike PointInsideSegment), on an end or past it is not.
  EXPECT_TRUE(PointBetweenSegmentEnds({0.2 + 1e-6, -1.2, 0.5}, a, b, 1e-3));
  EXPECT_FALSE(PointInsideSegment({0.2 + 1e-6, -1.2, 0.5}, a, b, 1e-3));
  EXPECT_FALSE(PointBetweenSegmentEnds(a, a, b, 1e-3, &t));
  EXPECT_EQ(t, 0.0);
  EXPECT_FALSE(PointBetweenSegmentEnds({2.3, -1.2, 0.5}, a, b, 1e-3, &t));
  EXPECT_NEAR(t, 1.05, 1e-14);
  // Farther than the tolerance from the segment.
  EXPECT_FALSE(PointBetweenSegmentEnds({0.7, -1.2, 0.5 + 2e-3}, a, b, 1e-3));
}

TEST(NewellVector, TwiceTheAreaAlongTheNormal) {
  // A non-convex L in the plane z = 0.5, counter-clockwise about +z, area 5; any origin.
  const std::vector<Eigen::Vector3d> points{{0, 0, 0.5}, {3, 0, 0.5}, {3, 1, 0.5},
                                            {1, 1, 0.5}, {1, 3, 0.5}, {0, 3, 0.5}};
  const std::vector<int> loop{0, 1, 2, 3, 4, 5};
  for (const Eigen::Vector3d& origin : {points[0], Eigen::Vector3d(-2.5, 7.0, 1.2)}) {
    EXPECT_TRUE(testing::MatricesNear(NewellVector(points, loop, origin), Eigen::Vector3d(0, 0, 10),
                                      1e-12));
  }
  const std::vector<int> reversed(loop.rbegin(), loop.rend());
  EXPECT_TRUE(testing::MatricesNear(NewellVector(points, reversed, points[0]),
                                    Eigen::Vector3d(0, 0, -10), 1e-12));
}

TEST(AreParallel, AngleTolerance) {
  const Eigen::Vector3d x(1, 0, 0);
  EXPECT_TRUE(AreParallel(x, Eigen::Vector3d(-3, 0, 0), 1e-9));
  EXPECT_TRUE(AreParallel(x, Eigen::Vector3d(1, 0.5e-9, 0), 1e-9));
  EXPECT_FALSE(AreParallel(x, Eigen::Vector3d(1, 2e-9, 0), 1e-9));
  EXPECT_FALSE(AreParallel(x, Eigen::Vector3d(0, 1, 0), 1e-9));
}

TEST(PlaneBasis, RightHandedAndOrthonormal) {
  for (const Eigen::Vector3d& n :
       {Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(0, -1, 0), Eigen::Vector3d(1, 1, 1).normalized(),
        Eigen::Vector3d(-0.3, 0.2, -0.9).normalized()}) {
    const auto basis = PlaneBasis(n);
    EXPECT_NEAR(basis[0].norm(), 1.0, 1e-15);
    EXPECT_NEAR(basis[1].norm(), 1.0, 1e-15);
    EXPECT_NEAR(basis[0].dot(n), 0.0, 1e-15);
    EXPECT_TRUE(testing::MatricesNear(basis[0].cross(basis[1]), n, 1e-15));
  }
}

}  // namespace
}  // namespace cfplan
