// Compliant local paths on the cube-on-L pair: a slide on the floor, a slide into the wall, a
// slide ending in the corner (a more constrained neighbour), and a tilt about an edge.

#include "cfplan/planning/compliant_path.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "cfplan/core/constants.h"
#include "cfplan/core/identification.h"
#include "test_utilities/expect.h"
#include "test_utilities/planning_fixtures.h"

namespace cfplan {
namespace {

using testing::ClaimedWaypoint;
using testing::CubeOnLPair;
using testing::PathIsCompliant;
using testing::PoseAt;

std::vector<ClaimedWaypoint> Claim(const ContactFormation& cf,
                                   const std::vector<Eigen::Isometry3d>& poses,
                                   const ContactFormation& last) {
  std::vector<ClaimedWaypoint> out;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    out.push_back({i + 1 == poses.size() ? last : cf, poses[i]});
  }
  return out;
}

TEST(PlanCompliantPath, SlideOnTheFloorSucceeds) {
  const ContactPair pair = CubeOnLPair();
  const Eigen::Isometry3d X_start = PoseAt(50, 40, 30);
  const Eigen::Isometry3d X_end = PoseAt(65, 60, 30, 0.7);
  const ContactFormation floor = Identify(pair, X_start).cf;
  ASSERT_EQ(floor.size(), 1);
  CompliantPathRequest request{floor, X_start, std::nullopt, X_end, std::nullopt};
  const CompliantPathResult path = PlanCompliantPath(pair, request);
  ASSERT_TRUE(path.ok()) << path.message;
  EXPECT_EQ(path.failure_index, -1);
  ASSERT_GE(path.waypoints.size(), 3u);
  EXPECT_TRUE(path.waypoints.front().isApprox(X_start));
  EXPECT_TRUE(path.waypoints.back().isApprox(X_end));
  const PathResolution r = DefaultPathResolution(pair);
  EXPECT_TRUE(PathIsCompliant(pair, Claim(floor, path.waypoints, floor), r.max_translation_step,
                              r.max_rotation_step, true));
  // 25 units and 0.7 rad: the larger of the two step counts.
  EXPECT_EQ(path.steps, static_cast<int>(std::max(std::ceil(25.0 / r.max_translation_step),
                                                  std::ceil(0.7 / r.max_rotation_step))));
}

TEST(PlanCompliantPath, TurningIntoTheWallFailsAtTheFirstTouchingStep) {
  const ContactPair pair = CubeOnLPair();
  // Next to the wall (0.5 away), turning by 45 degrees about z while sliding along it: the
  // cube's lowest-x edge sweeps into the wall face x = 20 early on. Both ends are valid.
  const Eigen::Isometry3d X_start = PoseAt(30.5, 15, 30);
  const Eigen::Isometry3d X_end = PoseAt(35, 65, 30, kPi / 4);
  const ContactFormation floor = Identify(pair, X_start).cf;
  ASSERT_EQ(Identify(pair, X_end).cf, floor);
  CompliantPathOptions options;
  options.resolution = {1.0, 0.01};
  const CompliantPathRequest request{floor, X_start, std::nullopt, X_end, std::nullopt};
  const CompliantPathResult path = PlanCompliantPath(pair, request, options);
  EXPECT_EQ(path.status, CompliantPathStatus::kInvalid) << path.message;
  // The first step whose configuration touches or crosses the wall, from the geometry: at
  // t = i / steps the cube's extent towards -x is 10 (cos a + sin a), a = t pi / 4.
  const int steps = static_cast<int>(std::ceil((kPi / 4) / 0.01));
  ASSERT_EQ(path.steps, steps);
  int expected = -1;
  for (int i = 1; i < steps && expected < 0; ++i) {
    const double t = static_cast<double>(i) / steps;
    const double a = t * kPi / 4;
    if (30.5 + 4.5 * t - 10 * (std::cos(a) + std::sin(a)) <= 20.0) expected = i;
  }
  ASSERT_GT(expected, 1);
  EXPECT_EQ(path.failure_index, expected) << path.message;
  // The waypoints before the failure are those of the valid steps.
  EXPECT_EQ(static_cast<int>(path.waypoints.size()), expected);
  EXPECT_NE(path.message.find("step " + std::to_string(expected)), std::string::npos)
      << path.message;
}

TEST(PlanCompliantPath, SlideEndingInTheCornerNeedsTheCornerCf) {
  const ContactPair pair = CubeOnLPair();
  const Eigen::Isometry3d X_start = PoseAt(50, 40, 30);
  const Eigen::Isometry3d X_corner = PoseAt(30, 40, 30);
  const ContactFormation floor = Identify(pair, X_start).cf;
  const ContactFormation corner = Identify(pair, X_corner).cf;
  ASSERT_EQ(corner.size(), 2);
  CompliantPathRequest request{floor, X_start, std::nullopt, X_corner, corner};
  const CompliantPathResult path = PlanCompliantPath(pair, request);
  ASSERT_TRUE(path.ok()) << path.message;
  EXPECT_TRUE(path.waypoints.back().isApprox(X_corner));
  const PathResolution r = DefaultPathResolution(pair);
  EXPECT_TRUE(PathIsCompliant(pair, Claim(floor, path.waypoints, corner), r.max_translation_step,
                              r.max_rotation_step, true));
  // The same end claimed as a configuration of the floor CF alone is invalid (the wall touches).
  request.end_cf.reset();
  const CompliantPathResult plain = PlanCompliantPath(pair, request);
  EXPECT_EQ(plain.status, CompliantPathStatus::kEndpointInvalid);
  EXPECT_EQ(plain.failure_index, plain.steps);
  // And the reverse motion, leaving the corner along the floor, starts in the neighbour.
  const CompliantPathRequest leave{floor, X_corner, corner, X_start, std::nullopt};
  EXPECT_TRUE(PlanCompliantPath(pair, leave).ok());
}

// A path of the floor CF whose two ends are in the corner CF: even a step shorter than the
// resolution has a waypoint in between, which must be of the floor CF. Here it is not (the
// cube slides along the wall, in the corner throughout), so the path fails there; with one
// step it was accepted, its midpoint valid in the corner CF.
TEST(PlanCompliantPath, BothEndsInOtherCfsNeedAWaypointOfTheCf) {
  const ContactPair pair = CubeOnLPair();
  const Eigen::Isometry3d X_corner = PoseAt(30, 40, 30);
  const Eigen::Isometry3d X_along = PoseAt(30, 40.1, 30);
  const ContactFormation floor = Identify(pair, PoseAt(50, 40, 30)).cf;
  const ContactFormation corner = Identify(pair, X_corner).cf;
  ASSERT_EQ(corner.size(), 2);
  ASSERT_EQ(Identify(pair, X_along).cf, corner);
  ASSERT_EQ(PoseMetric(pair).StepsNeeded(X_corner, X_along, DefaultPathResolution(pair)), 1);
  const CompliantPathRequest request{floor, X_corner, corner, X_along, corner};
  const CompliantPathResult path = PlanCompliantPath(pair, request);
  EXPECT_EQ(path.steps, 2);
  EXPECT_EQ(path.status, CompliantPathStatus::kInvalid) << path.message;
  EXPECT_EQ(path.failure_index, 1) << path.message;
  // Along the corner CF itself the same motion is a path.
  const CompliantPathRequest in_corner{corner, X_corner, std::nullopt, X_along, std::nullopt};
  EXPECT_TRUE(PlanCompliantPath(pair, in_corner).ok());
}

TEST(PlanCompliantPath, RejectsMalformedRequests) {
  const ContactPair pair = CubeOnLPair();
  const CompliantPathRequest empty{ContactFormation{}, PoseAt(50, 40, 30), std::nullopt,
                                   PoseAt(60, 40, 30), std::nullopt};
  CFPLAN_EXPECT_THROWS_MESSAGE(PlanCompliantPath(pair, empty), "CF is empty");
  CompliantPathRequest request = empty;
  request.cf = Identify(pair, PoseAt(50, 40, 30)).cf;
  CompliantPathOptions options;
  options.resolution.max_translation_step = -1.0;
  CFPLAN_EXPECT_THROWS_MESSAGE(PlanCompliantPath(pair, request, options), "not positive");
}

TEST(PlanFreePath, StopsWhereTheCubeReachesTheFloor) {
  const ContactPair pair = CubeOnLPair();
  CompliantPathOptions options;
  options.resolution = {0.5, 0.05};
  // Up, away from everything: free all along.
  const CompliantPathResult up =
      PlanFreePath(pair, PoseAt(50, 40, 50), PoseAt(60, 40, 70), options);
  ASSERT_TRUE(up.ok()) << up.message;
  EXPECT_EQ(up.waypoints.size(), static_cast<std::size_t>(up.steps) + 1);
  // Straight down through the floor (top z = 20): 80 steps of 0.5; the cube's bottom (z - 10)
  // touches the floor at step 20 (z = 30), which is no longer free.
  const CompliantPathResult down =
      PlanFreePath(pair, PoseAt(50, 40, 40), PoseAt(50, 40, 0), options);
  EXPECT_EQ(down.status, CompliantPathStatus::kInvalid);
  EXPECT_EQ(down.steps, 80);
  EXPECT_EQ(down.failure_index, 20) << down.message;
}

TEST(PoseMetric, WeighsRotationByTheBoundingRadius) {
  const ContactPair pair = CubeOnLPair();
  const PoseMetric metric(pair);
  const double radius = 0.5 * pair.moving().diagonal();
  EXPECT_DOUBLE_EQ(metric.bounding_radius(), radius);
  const Eigen::Isometry3d X = PoseAt(50, 40, 30);
  const Eigen::Isometry3d Y = PoseAt(53, 44, 30, 0.5);
  EXPECT_NEAR(metric.Distance(X, Y), 5.0 + radius * 0.5, 1e-12);
  const Eigen::Isometry3d M = metric.Interpolate(X, Y, 0.5);
  EXPECT_NEAR(metric.TranslationDistance(X, M), 2.5, 1e-12);
  EXPECT_NEAR(metric.RotationDistance(X, M), 0.25, 1e-12);
}

TEST(PoseMetric, StepsNeededCountsEqualStepsAndSaturatesForAbsurdResolutions) {
  const PoseMetric metric(CubeOnLPair());
  const Eigen::Isometry3d X = PoseAt(50, 40, 30);
  const Eigen::Isometry3d Y = PoseAt(53, 44, 30);  // 5 apart, no rotation
  PathResolution resolution;
  resolution.max_translation_step = 1.0;
  resolution.max_rotation_step = 0.1;
  EXPECT_EQ(metric.StepsNeeded(X, Y, resolution), 5);
  EXPECT_EQ(metric.StepsNeeded(X, X, resolution), 1);
  resolution.max_translation_step = 0.3;
  EXPECT_EQ(metric.StepsNeeded(X, Y, resolution), 17);  // ceil(5 / 0.3)
  // 5 / 1e-300 steps do not fit an int (converting them was undefined behaviour).
  resolution.max_translation_step = 1e-300;
  EXPECT_EQ(metric.StepsNeeded(X, Y, resolution), std::numeric_limits<int>::max());
  resolution.max_translation_step = 5.0 / 2147483000.0;
  EXPECT_GE(metric.StepsNeeded(X, Y, resolution), 2147483000);
}

}  // namespace
}  // namespace cfplan
