#include "cfplan/core/triangulation.h"

#include <cmath>

#include <Eigen/Geometry>

#include <gtest/gtest.h>

#include "cfplan/core/constants.h"
#include "cfplan/core/random.h"
#include "test_utilities/expect.h"

namespace cfplan {
namespace {

using Loop = std::vector<Eigen::Vector2d>;

double SignedArea(const Loop& loop) {
  double sum = 0.0;
  for (std::size_t i = 0; i < loop.size(); ++i) {
    const auto& p = loop[i];
    const auto& q = loop[(i + 1) % loop.size()];
    sum += p.x() * q.y() - q.x() * p.y();
  }
  return 0.5 * sum;
}

// Checks that the triangles are counter-clockwise, use every corner, and cover exactly the
// polygon: their areas sum to the polygon's area, and sample points inside the polygon are in
// exactly one triangle while points in holes or outside are in none.
void ExpectExactCover(const std::vector<Loop>& loops) {
  const auto triangles = TriangulatePolygon(loops);
  Loop all;
  for (const Loop& loop : loops) all.insert(all.end(), loop.begin(), loop.end());
  double polygon_area = 0.0;
  for (const Loop& loop : loops) polygon_area += SignedArea(loop);
  double area = 0.0;
  std::vector<bool> used(all.size(), false);
  for (const auto& t : triangles) {
    const Eigen::Vector2d a = all[t[0]], b = all[t[1]], c = all[t[2]];
    const double twice = (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
    EXPECT_GT(twice, 0.0);
    area += 0.5 * twice;
    for (int i : t) used[i] = true;
  }
  EXPECT_NEAR(area, polygon_area, 1e-12 * std::abs(polygon_area));
  for (std::size_t i = 0; i < used.size(); ++i) EXPECT_TRUE(used[i]) << "corner " << i;
  // Point-in-polygon by crossing count over every loop (even-odd = inside the polygon).
  auto inside_polygon = [&](const Eigen::Vector2d& p) {
    bool inside = false;
    for (const Loop& loop : loops) {
      for (std::size_t i = 0, j = loop.size() - 1; i < loop.size(); j = i++) {
        if ((loop[i].y() > p.y()) != (loop[j].y() > p.y()) &&
            p.x() <
                (loop[j].x() - loop[i].x()) * (p.y() - loop[i].y()) / (loop[j].y() - loop[i].y()) +
                    loop[i].x()) {
          inside = !inside;
        }
      }
    }
    return inside;
  };
  auto in_triangle = [&](const std::array<int, 3>& t, const Eigen::Vector2d& p) {
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector2d a = all[t[k]], b = all[t[(k + 1) % 3]];
      if ((b - a).x() * (p - a).y() - (b - a).y() * (p - a).x() <= 0.0) return false;
    }
    return true;
  };
  Eigen::AlignedBox2d box;
  for (const auto& p : all) box.extend(p);
  const int n = 37;  // Irrational-ish grid offsets avoid hitting edges exactly.
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const Eigen::Vector2d p =
          box.min() + Eigen::Vector2d((i + 0.5123) / n, (j + 0.4871) / n).cwiseProduct(box.sizes());
      int count = 0;
      for (const auto& t : triangles) count += in_triangle(t, p) ? 1 : 0;
      EXPECT_EQ(count, inside_polygon(p) ? 1 : 0) << p.transpose();
    }
  }
}

TEST(TriangulatePolygon, Square) {
  ExpectExactCover({{{0, 0}, {1, 0}, {1, 1}, {0, 1}}});
  EXPECT_EQ(TriangulatePolygon({{{0, 0}, {1, 0}, {1, 1}, {0, 1}}}).size(), 2u);
}

TEST(TriangulatePolygon, NonConvexLAndU) {
  ExpectExactCover({{{0, 0}, {80, 0}, {80, 20}, {20, 20}, {20, 80}, {0, 80}}});
  ExpectExactCover({{{0, 0}, {60, 0}, {60, 60}, {40, 60}, {40, 20}, {20, 20}, {20, 60}, {0, 60}}});
}

TEST(TriangulatePolygon, CombWithManyReflexCorners) {
  Loop comb = {{0, 0}, {10, 0}};
  for (int k = 4; k >= 0; --k) {
    comb.emplace_back(2.0 * k + 2.0, 5.0);
    comb.emplace_back(2.0 * k + 1.0, 1.0);
  }
  comb.emplace_back(0, 5);
  ExpectExactCover({comb});
}

TEST(TriangulatePolygon, SquareWithHole) {
  ExpectExactCover({{{0, 0}, {4, 0}, {4, 4}, {0, 4}}, {{1, 1}, {1, 3}, {3, 3}, {3, 1}}});
}

TEST(TriangulatePolygon, RectangleWithOffCentreHoleLikeFactoryPlate) {
  ExpectExactCover({{{-12.5, -12.5}, {12.5, -12.5}, {12.5, 12.5}, {-12.5, 12.5}},
                    {{-4.072, -3.567}, {-4.072, 3.567}, {4.072, 3.567}, {4.072, -3.567}}});
}

TEST(TriangulatePolygon, NonConvexPolygonWithSeveralHoles) {
  // A U shape with two square holes in the base and one in a wall, plus a 12-gon hole.
  Loop twelve;
  for (int k = 11; k >= 0; --k) {
    const double angle = 2.0 * kPi * k / 12.0;
    twelve.emplace_back(50 + 4 * std::cos(angle), 10 + 4 * std::sin(angle));
  }
  ExpectExactCover({{{0, 0}, {60, 0}, {60, 60}, {40, 60}, {40, 20}, {20, 20}, {20, 60}, {0, 60}},
                    {{2, 2}, {2, 8}, {8, 8}, {8, 2}},
                    {{22, 2}, {22, 8}, {28, 8}, {28, 2}},
                    {{5, 30}, {5, 50}, {15, 50}, {15, 30}},
                    twelve});
}

TEST(TriangulatePolygon, HolesWithAlignedCorners) {
  // Corners of the holes share x and y coordinates with each other and with the outer loop,
  // which makes many bridge candidates collinear.
  ExpectExactCover({{{0, 0}, {9, 0}, {9, 3}, {0, 3}},
                    {{1, 1}, {1, 2}, {2, 2}, {2, 1}},
                    {{4, 1}, {4, 2}, {5, 2}, {5, 1}},
                    {{7, 1}, {7, 2}, {8, 2}, {8, 1}}});
}

TEST(TriangulatePolygon, RandomStarPolygonsWithHoles) {
  // Star-shaped polygons (radii in [4, 10]) with up to three small square holes inside the
  // radius-4 disk, which every ray from the centre reaches before the boundary.
  RandomGenerator random(7);
  for (int trial = 0; trial < 40; ++trial) {
    SCOPED_TRACE(trial);
    const int n = 5 + static_cast<int>(random.UniformIndex(20));
    Loop outer;
    for (int k = 0; k < n; ++k) {
      const double angle = 2.0 * kPi * (k + random.Uniform(0.1, 0.9)) / n;
      const double radius = random.Uniform(4.0, 10.0);
      outer.emplace_back(radius * std::cos(angle), radius * std::sin(angle));
    }
    std::vector<Loop> loops = {outer};
    const int holes = static_cast<int>(random.UniformIndex(4));
    const Eigen::Vector2d centres[3] = {{-1.5, -1.0}, {1.5, -1.0}, {0.0, 1.6}};
    for (int h = 0; h < holes; ++h) {
      const double r = random.Uniform(0.2, 0.9);
      const Eigen::Vector2d c = centres[h];
      loops.push_back({c + Eigen::Vector2d(-r, -r), c + Eigen::Vector2d(-r, r),
                       c + Eigen::Vector2d(r, r), c + Eigen::Vector2d(r, -r)});
    }
    ExpectExactCover(loops);
  }
}

TEST(TriangulatePolygon, RejectsWrongOrientation) {
  CFPLAN_EXPECT_THROWS_MESSAGE(TriangulatePolygon({{{0, 0}, {0, 1}, {1, 1}, {1, 0}}}),
                               "not counter-clockwise");
  CFPLAN_EXPECT_THROWS_MESSAGE(
      TriangulatePolygon({{{0, 0}, {4, 0}, {4, 4}, {0, 4}}, {{1, 1}, {3, 1}, {3, 3}, {1, 3}}}),
      "not clockwise");
}

TEST(TriangulatePolygon, RejectsSelfIntersectingLoop) {
  // A bow tie whose lobes have unequal areas, so the signed area is positive.
  CFPLAN_EXPECT_THROWS_MESSAGE(TriangulatePolygon({{{0, 0}, {4, 4}, {4, 0}, {0, 2}, {-1, 5}}}),
                               "TriangulatePolygon");
}

TEST(TriangulatePolygon, RejectsHoleOutsideOuterLoop) {
  CFPLAN_EXPECT_THROWS_MESSAGE(
      TriangulatePolygon({{{0, 0}, {1, 0}, {1, 1}, {0, 1}}, {{5, 5}, {5, 6}, {6, 6}, {6, 5}}}),
      "hole");
}

}  // namespace
}  // namespace cfplan
