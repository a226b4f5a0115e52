// The bounds of the contact-event search (sampling/src/event_motions.h, private to
// cfplan_sampling): a set of points turning about an axis stays within its band about the axis
// and within the box of that band; a set of points translated along a direction stays within
// the box of its slab moved over the range. The search drops every element of B whose box
// misses the box of A's bounds (widened by the reach of an event), so these boxes must hold
// every point within that reach of the moving points.

#include <gtest/gtest.h>

#include <vector>

#include <Eigen/Geometry>

#include "cfplan/core/constants.h"
#include "cfplan/core/random.h"
#include "event_motions.h"

namespace cfplan::sampling_internal {
namespace {

Eigen::Vector3d RandomUnit(RandomGenerator& random) {
  return Eigen::Vector3d(random.Normal(), random.Normal(), random.Normal()).normalized();
}

Eigen::Vector3d RandomPoint(RandomGenerator& random, double size) {
  return Eigen::Vector3d(random.Uniform(-size, size), random.Uniform(-size, size),
                         random.Uniform(-size, size));
}

// A point within `reach` of p (at a random distance below it, in a random direction).
Eigen::Vector3d Near(const Eigen::Vector3d& p, double reach, RandomGenerator& random) {
  return p + random.Uniform(0.0, reach) * RandomUnit(random);
}

// Six random points; the hull of their bounds in `frame` (an AxisFrame or a SlabFrame).
std::vector<Eigen::Vector3d> SixRandomPoints(RandomGenerator& random) {
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < 6; ++i) points.push_back(RandomPoint(random, 1.5));
  return points;
}
template <typename Frame>
auto HullOfPoints(const Frame& frame, const std::vector<Eigen::Vector3d>& points) {
  auto hull = frame.Point(points.front());
  for (const Eigen::Vector3d& p : points) hull = Hull(hull, frame.Point(p));
  return hull;
}

TEST(AxisFrameBox, HoldsThePointsNearTheTurningPoints) {
  RandomGenerator random(15);
  const double reach = 0.05;
  for (int k = 0; k < 200; ++k) {
    const Eigen::Vector3d r = RandomUnit(random);
    const Eigen::Vector3d c = RandomPoint(random, 2.0);
    const AxisFrame frame(r, c);
    const std::vector<Eigen::Vector3d> points = SixRandomPoints(random);
    const Band hull = HullOfPoints(frame, points);
    const Eigen::AlignedBox3d box = frame.Box(hull, reach);
    for (int j = 0; j < 50; ++j) {
      const Eigen::AngleAxisd turn(random.Uniform(-3.2, 3.2), r);
      for (const Eigen::Vector3d& p : points) {
        const Eigen::Vector3d q = c + turn * (p - c);
        const Band b = frame.Point(q);
        ASSERT_TRUE(b.Meets(hull, 1e-9)) << "a turning point leaves its band";
        const Eigen::Vector3d near = Near(q, reach, random);
        ASSERT_TRUE(box.contains(near)) << "pose " << k << ": " << near.transpose()
                                        << " is within reach of a turning point, outside the box";
      }
    }
  }
}

// For one point the band is its circle about the axis, and the box (reach 0) is the circle's:
// its faces are touched by the circle, found here by turning the point in steps of 0.1 degree.
TEST(AxisFrameBox, IsTheBoxOfTheCircleOfOnePoint) {
  RandomGenerator random(17);
  for (int k = 0; k < 50; ++k) {
    const Eigen::Vector3d r = RandomUnit(random);
    const Eigen::Vector3d c = RandomPoint(random, 2.0);
    const Eigen::Vector3d p = RandomPoint(random, 1.5);
    const AxisFrame frame(r, c);
    const Band band = frame.Point(p);
    const Eigen::AlignedBox3d box = frame.Box(band, 0.0);
    Eigen::AlignedBox3d circle;
    for (int j = 0; j < 3600; ++j) {
      circle.extend(Eigen::Vector3d(c + Eigen::AngleAxisd(j * 2.0 * kPi / 3600.0, r) * (p - c)));
    }
    // The steps miss a face by at most rho (1 - cos(step / 2)), below 4e-7 rho.
    const double slack = 4e-7 * band.rho_hi + 1e-12;
    for (int i = 0; i < 3; ++i) {
      EXPECT_LE(box.min()[i], circle.min()[i] + 1e-12);
      EXPECT_GE(box.max()[i], circle.max()[i] - 1e-12);
      EXPECT_NEAR(box.min()[i], circle.min()[i], slack) << "pose " << k << ", axis " << i;
      EXPECT_NEAR(box.max()[i], circle.max()[i], slack) << "pose " << k << ", axis " << i;
    }
  }
}

TEST(SlabFrameBox, HoldsThePointsNearTheTranslatedPoints) {
  RandomGenerator random(16);
  const double reach = 0.05;
  for (int k = 0; k < 200; ++k) {
    const Eigen::Vector3d v = RandomUnit(random);
    const SlabFrame frame(v);
    const std::vector<Eigen::Vector3d> points = SixRandomPoints(random);
    const Slab hull = HullOfPoints(frame, points);
    const double d_lo = random.Uniform(-3.0, 0.0), d_hi = random.Uniform(0.0, 3.0);
    const Eigen::AlignedBox3d box = frame.Box(hull, d_lo, d_hi, reach);
    for (int j = 0; j < 50; ++j) {
      const double d = j == 0 ? d_lo : (j == 1 ? d_hi : random.Uniform(d_lo, d_hi));
      for (const Eigen::Vector3d& p : points) {
        const Eigen::Vector3d near = Near(p + d * v, reach, random);
        ASSERT_TRUE(box.contains(near))
            << "pose " << k << ": " << near.transpose()
            << " is within reach of a translated point, outside the box";
      }
    }
  }
}

// For one point the box (reach 0) is the box of the segment it moves along.
TEST(SlabFrameBox, IsTheBoxOfTheSegmentOfOnePoint) {
  RandomGenerator random(18);
  for (int k = 0; k < 50; ++k) {
    const Eigen::Vector3d v = RandomUnit(random);
    const Eigen::Vector3d p = RandomPoint(random, 1.5);
    const double d_lo = random.Uniform(-3.0, 0.0), d_hi = random.Uniform(0.0, 3.0);
    const SlabFrame frame(v);
    const Eigen::AlignedBox3d box = frame.Box(frame.Point(p), d_lo, d_hi, 0.0);
    Eigen::AlignedBox3d segment(Eigen::Vector3d(p + d_lo * v));
    segment.extend(Eigen::Vector3d(p + d_hi * v));
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(box.min()[i], segment.min()[i], 1e-12) << "pose " << k << ", axis " << i;
      EXPECT_NEAR(box.max()[i], segment.max()[i], 1e-12) << "pose " << k << ", axis " << i;
    }
  }
}

}  // namespace
}  // namespace cfplan::sampling_internal
