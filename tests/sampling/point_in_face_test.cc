// PointInFace (sampling/src/sampling_geometry.h, private to cfplan_sampling), the on-element test
// of the contact-event search, against core's LocatePoint on the same face polygon: inclusive, it
// holds the points inside or within tol of the boundary; strict, the points inside and farther
// than tol from it. Its shortcuts (the outer loop's box, the boxes of the edges widened by tol)
// must not change either answer, least of all near the boundary, at the ends of the edges and in
// the notch of a non-convex face.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include <Eigen/Geometry>

#include "cfplan/core/constants.h"
#include "cfplan/core/predicates.h"
#include "cfplan/core/random.h"
#include "sampling_geometry.h"
#include "test_utilities/contact_fixtures.h"

namespace cfplan::sampling_internal {
namespace {

// An L-shaped plate with a square hole through its long arm, 0.52 thick.
Polyhedron MakeHoledL() {
  const std::vector<Eigen::Vector2d> outer = {{0.0, 0.0},  {4.8, 0.0},  {4.8, 1.2},
                                              {1.25, 1.2}, {1.25, 3.6}, {0.0, 3.6}};
  const std::vector<Eigen::Vector2d> hole = {{2.1, 0.35}, {2.1, 0.8}, {2.65, 0.8}, {2.65, 0.35}};
  return testing::MakeExtrusion({outer, hole}, 0.0, 0.52, "holed_l");
}

// Points of the face's plane (in P): uniform over its box widened by 3 tol, and at 0.5, 0.99,
// 1.01 and 1.5 tol from points of its edges (their ends included), in random directions.
std::vector<Eigen::Vector3d> PointsAround(const FacePolygon& face, double tol,
                                          RandomGenerator& random) {
  auto in_plane = [&](const Eigen::Vector2d& q) {
    return Eigen::Vector3d(face.R_PF * Eigen::Vector3d(q.x(), q.y(), 0.0) + face.p_PF);
  };
  std::vector<Eigen::Vector3d> points;
  const Eigen::Vector2d lo = face.box_F.min().array() - 3.0 * tol;
  const Eigen::Vector2d hi = face.box_F.max().array() + 3.0 * tol;
  for (int i = 0; i < 4000; ++i) {
    points.push_back(
        in_plane(Eigen::Vector2d(random.Uniform(lo.x(), hi.x()), random.Uniform(lo.y(), hi.y()))));
  }
  for (const auto& loop : face.loops) {
    for (std::size_t i = 0; i < loop.size(); ++i) {
      const Eigen::Vector2d& a = loop[i];
      const Eigen::Vector2d& b = loop[(i + 1) % loop.size()];
      for (int k = 0; k < 200; ++k) {
        const double s = k < 40 ? 0.0 : random.Uniform01();  // the first 40 at the edge's end
        const double phi = random.Uniform(-kPi, kPi);
        for (double distance : {0.5 * tol, 0.99 * tol, 1.01 * tol, 1.5 * tol}) {
          const Eigen::Vector2d q =
              a + s * (b - a) + distance * Eigen::Vector2d(std::cos(phi), std::sin(phi));
          points.push_back(in_plane(q));
        }
      }
    }
  }
  return points;
}

TEST(PointInFace, AgreesWithLocatePointInsideNearAndOutsideANonConvexFaceWithAHole) {
  const Polyhedron P = MakeHoledL();
  const PolyhedronTables tables = BuildTables(P);
  const FaceIndex top = testing::FindFace(P, Eigen::Vector3d::UnitZ(), {0.6, 0.6, 0.52});
  ASSERT_TRUE(top.is_valid());
  const FacePolygon& face = tables.faces[top.value()];
  RandomGenerator random(20261225);
  for (double tol : {0.01, 0.0004}) {
    int near_boundary = 0, inside = 0;
    for (const Eigen::Vector3d& p : PointsAround(face, tol, random)) {
      const Eigen::Vector2d q = (face.R_PF.transpose() * (p - face.p_PF)).head<2>();
      const PointLocation where = LocatePoint(face.loops, q, tol);
      near_boundary += where == PointLocation::kOnBoundary;
      inside += where == PointLocation::kInside;
      EXPECT_EQ(PointInFace(tables, top.value(), p, tol, true), where != PointLocation::kOutside)
          << "inclusive, tol " << tol << ", at " << q.transpose();
      EXPECT_EQ(PointInFace(tables, top.value(), p, tol, false), where == PointLocation::kInside)
          << "strict, tol " << tol << ", at " << q.transpose();
    }
    // The points reach every answer: inside, near the boundary and outside (the notch, the
    // hole and around the face).
    EXPECT_GT(near_boundary, 1000);
    EXPECT_GT(inside, 1000);
  }
}

}  // namespace
}  // namespace cfplan::sampling_internal
