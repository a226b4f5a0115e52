// The roadmap of the cube's f-f contact with the L's floor: it connects two far-apart
// configurations whose direct local path turns the cube into the wall, deterministically per seed.

#include "cfplan/planning/cf_roadmap.h"

#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "cfplan/core/constants.h"
#include "cfplan/core/identification.h"
#include "cfplan/core/scenario.h"
#include "cfplan/core/validity.h"
#include "cfplan/sampling/seed_search.h"
#include "test_utilities/expect.h"
#include "test_utilities/planning_fixtures.h"
#include "test_utilities/sampling_fixtures.h"
#include "test_utilities/sanitizer.h"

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

// The roadmaps' measure (RoadmapOptions::measure, configuration by default) covers the small
// overlaps an insertion starts from: on the cube flat on the L's floor, the fraction of roadmap
// nodes with less than a quarter of the face over the floor (an overlap computed apart from the
// sampler) under each measure, every node identified as the floor CF.
TEST(CfRoadmap, TheDefaultMeasureReachesSmallOverlapsMoreOften) {
  const ContactPair pair = CubeOnLPair();
  const Eigen::Isometry3d seed = PoseAt(50, 40, 30);
  const ContactFormation floor = Identify(pair, seed).cf;
  ASSERT_EQ(floor.size(), 1);
  EXPECT_EQ(RoadmapOptions{}.measure, SampleMeasure::kConfiguration);
  std::vector<double> small_fraction;
  for (const SampleMeasure measure :
       {SampleMeasure::kContactPoint, SampleMeasure::kConfiguration}) {
    RoadmapOptions options;
    options.max_samples = 1500;
    options.measure = measure;
    CfRoadmap roadmap(pair, floor, seed, options);
    RandomGenerator rng(3);
    ASSERT_EQ(roadmap.AddSamples(seed, 1500, rng), 1500);
    int small = 0;
    for (const Eigen::Isometry3d& X : roadmap.nodes()) {
      EXPECT_EQ(Identify(pair, X).cf, floor);
      if (sampling_testing::FootprintOverlapFraction(pair, floor, X) < 0.25) ++small;
    }
    small_fraction.push_back(static_cast<double>(small) / roadmap.num_nodes());
  }
  std::printf("[ stats    ] nodes under 1/4 overlap: contact-point %.3f, configuration %.3f\n",
              small_fraction[0], small_fraction[1]);
  EXPECT_GT(small_fraction[1], 2.0 * small_fraction[0])
      << "contact-point " << small_fraction[0] << ", configuration " << small_fraction[1];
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

// The sampler's requests of the roadmaps and of the planner's transition samples carry the
// roadmap's budgets (RoadmapSampleRequest). On a narrow two-PC CF of the tight Factory peg in
// its blind hole (a bottom edge on the floor, a vertex on a wall), found near the seated goal,
// most tries fail: under the sampler's default budget (200 resamplings per hybrid step) some
// step uses all of it, under the roadmap's (RoadmapOptions::max_hybrid_iterations) none goes
// beyond, and the samples, each valid, cost a fraction of the resamplings.
TEST(RoadmapSampleRequest, GivesUpAHybridStepAtTheRoadmapsBudget) {
  const Scenario scenario =
      LoadScenario(std::string(CFPLAN_DATA_DIR) + "/scenarios/factory_8mm_tight_blind.yaml");
  const ContactPair pair = ScenarioContactPair(scenario);
  const ContactFormation cf =
      ContactFormation::Parse("A.v4-B.f8+A.e13-B.f10", &pair.moving(), &pair.fixed());
  RandomGenerator rng(5);
  SeedSearchOptions near;
  near.parent_samples = 0;
  near.tries_per_start = 2000;
  near.globally_valid = true;
  const SeedSearchResult seed = FindSeedNear(pair, {*scenario.goal.X_BA}, cf, rng, near);
  ASSERT_TRUE(seed.seed) << "no seed of " << cf.ToString() << " in " << seed.tries << " tries";

  RoadmapOptions options;
  options.path.check_global = true;
  EXPECT_LT(options.max_hybrid_iterations, SampleOptions{}.max_hybrid_iterations);
  const SampleOptions request = RoadmapSampleRequest(options, cf, *seed.seed, 6);
  EXPECT_EQ(request.max_hybrid_iterations, options.max_hybrid_iterations);
  EXPECT_EQ(request.max_tries_per_sample, options.max_tries_per_sample);
  EXPECT_TRUE(request.globally_valid);
  const SampleResult budgeted = SampleContacts(pair, request, rng);
  ASSERT_EQ(budgeted.samples.size(), 6u) << budgeted.message;
  for (const Eigen::Isometry3d& X : budgeted.samples) {
    EXPECT_TRUE(IsValidConfiguration(pair, cf, X, true));
  }
  EXPECT_LE(budgeted.stats.resamplings_max, options.max_hybrid_iterations);
  if (testing::SanitizerBuild()) return;  // the default budget's draw takes seconds there

  SampleOptions unbudgeted = request;
  unbudgeted.max_hybrid_iterations = SampleOptions{}.max_hybrid_iterations;
  const SampleResult full = SampleContacts(pair, unbudgeted, rng);
  ASSERT_EQ(full.samples.size(), 6u) << full.message;
  EXPECT_EQ(full.stats.resamplings_max, unbudgeted.max_hybrid_iterations);
  std::printf(
      "[ stats    ] resamplings for 6 samples: budget %d: %lld, budget %d: %lld\n",
      request.max_hybrid_iterations, static_cast<long long>(budgeted.stats.resamplings_total),
      unbudgeted.max_hybrid_iterations, static_cast<long long>(full.stats.resamplings_total));
  EXPECT_LT(budgeted.stats.resamplings_total, full.stats.resamplings_total / 4);
}

TEST(CfRoadmap, RejectsAZeroHybridBudget) {
  const ContactPair pair = CubeOnLPair();
  const ContactFormation floor = Identify(pair, PoseAt(50, 40, 30)).cf;
  RoadmapOptions options;
  options.max_hybrid_iterations = 0;
  CFPLAN_EXPECT_THROWS_MESSAGE(CfRoadmap(pair, floor, PoseAt(50, 40, 30), options),
                               "max_hybrid_iterations 0");
}

}  // namespace
}  // namespace cfplan
