#include "cfplan/core/triangle_contact.h"

#include <cmath>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "cfplan/core/random.h"
#include "cfplan/core/tolerances.h"

namespace cfplan {
namespace {

using Vec3 = Eigen::Vector3d;
constexpr double kTol = kDefaultRelativeContactTolerance;  // models of unit size

OrientedTriangle Tri(const Vec3& p0, const Vec3& p1, const Vec3& p2) {
  OrientedTriangle t;
  t.p_F = {p0, p1, p2};
  return t;
}

// A large floor triangle in z = 0, normal +z, containing the unit square around the origin.
OrientedTriangle Floor() { return Tri(Vec3(-4, -4, 0), Vec3(4, -4, 0), Vec3(0, 6, 0)); }

OrientedTriangle Flipped(OrientedTriangle t) {
  std::swap(t.p_F[1], t.p_F[2]);
  std::swap(t.on_face_boundary[0], t.on_face_boundary[2]);
  return t;
}

TriangleContact Classify(const OrientedTriangle& a, const OrientedTriangle& b) {
  const TriangleContact ab = ClassifyTrianglePair(a, b, kTol);
  const TriangleContact ba = ClassifyTrianglePair(b, a, kTol);
  EXPECT_EQ(ab, ba) << "classification is not symmetric: " << TriangleContactName(ab) << " vs "
                    << TriangleContactName(ba);
  return ab;
}

// A triangle hanging from a vertex at height z above the floor, leaning, whose other vertices
// are at height z + 1.
OrientedTriangle VertexDown(double z) {
  return Tri(Vec3(0, 0, z), Vec3(0.5, 0, z + 1), Vec3(0, 0.5, z + 1));
}

TEST(ClassifyTrianglePair, FarApartIsSeparate) {
  EXPECT_EQ(Classify(Floor(), VertexDown(1.0)), TriangleContact::kSeparate);
  EXPECT_EQ(Classify(Floor(), Tri(Vec3(10, 0, 0), Vec3(11, 0, 0), Vec3(10, 1, 0))),
            TriangleContact::kSeparate);
}

TEST(ClassifyTrianglePair, VertexOnFaceAtToleranceBoundary) {
  EXPECT_EQ(Classify(Floor(), VertexDown(2 * kTol)), TriangleContact::kSeparate);
  EXPECT_EQ(Classify(Floor(), VertexDown(0.5 * kTol)), TriangleContact::kTouching);
  EXPECT_EQ(Classify(Floor(), VertexDown(0.0)), TriangleContact::kTouching);
  EXPECT_EQ(Classify(Floor(), VertexDown(-0.5 * kTol)), TriangleContact::kTouching);
  // 2 tol deep: the surfaces cross.
  EXPECT_EQ(Classify(Floor(), VertexDown(-2 * kTol)), TriangleContact::kCrossing);
  EXPECT_EQ(Classify(Floor(), VertexDown(-10 * kTol)), TriangleContact::kCrossing);
}

TEST(ClassifyTrianglePair, VertexTouchingFromInsideCrosses) {
  // The triangle hangs below the floor from a vertex on it: A's surface is inside B.
  const OrientedTriangle below = Tri(Vec3(0, 0, 0), Vec3(0, 0.5, -1), Vec3(0.5, 0, -1));
  EXPECT_EQ(Classify(Floor(), below), TriangleContact::kCrossing);
  EXPECT_EQ(Classify(Floor(), Flipped(below)), TriangleContact::kCrossing);
  // The same shape above the floor only touches.
  EXPECT_EQ(Classify(Floor(), VertexDown(0.0)), TriangleContact::kTouching);
}

TEST(ClassifyTrianglePair, EdgeOnFaceTouchesWhenAboveAndCrossesWhenDipping) {
  // An edge along the x axis lying on the floor; the third vertex above or below.
  const OrientedTriangle above = Tri(Vec3(-1, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 1));
  const OrientedTriangle dipping = Tri(Vec3(-1, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, -1));
  EXPECT_EQ(Classify(Floor(), above), TriangleContact::kTouching);
  EXPECT_EQ(Classify(Floor(), Flipped(above)), TriangleContact::kTouching);
  EXPECT_EQ(Classify(Floor(), dipping), TriangleContact::kCrossing);
  EXPECT_EQ(Classify(Floor(), Flipped(dipping)), TriangleContact::kCrossing);
  // Within half the tolerance of the floor the triangle is coplanar: resting on the floor
  // (opposite normals) it touches; with the floor's own orientation the interiors overlap.
  const OrientedTriangle flat = Tri(Vec3(-1, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, -0.5 * kTol));
  EXPECT_EQ(Classify(Floor(), Flipped(flat)), TriangleContact::kTouching);
  EXPECT_EQ(Classify(Floor(), flat), TriangleContact::kCrossing);
}

TEST(ClassifyTrianglePair, DippingAtFaceBoundaryEdgeOnlyTouches) {
  // Right triangle b: legs on the x and y axes. A triangle dips below b from the line x = 0.
  OrientedTriangle b = Tri(Vec3(0, 0, 0), Vec3(2, 0, 0), Vec3(0, 2, 0));
  const OrientedTriangle a = Tri(Vec3(0, 0.5, 0), Vec3(0, 1.5, 0), Vec3(-1, 1, -1));
  // Edge 2 of b (from (0,2) to (0,0)) is an edge of the polyhedron: beyond it there is no more of
  // B's face, so a dipping outside it does not enter B (near this pair).
  EXPECT_EQ(Classify(b, a), TriangleContact::kTouching);
  // When edge 2 is a diagonal of the face's triangulation, the face continues beyond it and a
  // enters B's material.
  b.on_face_boundary[2] = false;
  EXPECT_EQ(Classify(b, a), TriangleContact::kCrossing);
  // Moved 2 tol inside b: b's interior, crossing regardless of the flag.
  b.on_face_boundary[2] = true;
  OrientedTriangle inside = a;
  for (Vec3& p : inside.p_F) p.x() += 2 * kTol;
  EXPECT_EQ(Classify(b, inside), TriangleContact::kCrossing);
  OrientedTriangle barely = a;
  for (Vec3& p : barely.p_F) p.x() += 0.5 * kTol;
  EXPECT_EQ(Classify(b, barely), TriangleContact::kTouching);
}

TEST(ClassifyTrianglePair, DippingAtTheEndOfADiagonalOnlyTouches) {
  // b is the triangle of a square face (0..2)^2 that does not own the face edge x = 0; its
  // diagonal ends at the corner (0, 2). A triangle dipping below the face from the line x = 0
  // (the face's boundary, owned by the other triangle) touches b only at that corner: touching.
  OrientedTriangle b = Tri(Vec3(2, 0, 0), Vec3(2, 2, 0), Vec3(0, 2, 0));
  b.on_face_boundary = {true, true, false};
  const OrientedTriangle a = Tri(Vec3(0, -1, 0), Vec3(0, 1, -2), Vec3(0, 3, 0));
  EXPECT_EQ(Classify(b, a), TriangleContact::kTouching);
  // The other triangle of the square owns x = 0 as a face edge: touching too.
  OrientedTriangle c = Tri(Vec3(0, 0, 0), Vec3(2, 0, 0), Vec3(0, 2, 0));
  c.on_face_boundary = {true, false, true};
  EXPECT_EQ(Classify(c, a), TriangleContact::kTouching);
}

TEST(ClassifyTrianglePair, DippingAtAVertexBetweenDiagonalsOnlyTouches) {
  // b's vertex (0, 0) is a corner of its face (e.g. of a hole) where two diagonals of the
  // face's triangulation meet; a triangle dipping below from a line through that corner alone
  // touches the face's boundary, not its interior.
  OrientedTriangle b = Tri(Vec3(0, 0, 0), Vec3(4, 4, 0), Vec3(-4, 4, 0));
  b.on_face_boundary = {false, true, false};
  const OrientedTriangle a = Tri(Vec3(-1, 0, 0), Vec3(1, 0, 0), Vec3(0, -1, -1));
  EXPECT_EQ(Classify(b, a), TriangleContact::kTouching);
  // Moved 2 tol into b (away from the corner), the same triangle enters B.
  OrientedTriangle inside = a;
  for (Vec3& p : inside.p_F) p.y() += 2 * kTol;
  EXPECT_EQ(Classify(b, inside), TriangleContact::kCrossing);
}

TEST(ClassifyTrianglePair, TransversalCrossing) {
  const OrientedTriangle vertical = Tri(Vec3(-1, 0, -1), Vec3(1, 0, -1), Vec3(0, 0, 1));
  EXPECT_EQ(Classify(Floor(), vertical), TriangleContact::kCrossing);
  EXPECT_EQ(Classify(Floor(), Flipped(vertical)), TriangleContact::kCrossing);
}

TEST(ClassifyTrianglePair, CrossingPlanesWithDisjointSectionsAreSeparateOrTouching) {
  // Both triangles cross the other's plane, but their intersection segments do not overlap.
  const OrientedTriangle a = Tri(Vec3(0, -1, -1), Vec3(0, 1, -1), Vec3(0, 0, 1));     // x = 0
  const OrientedTriangle far = Tri(Vec3(0.5, 0, -1), Vec3(3, 0, -1), Vec3(2, 0, 1));  // y = 0
  EXPECT_EQ(Classify(a, far), TriangleContact::kSeparate);
  // Sections meeting end to end at a point (overlap length 0): edges cross, touching.
  const OrientedTriangle meet = Tri(Vec3(0, 0, 0), Vec3(3, 0, -1), Vec3(2, 0, 1));
  EXPECT_EQ(Classify(a, meet), TriangleContact::kTouching);
  // Overlap of half the tolerance: touching; of twice the tolerance: crossing.
  const OrientedTriangle half = Tri(Vec3(-0.5 * kTol, 0, 0), Vec3(3, 0, -1), Vec3(2, 0, 1));
  EXPECT_EQ(Classify(a, half), TriangleContact::kTouching);
  const OrientedTriangle twice = Tri(Vec3(-2 * kTol, 0, 0), Vec3(3, 0, -1), Vec3(2, 0, 1));
  EXPECT_EQ(Classify(a, twice), TriangleContact::kCrossing);
}

TEST(ClassifyTrianglePair, EdgeEdgeCrossingTouches) {
  // Two triangles meeting at a single point interior to one edge of each (e-e-c), convex sides
  // apart.
  const OrientedTriangle a = Tri(Vec3(-1, 0, 0), Vec3(1, 0, 0), Vec3(0, 0, 1));   // edge on x
  const OrientedTriangle b = Tri(Vec3(0, -1, 0), Vec3(0, 1, 0), Vec3(0, 0, -1));  // edge on y
  EXPECT_EQ(Classify(a, b), TriangleContact::kTouching);
  EXPECT_EQ(Classify(a, Flipped(b)), TriangleContact::kTouching);
}

TEST(ClassifyTrianglePair, CoplanarOppositeNormalsTouch) {
  const OrientedTriangle top = Flipped(Tri(Vec3(-1, -1, 0), Vec3(1, -1, 0), Vec3(0, 1, 0)));
  EXPECT_EQ(Classify(Floor(), top), TriangleContact::kTouching);
  OrientedTriangle near = top;
  for (Vec3& p : near.p_F) p.z() -= 0.5 * kTol;
  EXPECT_EQ(Classify(Floor(), near), TriangleContact::kTouching);
  // Coplanar but beside the floor triangle: separate.
  OrientedTriangle beside = top;
  for (Vec3& p : beside.p_F) p.x() += 20;
  EXPECT_EQ(Classify(Floor(), beside), TriangleContact::kSeparate);
}

TEST(ClassifyTrianglePair, CoplanarSameNormalsCrossWhenInteriorsOverlap) {
  const OrientedTriangle same = Tri(Vec3(-1, -1, 0), Vec3(1, -1, 0), Vec3(0, 1, 0));
  EXPECT_EQ(Classify(Floor(), same), TriangleContact::kCrossing);
  // Sharing only an edge (two triangles of one face, side by side): touching.
  const OrientedTriangle left = Tri(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0));
  const OrientedTriangle right = Tri(Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0));
  EXPECT_EQ(Classify(left, right), TriangleContact::kTouching);
  // Overlapping by half the tolerance: touching; by a visible amount: crossing.
  OrientedTriangle shifted = right;
  for (Vec3& p : shifted.p_F) p -= Vec3(0.5 * kTol, 0.5 * kTol, 0) / std::sqrt(2.0);
  EXPECT_EQ(Classify(left, shifted), TriangleContact::kTouching);
  for (Vec3& p : shifted.p_F) p -= Vec3(0.1, 0.1, 0);
  EXPECT_EQ(Classify(left, shifted), TriangleContact::kCrossing);
}

TEST(ClassifyTrianglePair, ZeroAreaTriangleNeverCrosses) {
  const OrientedTriangle sliver = Tri(Vec3(0, 0, -1), Vec3(0, 0, 0), Vec3(0, 0, 1));
  EXPECT_EQ(Classify(Floor(), sliver), TriangleContact::kTouching);
  const OrientedTriangle far = Tri(Vec3(0, 0, 1), Vec3(0, 0, 2), Vec3(0, 0, 3));
  EXPECT_EQ(Classify(Floor(), far), TriangleContact::kSeparate);
}

TEST(ClassifyTrianglePair, InvariantUnderRigidMotionAndSymmetricOnRandomPairs) {
  RandomGenerator rng(7);
  auto random_point = [&] {
    return Vec3(rng.Uniform(-1, 1), rng.Uniform(-1, 1), rng.Uniform(-1, 1));
  };
  const Eigen::Isometry3d X =
      Eigen::Translation3d(0.3, -0.2, 0.1) * Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized());
  int crossing = 0, separate = 0;
  for (int i = 0; i < 300; ++i) {
    const OrientedTriangle a = Tri(random_point(), random_point(), random_point());
    const OrientedTriangle b = Tri(random_point(), random_point(), random_point());
    const TriangleContact c = Classify(a, b);
    OrientedTriangle Xa = a, Xb = b;
    for (Vec3& p : Xa.p_F) p = X * p;
    for (Vec3& p : Xb.p_F) p = X * p;
    EXPECT_EQ(ClassifyTrianglePair(Xa, Xb, kTol), c);
    // Generic random triangles never touch; they cross exactly when they intersect.
    const double distance = TriangleDistance(a.p_F, b.p_F);
    EXPECT_EQ(c == TriangleContact::kCrossing, distance <= kTol) << "pair " << i;
    crossing += c == TriangleContact::kCrossing;
    separate += c == TriangleContact::kSeparate;
  }
  EXPECT_GT(crossing, 20);
  EXPECT_GT(separate, 20);
}

// The penetration tests pass each triangle's normal computed once in its part's frame and
// rotated with the part: the verdict must be the one from the placed vertices, also on the
// touching cases at the tolerance boundary.
TEST(TrianglesCross, PrecomputedRotatedNormalsGiveTheSameVerdict) {
  RandomGenerator rng(11);
  auto random_point = [&] {
    return Vec3(rng.Uniform(-1, 1), rng.Uniform(-1, 1), rng.Uniform(-1, 1));
  };
  const Eigen::Isometry3d X =
      Eigen::Translation3d(0.3, -0.2, 0.1) * Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized());
  auto placed = [&](OrientedTriangle t) {
    for (Vec3& p : t.p_F) p = X * p;
    return t;
  };
  std::vector<std::pair<OrientedTriangle, OrientedTriangle>> cases;
  for (int i = 0; i < 300; ++i) {
    cases.emplace_back(Tri(random_point(), random_point(), random_point()),
                       Tri(random_point(), random_point(), random_point()));
  }
  for (double z : {-2.0 * kTol, -kTol, -0.5 * kTol, 0.0, 0.5 * kTol, kTol, 2.0 * kTol}) {
    cases.emplace_back(VertexDown(z), Floor());
    cases.emplace_back(Flipped(VertexDown(z)), Floor());
  }
  int crossing = 0;
  for (const auto& [a, b] : cases) {
    const OrientedTriangle Xa = placed(a), Xb = placed(b);
    const bool expected = TrianglesCross(Xa, Xb, kTol);
    const Vec3 n_a = X.linear() * TriangleUnitNormal(a.p_F);
    const Vec3 n_b = X.linear() * TriangleUnitNormal(b.p_F);
    EXPECT_EQ(TrianglesCross(Xa, n_a, Xb, n_b, kTol), expected);
    crossing += expected;
  }
  EXPECT_GT(crossing, 20);
  EXPECT_LT(crossing, static_cast<int>(cases.size()) - 20);
}

TEST(TriangleDistance, KnownDistances) {
  const std::array<Vec3, 3> t = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)};
  EXPECT_DOUBLE_EQ(PointTriangleDistance(Vec3(0.2, 0.2, 3), t), 3.0);
  EXPECT_DOUBLE_EQ(PointTriangleDistance(Vec3(-3, -4, 0), t), 5.0);
  EXPECT_NEAR(PointTriangleDistance(Vec3(1, 1, 0), t), std::sqrt(0.5), 1e-15);
  EXPECT_DOUBLE_EQ(
      SegmentSegmentDistance(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0.5, -1, 2), Vec3(0.5, 1, 2)), 2.0);
  // Parallel, overlapping segments.
  EXPECT_DOUBLE_EQ(
      SegmentSegmentDistance(Vec3(0, 0, 0), Vec3(2, 0, 0), Vec3(1, 1, 0), Vec3(3, 1, 0)), 1.0);
  // A triangle piercing another: distance 0 although no vertex or edge pair is close.
  const std::array<Vec3, 3> big = {Vec3(-5, -5, 0), Vec3(5, -5, 0), Vec3(0, 5, 0)};
  const std::array<Vec3, 3> pierce = {Vec3(0, 0, -1), Vec3(0.1, 0, 1), Vec3(0, 0.1, 1)};
  EXPECT_LT(TriangleDistance(big, pierce), 1e-15);
  const std::array<Vec3, 3> above = {Vec3(0, 0, 1), Vec3(0.1, 0, 2), Vec3(0, 0.1, 2)};
  EXPECT_DOUBLE_EQ(TriangleDistance(big, above), 1.0);
}

}  // namespace
}  // namespace cfplan
