// FindGraphGoals: the goal CFs of `cfplan graph` and the Python bindings' Scenario.graph.

#include "cfplan/graph/graph_goals.h"

#include <set>

#include <gtest/gtest.h>

#include "cfplan/core/identification.h"
#include "cfplan/core/pose.h"
#include "test_utilities/expect.h"
#include "test_utilities/planning_fixtures.h"

namespace cfplan {
namespace {

using testing::CubeOnLPair;

GoalCf GoalAt(const ContactPair& pair, const char* pose) {
  const Eigen::Isometry3d X = ParsePose(pose);
  return {Identify(pair, X).cf, X};
}

TEST(FindGraphGoals, AGoalInContactIsTheOnlyGoalByDefault) {
  const ContactPair pair = CubeOnLPair();
  const GoalCf goal = GoalAt(pair, "30,40,30,1,0,0,0");  // the cube in the corner
  ASSERT_EQ(goal.cf.size(), 2);
  RandomGenerator rng(1);
  const GraphGoals found = FindGraphGoals(pair, goal, rng);
  EXPECT_EQ(found.walks, 0);
  ASSERT_EQ(found.goals.size(), 1u);
  EXPECT_EQ(found.goals[0].cf, goal.cf);
  EXPECT_TRUE(found.lmc.cfs.empty());
}

TEST(FindGraphGoals, AGoalWithoutContactIsReplacedByTheCfsGuardedMotionsReach) {
  const ContactPair pair = CubeOnLPair();
  const GoalCf goal = GoalAt(pair, "50,40,60,1,0,0,0");  // above the floor
  ASSERT_TRUE(goal.cf.empty());
  RandomGenerator rng(3);
  const GraphGoals found = FindGraphGoals(pair, goal, rng);
  EXPECT_EQ(found.walks, 16);
  ASSERT_FALSE(found.goals.empty());
  std::set<ContactFormation> unique;
  for (const GoalCf& g : found.goals) {
    EXPECT_FALSE(g.cf.empty());
    EXPECT_EQ(Identify(pair, g.seed_X_BA).cf, g.cf) << g.cf.ToString();  // judged independently
    unique.insert(g.cf);
  }
  EXPECT_EQ(unique.size(), found.goals.size());
  RandomGenerator again(3);
  const GraphGoals repeated = FindGraphGoals(pair, goal, again);
  ASSERT_EQ(repeated.goals.size(), found.goals.size());
  for (std::size_t i = 0; i < found.goals.size(); ++i) {
    EXPECT_EQ(repeated.goals[i].cf, found.goals[i].cf);
  }
}

TEST(FindGraphGoals, WalksFromAGoalInContactAddFurtherGoalsAfterIt) {
  const ContactPair pair = CubeOnLPair();
  const GoalCf goal = GoalAt(pair, "50,40,30,1,0,0,0");  // on the floor: one f-f PC
  GraphGoalsOptions options;
  options.lmc_walks = 4;
  RandomGenerator rng(2);
  const GraphGoals found = FindGraphGoals(pair, goal, rng, options);
  EXPECT_EQ(found.walks, 4);
  ASSERT_GE(found.goals.size(), 2u);  // sliding on the floor meets a wall
  EXPECT_EQ(found.goals[0].cf, goal.cf);
}

TEST(FindGraphGoals, NoContactAndNoWalksIsBadInput) {
  const ContactPair pair = CubeOnLPair();
  GraphGoalsOptions options;
  options.lmc_walks = 0;
  RandomGenerator rng(1);
  CFPLAN_EXPECT_THROWS_MESSAGE(FindGraphGoals(pair, GoalAt(pair, "50,40,60,1,0,0,0"), rng, options),
                               "has no contact and no guarded motion from it (0 walks)");
  options.lmc_walks = -2;
  CFPLAN_EXPECT_THROWS_MESSAGE(FindGraphGoals(pair, GoalAt(pair, "30,40,30,1,0,0,0"), rng, options),
                               "lmc walks: -2");
}

}  // namespace
}  // namespace cfplan
