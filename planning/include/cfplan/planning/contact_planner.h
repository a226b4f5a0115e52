#pragma once
/// @file
/// The two-level contact-motion planner (DESIGN.md, "Planning"). High level: the shortest CF
/// sequence from the start CF's node to the goal CF's node of a contact-state graph (Boost.Graph
/// Dijkstra, unit edge lengths). Low level: for each pair of consecutive CFs a transition
/// configuration of the more constrained one (which lies on the boundary of the other), and in
/// each CF of the sequence a CfRoadmap path from its entry to its exit configuration. A failed
/// segment removes that graph edge and the high level searches again, within an attempt and
/// time budget. Every segment of the result is a compliant local path at the stated resolution.

#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "cfplan/core/contact.h"
#include "cfplan/core/contact_pair.h"
#include "cfplan/core/random.h"
#include "cfplan/graph/contact_state_graph.h"
#include "cfplan/planning/cf_roadmap.h"

namespace cfplan {

/// Budgets and sizes of the planner.
struct PlannerOptions {
  /// High-level searches (CF sequences tried), >= 1.
  int max_attempts = 16;
  /// Wall-clock budget [s]; 0 for none. Only a run that hits it depends on the clock.
  double time_budget_seconds = 120.0;
  /// Transition configurations tried per pair of consecutive CFs, >= 1.
  int transition_candidates = 6;
  /// Roadmap sizes and the local paths' resolution and global-validity check.
  RoadmapOptions roadmap;
};

/// Outcome of planning.
enum class PlanStatus {
  kOk,                ///< a plan was found
  kStartNotInGraph,   ///< the start configuration's CF is not a node of the graph
  kGoalNotInGraph,    ///< the goal configuration's CF is not a node of the graph
  kNoCfSequence,      ///< no CF sequence joins start and goal (with the edges left)
  kBudgetExhausted,   ///< every CF sequence tried failed within the attempt/time budget
};

/// "ok", "start-not-in-graph", "goal-not-in-graph", "no-cf-sequence", "budget-exhausted".
const char* PlanStatusName(PlanStatus status);

/// One waypoint of a plan: a configuration and the CF it satisfies.
struct PlanWaypoint {
  ContactFormation cf;
  Eigen::Isometry3d X_BA = Eigen::Isometry3d::Identity();
};

/// Counters of a planning run (no timings, so that equal seeds give equal results).
struct PlanStats {
  /// High-level searches run, and graph edges removed after a failed segment.
  int attempts = 0;
  int edges_removed = 0;
  /// Segments (one per CF of a sequence tried) planned and failed.
  int segments_planned = 0;
  int segments_failed = 0;
  /// Transition configurations tried.
  int transitions_tried = 0;
  /// Roadmaps built, and their nodes, local paths checked and configurations judged in total.
  int roadmaps = 0;
  int roadmap_nodes = 0;
  int local_paths_checked = 0;
  long long configurations_checked = 0;
};

/// The result of planning: the CF sequence and the dense waypoints, or why not.
struct PlanResult {
  PlanStatus status = PlanStatus::kOk;
  /// Explanation when status != kOk.
  std::string message;
  /// Graph nodes of the CF sequence, start first (when found).
  std::vector<int> node_sequence;
  /// Their CFs; when the goal has no contact, followed by the empty CF (free space), which has
  /// no node.
  std::vector<ContactFormation> cf_sequence;
  /// Waypoints from the start to the goal configuration inclusive; consecutive ones are within
  /// the resolution and every one satisfies its CF. A transition waypoint is labelled with the
  /// more constrained CF of the two it joins.
  std::vector<PlanWaypoint> waypoints;
  PlanStats stats;
  bool ok() const { return status == PlanStatus::kOk; }
};

/// Plans a contact motion from X_start to X_goal over `graph`. The start and goal CFs are those
/// identified at the poses. A start without contact is left by a free motion (straight, or
/// through an escape point of the start or goal) to an arrival configuration — the goal, else the
/// seeds of the graph's CFs nearest the start — from which the contact plan continues. A goal without contact (e.g. a peg assembled with
/// clearance) is reached by a free motion (PlanFreePath: no contact, no overlap) from a
/// departure configuration — the start, else the seeds of the graph's CFs nearest the goal
/// (up to `transition_candidates`), each reached by a contact plan: the straight path, else two
/// straight paths through an escape point of the goal (the goal translated along an axis of B or
/// of A as far as nothing is met, found by GuardedTranslation; e.g. above a hole on its axis).
/// @throws InputError when a pose is not rigid, a pose without contact overlaps B, or a pose
///         in contact is not a valid configuration of the CF identified there (degenerate contact, penetration, or overlap when
///         `options.roadmap.path.check_global`), or an option is out of range.
/// @returns the plan or a status with a message.
PlanResult PlanContactMotion(const ContactPair& pair, const ContactStateGraph& graph,
                             const Eigen::Isometry3d& X_start, const Eigen::Isometry3d& X_goal,
                             RandomGenerator& rng, const PlannerOptions& options = {});

/// The contact-state graph for planning from X_start to X_goal, by the graph policy of
/// `cfplan graph` (BuildTaskGraph, graph/task_graph.h): roots at the goal CF (unless the goal has
/// no contact) and the start CF, so that both are nodes, and at the CFs guarded motions from
/// both poses reach; a goal without contact may stay without goal roots.
/// @throws InputError as PlanContactMotion for the poses, and as BuildTaskGraph.
GraphResult GeneratePlanningGraph(const ContactPair& pair, const Eigen::Isometry3d& X_start,
                                  const Eigen::Isometry3d& X_goal, RandomGenerator& rng,
                                  const GraphOptions& options = {});

/// Options of PlanWithGrowingGraph.
struct GrowingGraphOptions {
  /// CFs of the first graph, >= 1.
  int first_nodes = 16;
  /// Each next graph has this many times the CFs of the previous one, >= 2.
  int growth_factor = 4;
  /// The last graph's options; its max_nodes caps every graph.
  GraphOptions graph;
};

/// A plan and the graph it was planned over.
struct GrowingGraphPlan {
  PlanResult plan;
  GraphResult graph;
  /// Graphs generated (1 when the first one sufficed).
  int graphs = 0;
};

/// Plans over contact-state graphs of growing size: GeneratePlanningGraph with first_nodes CFs
/// (breadth-first from the goal and start CFs, so the CFs nearest both come first), then
/// growth_factor times more, up to graph.max_nodes, until a plan is found or the graph is
/// complete (not truncated) or the cap is reached. Each graph is generated anew from the current
/// generator state; deterministic for a given generator state (unless the time budget is hit).
/// @throws InputError as PlanContactMotion and GeneratePlanningGraph, or for bad options.
GrowingGraphPlan PlanWithGrowingGraph(const ContactPair& pair, const Eigen::Isometry3d& X_start,
                                      const Eigen::Isometry3d& X_goal, RandomGenerator& rng,
                                      const GrowingGraphOptions& graph_options = {},
                                      const PlannerOptions& options = {});

}  // namespace cfplan
