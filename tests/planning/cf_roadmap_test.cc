// The roadmap of the cube's f-f contact with the L's floor: it connects two far-apart
// configurations whose direct local path turns the cube into the wall, deterministically per seed.

#include "cfplan/planning/cf_roadmap.h"

#include <cmath>

#include <gtest/gtest.h>

#include "cfplan/core/constants.h"
#include "cfplan/core/identification.h"
#include "test_utilities/planning_fixtures.h"

namespace cfplan {
namespace {

using testing::ClaimedWaypoint;
using testing::CubeOnLPair;
using testing::PathIsCompliant;
using testing::PoseAt;

struct FloorQuery {
  Eigen::Isometry3d X_entry = PoseAt(30.5, 10, 30);        // 0.5 from the wall
  Eigen::Isometry3d X_exit = PoseAt(35, 70, 30, kPi / 4);  // turned, 0.86 from the wall
};

RoadmapOptions SmallRoadmap() {
  RoadmapOptions options;
  options.initial_samples = 16;
  options.growth_samples = 8;
  options.max_samples = 48;
  return options;
}

TEST(CfRoadmap, ConnectsFarApartFloorConfigurationsAroundTheWall) {
  const ContactPair pair = CubeOnLPair();
  const FloorQuery q;
  const ContactFormation floor = Identify(pair, q.X_entry).cf;
  ASSERT_EQ(Identify(pair, q.X_exit).cf, floor);
  const RoadmapOptions options = SmallRoadmap();
  // The direct local path is not compliant: the turning cube sweeps into the wall.
  const CompliantPathRequest direct{floor, q.X_entry, std::nullopt, q.X_exit, std::nullopt};
  ASSERT_FALSE(PlanCompliantPath(pair, direct, options.path).ok());

  RandomGenerator rng(7);
  CfRoadmap roadmap(pair, floor, PoseAt(50, 40, 30), options);
  const RoadmapQueryResult result = roadmap.Connect({q.X_entry, floor}, {q.X_exit, floor}, rng);
  ASSERT_TRUE(result.found) << result.message;
  EXPECT_GE(result.nodes.size(), 3u);  // through at least one sampled node
  EXPECT_GT(roadmap.stats().sample_nodes, 0);
  EXPECT_LE(roadmap.stats().sample_nodes, options.max_samples);
  EXPECT_TRUE(result.waypoints.front().isApprox(q.X_entry));
  EXPECT_TRUE(result.waypoints.back().isApprox(q.X_exit));
  std::vector<ClaimedWaypoint> claimed;
  for (const Eigen::Isometry3d& X : result.waypoints) claimed.push_back({floor, X});
  const PathResolution r = DefaultPathResolution(pair);
  EXPECT_TRUE(PathIsCompliant(pair, claimed, r.max_translation_step, r.max_rotation_step, true));
}

TEST(CfRoadmap, IsDeterministicPerSeed) {
  const ContactPair pair = CubeOnLPair();
  const FloorQuery q;
  const ContactFormation floor = Identify(pair, q.X_entry).cf;
  std::vector<std::vector<Eigen::Isometry3d>> paths;
  for (int run = 0; run < 2; ++run) {
    RandomGenerator rng(11);
    CfRoadmap roadmap(pair, floor, PoseAt(50, 40, 30), SmallRoadmap());
    const RoadmapQueryResult result = roadmap.Connect({q.X_entry, floor}, {q.X_exit, floor}, rng);
    ASSERT_TRUE(result.found) << result.message;
    paths.push_back(result.waypoints);
  }
  ASSERT_EQ(paths[0].size(), paths[1].size());
  for (std::size_t i = 0; i < paths[0].size(); ++i) {
    EXPECT_EQ(paths[0][i].matrix(), paths[1][i].matrix()) << "waypoint " << i;
  }
}

TEST(CfRoadmap, ReportsAnInvalidEndAsAValue) {
  const ContactPair pair = CubeOnLPair();
  const ContactFormation floor = Identify(pair, PoseAt(50, 40, 30)).cf;
  RandomGenerator rng(1);
  CfRoadmap roadmap(pair, floor, PoseAt(50, 40, 30), SmallRoadmap());
  // The exit floats 1 unit above the floor: no configuration of the CF.
  const RoadmapQueryResult result =
      roadmap.Connect({PoseAt(50, 40, 30), floor}, {PoseAt(60, 40, 31), floor}, rng);
  EXPECT_FALSE(result.found);
  EXPECT_NE(result.message.find("not a valid"), std::string::npos) << result.message;
}

}  // namespace
}  // namespace cfplan
