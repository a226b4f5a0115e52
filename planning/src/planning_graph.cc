// The contact-state graphs the planner plans over (DESIGN.md, "Planning"): grown from the goal
// and start CFs (and, for a compliant plan, from the guarded contacts of an end without contact),
// of growing size until a plan is found.

#include <algorithm>
#include <tuple>

#include "cfplan/core/error.h"
#include "cfplan/core/logging.h"
#include "cfplan/planning/contact_planner.h"
#include "cfplan/planning/free_motion.h"
#include "planner_state.h"

namespace cfplan {

GraphResult GeneratePlanningGraph(const ContactPair& pair, const Eigen::Isometry3d& X_start,
                                  const Eigen::Isometry3d& X_goal, RandomGenerator& rng,
                                  const GraphOptions& options, bool compliant, int guarded_roots) {
  CFPLAN_THROW_UNLESS(guarded_roots >= 0, "planning graph: guarded_roots ", guarded_roots, " < 0");
  const ContactFormation goal_cf = planning_internal::StateCf(pair, X_goal, "goal", false);
  const ContactFormation start_cf = planning_internal::StateCf(pair, X_start, "start", false);
  std::vector<GoalCf> roots;
  const auto add = [&](const ContactFormation& cf, const Eigen::Isometry3d& X) {
    const bool known = std::any_of(roots.begin(), roots.end(),
                                   [&](const GoalCf& root) { return root.cf == cf; });
    if (!cf.empty() && !known) roots.push_back({cf, X});
  };
  add(goal_cf, X_goal);
  add(start_cf, X_start);
  if (compliant) {
    const PathResolution resolution = DefaultPathResolution(pair);
    for (const auto& [X_free, cf, X_towards] :
         {std::make_tuple(X_goal, goal_cf, X_start), std::make_tuple(X_start, start_cf, X_goal)}) {
      if (!cf.empty()) continue;
      const std::vector<GuardedContact> contacts =
          GuardedContacts(pair, X_free, X_towards, resolution);
      for (int i = 0; i < std::min<int>(guarded_roots, static_cast<int>(contacts.size())); ++i) {
        add(contacts[i].cf, contacts[i].X_contact);
      }
    }
  }
  if (roots.empty()) return GraphResult{};  // both free: no contact state to plan through
  return GenerateContactStateGraph(pair, roots, rng, options);
}

GrowingGraphPlan PlanWithGrowingGraph(ContactPlanner& planner, const Eigen::Isometry3d& X_start,
                                      const Eigen::Isometry3d& X_goal, RandomGenerator& rng,
                                      const GrowingGraphOptions& graph_options) {
  CFPLAN_THROW_UNLESS(graph_options.first_nodes >= 1, "growing graph: first_nodes ",
                      graph_options.first_nodes, " < 1");
  CFPLAN_THROW_UNLESS(graph_options.growth_factor >= 2, "growing graph: growth_factor ",
                      graph_options.growth_factor, " < 2");
  CFPLAN_THROW_UNLESS(graph_options.graph.max_nodes >= 1, "growing graph: max_nodes ",
                      graph_options.graph.max_nodes, " < 1");
  const bool compliant = planner.options().compliant;
  GrowingGraphPlan result;
  long long nodes = std::min(graph_options.first_nodes, graph_options.graph.max_nodes);
  while (true) {
    GraphOptions options_now = graph_options.graph;
    options_now.max_nodes = static_cast<int>(nodes);
    result.graph = GeneratePlanningGraph(planner.pair(), X_start, X_goal, rng, options_now, compliant,
                                         planner.options().transition_candidates);
    ++result.graphs;
    result.plan = planner.Plan(result.graph.graph, X_start, X_goal, rng);
    Logger().debug("growing graph: {} CFs: {}", result.graph.graph.num_nodes(),
                   PlanStatusName(result.plan.status));
    if (result.plan.ok() || !result.graph.truncated || nodes >= graph_options.graph.max_nodes) {
      return result;
    }
    nodes = std::min<long long>(nodes * graph_options.growth_factor, graph_options.graph.max_nodes);
  }
}

GrowingGraphPlan PlanWithGrowingGraph(const ContactPair& pair, const Eigen::Isometry3d& X_start,
                                      const Eigen::Isometry3d& X_goal, RandomGenerator& rng,
                                      const GrowingGraphOptions& graph_options,
                                      const PlannerOptions& options) {
  ContactPlanner planner(pair, options);
  return PlanWithGrowingGraph(planner, X_start, X_goal, rng, graph_options);
}

}  // namespace cfplan
