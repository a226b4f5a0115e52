// SegmentApartFromBox (sampling/src/sampling_geometry.h, private to cfplan_sampling), the
// shortcut of the event search's edge-edge on-element test: it may call a segment apart from an
// edge's box only when the closest points of the segment and the edge, as
// SegmentSegmentDistance computes them, are farther apart than tol. It must say so for segments
// clearly apart, or it saves nothing.

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "cfplan/core/random.h"
#include "contact_events.h"
#include "sampling_geometry.h"

namespace cfplan::sampling_internal {
namespace {

Eigen::Vector3d RandomUnit(RandomGenerator& random) {
  return Eigen::Vector3d(random.Normal(), random.Normal(), random.Normal()).normalized();
}

TEST(SegmentApartFromBox, OnlySegmentsFartherThanTolFromTheEdgeAreApart) {
  RandomGenerator random(20261225);
  int apart = 0, near = 0;
  for (double scale : {1.0, 52.0, 4800.0}) {
    const double tol = 1e-6 * scale;
    for (int i = 0; i < 20000; ++i) {
      // An edge of B, and a segment that passes at about tol from a point of it (near its ends
      // too), within 50 tol, or up to a third of the scale away.
      const Eigen::Vector3d b0 =
          scale * Eigen::Vector3d(random.Uniform(-1.2, 1.2), random.Uniform(-1.2, 1.2),
                                  random.Uniform(-1.2, 1.2));
      const Eigen::Vector3d b1 = b0 + random.Uniform(0.01, 0.8) * scale * RandomUnit(random);
      const Eigen::Vector3d on_b = b0 + random.Uniform(-0.05, 1.05) * (b1 - b0);
      const double gap = i % 3 == 0   ? tol * random.Uniform(0.9, 1.1)
                         : i % 3 == 1 ? tol * random.Uniform(0.0, 50.0)
                                      : scale * random.Uniform(0.0, 0.33);
      const Eigen::Vector3d mid = on_b + gap * RandomUnit(random);
      const Eigen::Vector3d half = random.Uniform(0.0, 0.3) * scale * RandomUnit(random);
      const Eigen::Vector3d a0 = mid - half, a1 = mid + half;
      const Eigen::AlignedBox3d box_b = Eigen::AlignedBox3d(b0).extend(b1);
      const bool is_apart = SegmentApartFromBox(a0, a1, box_b, tol);
      const double distance = SegmentSegmentDistance(a0, a1, b0, b1);
      if (is_apart) {
        ++apart;
        EXPECT_GT(distance, tol) << "scale " << scale << ", case " << i;
      }
      near += distance <= tol;
    }
  }
  // The cases reach both answers: segments within tol of the edge, and segments called apart.
  EXPECT_GT(near, 5000);
  EXPECT_GT(apart, 3000);
}

}  // namespace
}  // namespace cfplan::sampling_internal
