#include "cfplan/graph/lmc_discovery.h"

#include <set>

#include <gtest/gtest.h>

#include "cfplan/core/error.h"
#include "cfplan/core/identification.h"
#include "cfplan/core/scenario.h"
#include "cfplan/core/validity.h"
#include "cfplan/sampling/guarded_motion.h"
#include "test_utilities/contact_fixtures.h"

namespace cfplan {
namespace {

using V = Eigen::Vector3d;

Eigen::Isometry3d At(const V& p) { return testing::PoseAt(p); }

// Every CF found is judged at its configuration by identification: exactly that CF, no
// penetration, no overlap anywhere; CFs unique and non-empty.
void ExpectValidAndUnique(const ContactPair& pair, const LmcSearchResult& result) {
  std::set<ContactFormation> seen;
  ASSERT_EQ(result.paths.size(), result.cfs.size());
  for (size_t i = 0; i < result.cfs.size(); ++i) {
    // The path ends at the CF's configuration; every segment is a pure translation along which
    // the configurations before the stop keep the CF of the segment's start (checked at 16
    // points per segment by identification).
    const std::vector<Eigen::Isometry3d>& path = result.paths[i];
    ASSERT_GE(path.size(), 2u);
    EXPECT_TRUE(path.back().isApprox(result.cfs[i].seed_X_BA, 0.0));
    for (size_t k = 0; k + 1 < path.size(); ++k) {
      EXPECT_TRUE(path[k].linear().isApprox(path[k + 1].linear(), 0.0));
      const ContactFormation start_cf = Identify(pair, path[k]).cf;
      for (int t = 1; t < 16; ++t) {
        Eigen::Isometry3d X = path[k];
        X.translation() += (t / 16.0) * (path[k + 1].translation() - path[k].translation());
        EXPECT_TRUE(IsValidConfiguration(pair, start_cf, X, true))
            << "segment " << k << " of the path to " << result.cfs[i].cf.ToString() << " at " << t
            << "/16: identified '" << Identify(pair, X).cf.ToString() << "'";
      }
    }
  }
  for (const GoalCf& g : result.cfs) {
    EXPECT_FALSE(g.cf.empty());
    EXPECT_TRUE(seen.insert(g.cf).second) << "repeated " << g.cf.ToString();
    const ValidityReport v = CheckConfiguration(pair, g.cf, g.seed_X_BA, true);
    EXPECT_TRUE(v.valid) << g.cf.ToString() << ": identified '" << v.identified.cf.ToString()
                         << "'";
  }
}

// The cube released above the L's floor: walks reach the corner (floor + wall, no free
// translation but along the corner line, which leads out of the open L).
TEST(DiscoverLmcCfs, CubeAboveTheFloorReachesTheCorner) {
  const ContactPair pair = testing::CubeLShapePair();
  RandomGenerator rng(5);
  const LmcSearchResult result = DiscoverLmcCfs(pair, ContactFormation(), At(V(50, 40, 60)), rng);
  ExpectValidAndUnique(pair, result);
  ASSERT_FALSE(result.cfs.empty());
  EXPECT_GE(result.kept, static_cast<int>(result.cfs.size()));
  bool corner = false;
  for (const GoalCf& g : result.cfs) {
    corner |= g.cf.size() == 2 && FreeTranslationDirections(pair, g.cf, g.seed_X_BA).size() == 1;
  }
  EXPECT_TRUE(corner);
  // Deterministic per seed.
  RandomGenerator again(5);
  const LmcSearchResult repeat = DiscoverLmcCfs(pair, ContactFormation(), At(V(50, 40, 60)), again);
  ASSERT_EQ(repeat.cfs.size(), result.cfs.size());
  for (size_t i = 0; i < result.cfs.size(); ++i) {
    EXPECT_EQ(repeat.cfs[i].cf, result.cfs[i].cf);
    EXPECT_TRUE(repeat.cfs[i].seed_X_BA.isApprox(result.cfs[i].seed_X_BA, 0.0));
  }
}

// The AGH square peg seated in its hole with clearance (no contact): the walks end against the
// hole's walls, in corners of two face-face contacts.
TEST(DiscoverLmcCfs, PegSeatedInItsHoleFindsTheWalls) {
  const Scenario scenario = LoadScenario(std::string(CFPLAN_DATA_DIR) + "/scenarios/agh_4gon.yaml");
  const ContactPair pair = ScenarioContactPair(scenario);
  ASSERT_TRUE(scenario.goal.X_BA.has_value());
  ASSERT_TRUE(Identify(pair, *scenario.goal.X_BA).cf.empty());
  RandomGenerator rng(2);
  LmcSearchOptions options;
  options.walks = 6;
  const LmcSearchResult result =
      DiscoverLmcCfs(pair, ContactFormation(), *scenario.goal.X_BA, rng, options);
  ExpectValidAndUnique(pair, result);
  ASSERT_FALSE(result.cfs.empty());
  int two_walls = 0;
  for (const GoalCf& g : result.cfs) two_walls += g.cf.size() >= 2;
  EXPECT_GE(two_walls, 1);
}

TEST(DiscoverLmcCfs, RejectsAnInvalidStartAndBadOptions) {
  const ContactPair pair = testing::CubeLShapePair();
  RandomGenerator rng(1);
  // Sunk into the floor: not a valid configuration of the empty CF.
  EXPECT_THROW(DiscoverLmcCfs(pair, ContactFormation(), At(V(50, 40, 25)), rng), InputError);
  LmcSearchOptions bad;
  bad.walks = 0;
  EXPECT_THROW(DiscoverLmcCfs(pair, ContactFormation(), At(V(50, 40, 60)), rng, bad), InputError);
}

}  // namespace
}  // namespace cfplan
