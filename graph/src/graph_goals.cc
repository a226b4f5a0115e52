#include "cfplan/graph/graph_goals.h"

#include <algorithm>

#include "cfplan/core/error.h"
#include "cfplan/core/pose.h"

namespace cfplan {

GraphGoals FindGraphGoals(const ContactPair& pair, const GoalCf& goal, RandomGenerator& rng,
                          const GraphGoalsOptions& options) {
  CFPLAN_THROW_UNLESS(options.lmc_walks >= -1, "lmc walks: ", options.lmc_walks, " is negative");
  GraphGoals result;
  result.walks = options.lmc_walks >= 0 ? options.lmc_walks : (goal.cf.empty() ? 16 : 0);
  if (!goal.cf.empty()) result.goals.push_back(goal);
  if (result.walks > 0) {
    LmcSearchOptions lmc = options.lmc;
    lmc.walks = result.walks;
    result.lmc = DiscoverLmcCfs(pair, goal.cf, goal.seed_X_BA, rng, lmc);
    for (const GoalCf& g : result.lmc.cfs) {
      const bool known = std::any_of(result.goals.begin(), result.goals.end(),
                                     [&](const GoalCf& h) { return h.cf == g.cf; });
      if (!known) result.goals.push_back(g);
    }
  }
  CFPLAN_THROW_UNLESS(!result.goals.empty(), "the goal pose ", PoseToText(goal.seed_X_BA),
                      " has no contact and no guarded motion from it (", result.walks,
                      " walks) reached one; give a goal pose in contact or a goal CF");
  return result;
}

}  // namespace cfplan
