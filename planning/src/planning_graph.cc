// The contact-state graphs the planner plans over (DESIGN.md, "Planning"): grown from the goal
// and start CFs (and, for a compliant plan, from the guarded contacts of an end without contact),
// of growing size until a plan is found.

#include <algorithm>
#include <cmath>
#include <tuple>

#include "cfplan/core/error.h"
#include "cfplan/core/logging.h"
#include "cfplan/graph/task_graph.h"
#include "cfplan/planning/contact_planner.h"
#include "cfplan/planning/free_motion.h"
#include "planner_state.h"

namespace cfplan {

GraphResult GeneratePlanningGraph(const ContactPair& pair, const Eigen::Isometry3d& X_start,
                                  const Eigen::Isometry3d& X_goal, RandomGenerator& rng,
                                  const GraphOptions& options, bool compliant, int guarded_roots) {
  CFPLAN_THROW_UNLESS(guarded_roots >= 0, "planning graph: guarded_roots ", guarded_roots, " < 0");
  // The poses are checked as the planner checks them (the graph policy then checks them too).
  const ContactFormation goal_cf = planning_internal::StateCf(pair, X_goal, "goal", false);
  const ContactFormation start_cf = planning_internal::StateCf(pair, X_start, "start", false);
  GraphTask task;
  task.goal = TaskPose{X_goal, std::nullopt};
  task.start = TaskPose{X_start, std::nullopt};
  if (compliant) {
    // The guarded approach and the guarded move end at these contacts: their CFs must be nodes.
    const PathResolution resolution = DefaultPathResolution(pair);
    for (const auto& [X_free, cf, X_towards] :
         {std::make_tuple(X_goal, goal_cf, X_start), std::make_tuple(X_start, start_cf, X_goal)}) {
      if (!cf.empty()) continue;
      const std::vector<FirstContact> contacts =
          GuardedContacts(pair, X_free, X_towards, resolution);
      for (int i = 0; i < std::min<int>(guarded_roots, static_cast<int>(contacts.size())); ++i) {
        task.roots.push_back(TaskPose{contacts[i].X_contact, contacts[i].cf});
      }
    }
  }
  TaskGraphOptions task_options;
  task_options.allow_free_goal = true;  // a goal without contact is reached by a free motion
  task_options.graph = options;
  return BuildTaskGraph(pair, task, rng, task_options).result;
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
  CFPLAN_THROW_UNLESS(
      graph_options.attempts_per_cf >= 0.0 && std::isfinite(graph_options.attempts_per_cf),
      "growing graph: attempts_per_cf ", graph_options.attempts_per_cf, " is not finite and >= 0");
  const bool compliant = planner.options().compliant;
  GrowingGraphPlan result;
  long long nodes = std::min(graph_options.first_nodes, graph_options.graph.max_nodes);
  while (true) {
    GraphOptions options_now = graph_options.graph;
    options_now.max_nodes = static_cast<int>(nodes);
    result.graph = GeneratePlanningGraph(planner.pair(), X_start, X_goal, rng, options_now,
                                         compliant, planner.options().transition_candidates);
    ++result.graphs;
    const bool last = !result.graph.truncated || nodes >= graph_options.graph.max_nodes;
    const int max_attempts = planner.options().max_attempts;
    const double share = graph_options.attempts_per_cf * result.graph.graph.num_nodes();
    const int attempts = last || graph_options.attempts_per_cf == 0.0
                             ? max_attempts
                             : static_cast<int>(std::clamp(share, 1.0, double(max_attempts)));
    result.plan = planner.Plan(result.graph.graph, X_start, X_goal, rng, attempts);
    Logger().debug("growing graph: {} CFs: {}", result.graph.graph.num_nodes(),
                   PlanStatusName(result.plan.status));
    if (result.plan.ok() || last) {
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
