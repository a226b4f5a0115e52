#include "cfplan/planning/contact_planner.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "cfplan/core/error.h"
#include "cfplan/core/identification.h"
#include "cfplan/core/logging.h"
#include "cfplan/core/penetration.h"
#include "cfplan/core/pose.h"
#include "cfplan/core/validity.h"
#include "cfplan/planning/free_motion.h"
#include "plan_pieces.h"
#include "planner_state.h"
#include "sequence_planner.h"

namespace cfplan {

using planning_internal::Deadline;
using planning_internal::QueryRoadmaps;
using planning_internal::SequencePlanner;

const char* PlanStatusName(PlanStatus status) {
  switch (status) {
    case PlanStatus::kOk: return "ok";
    case PlanStatus::kStartNotInGraph: return "start-not-in-graph";
    case PlanStatus::kGoalNotInGraph: return "goal-not-in-graph";
    case PlanStatus::kNoCfSequence: return "no-cf-sequence";
    case PlanStatus::kBudgetExhausted: return "budget-exhausted";
  }
  return "unknown";
}

const char* SegmentKindName(SegmentKind kind) {
  switch (kind) {
    case SegmentKind::kCompliant: return "compliant";
    case SegmentKind::kGuardedApproach: return "guarded-approach";
    case SegmentKind::kGuardedMove: return "guarded-move";
    case SegmentKind::kFree: return "free";
  }
  return "unknown";
}

namespace planning_internal {

ContactFormation StateCf(const ContactPair& pair, const Eigen::Isometry3d& X, const char* what,
                         bool check_global) {
  CFPLAN_THROW_UNLESS(IsRigidTransform(X), "the ", what, " pose is not a rigid transform");
  const Identification identified = Identify(pair, X);
  if (identified.cf.empty() && identified.degenerate.empty()) {
    CFPLAN_THROW_UNLESS(!HasGlobalOverlap(pair, X), "the ", what, " pose ", PoseToText(X),
                        " has no contact but A overlaps B there");
    return identified.cf;
  }
  CFPLAN_THROW_UNLESS(!identified.cf.empty(), "the ", what, " pose ", PoseToText(X),
                      " has only degenerate contacts; give a ", what,
                      " configuration with a principal contact, or without contact");
  const ValidityReport report = CheckConfiguration(pair, identified.cf, X, check_global);
  CFPLAN_THROW_UNLESS(report.valid, "the ", what, " pose ", PoseToText(X),
                      " is not a valid configuration of its CF ", identified.cf.ToString(),
                      identified.degenerate.empty() ? "" : " (degenerate contact)",
                      report.locally_valid ? "" : " (local penetration)",
                      check_global && !report.globally_valid ? " (A and B overlap)" : "");
  return identified.cf;
}

}  // namespace planning_internal

ContactPlanner::ContactPlanner(const ContactPair& pair, const PlannerOptions& options)
    : pair_(pair), options_(options) {
  CFPLAN_THROW_UNLESS(options.max_attempts >= 1, "planner: max_attempts ", options.max_attempts,
                      " < 1");
  CFPLAN_THROW_UNLESS(options.transition_candidates >= 1, "planner: transition_candidates ",
                      options.transition_candidates, " < 1");
  CFPLAN_THROW_UNLESS(options.time_budget_seconds >= 0.0, "planner: time_budget_seconds ",
                      options.time_budget_seconds, " < 0");
  for (const double value :
       {options.cost.distance_weight, options.cost.pc_change_cost, options.cost.failure_penalty}) {
    CFPLAN_THROW_UNLESS(value >= 0.0 && std::isfinite(value), "planner: cost distance_weight ",
                        options.cost.distance_weight, ", pc_change_cost ",
                        options.cost.pc_change_cost, " and failure_penalty ",
                        options.cost.failure_penalty, " must be finite and >= 0");
  }
  // A zero resolution field means the default; the roadmaps' options keep the completed one.
  const PathResolution fallback = DefaultPathResolution(pair);
  PathResolution& r = options_.roadmap.path.resolution;
  if (r.max_translation_step == 0.0) r.max_translation_step = fallback.max_translation_step;
  if (r.max_rotation_step == 0.0) r.max_rotation_step = fallback.max_rotation_step;
}

ContactPlanner::~ContactPlanner() = default;

int ContactPlanner::num_roadmap_nodes() const {
  int nodes = 0;
  for (const auto& [cf, roadmap] : roadmaps_) nodes += roadmap->num_nodes();
  return nodes;
}

PlanResult ContactPlanner::Plan(const ContactStateGraph& graph, const Eigen::Isometry3d& X_start,
                                const Eigen::Isometry3d& X_goal, RandomGenerator& rng) {
  return Plan(graph, X_start, X_goal, rng, options_.max_attempts);
}

PlanResult ContactPlanner::Plan(const ContactStateGraph& graph, const Eigen::Isometry3d& X_start,
                                const Eigen::Isometry3d& X_goal, RandomGenerator& rng,
                                int max_attempts) {
  CFPLAN_THROW_UNLESS(max_attempts >= 1, "planner: max_attempts ", max_attempts, " < 1");
  const bool global = options_.roadmap.path.check_global;
  const ContactFormation start_cf = planning_internal::StateCf(pair_, X_start, "start", global);
  const ContactFormation goal_cf = planning_internal::StateCf(pair_, X_goal, "goal", global);
  const Deadline deadline(options_.time_budget_seconds);
  QueryRoadmaps roadmaps(pair_, options_.roadmap, &roadmaps_);
  PlanStats stats;
  SequencePlanner sequences(pair_, graph, options_, max_attempts, &roadmaps, rng, deadline, &stats);
  planning_internal::PlannerState state{pair_, graph, options_, sequences, deadline};
  PlanResult result =
      options_.compliant
          ? planning_internal::PlanCompliant(state, X_start, start_cf, X_goal, goal_cf)
          : planning_internal::PlanWithFreeMotions(state, X_start, start_cf, X_goal, goal_cf);
  roadmaps.AddStats(&stats);
  result.stats = stats;
  Logger().debug("plan: {} ({} poses, {} segments, {} attempts)", PlanStatusName(result.status),
                 result.path.size(), result.segments.size(), result.stats.attempts);
  return result;
}

PlanResult PlanContactMotion(const ContactPair& pair, const ContactStateGraph& graph,
                             const Eigen::Isometry3d& X_start, const Eigen::Isometry3d& X_goal,
                             RandomGenerator& rng, const PlannerOptions& options) {
  ContactPlanner planner(pair, options);
  return planner.Plan(graph, X_start, X_goal, rng);
}

}  // namespace cfplan
