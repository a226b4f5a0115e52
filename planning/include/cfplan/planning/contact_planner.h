#pragma once
/// @file
/// The two-level contact-motion planner (DESIGN.md, "Planning"). High level: the cheapest CF
/// sequence from the start CF's node to the goal CF's node of a contact-state graph
/// (CfSequenceSearch: A* with a geometric heuristic, a cost per PC change and penalties for
/// failed edges). Low level: for each pair of consecutive CFs a transition configuration of the
/// more constrained one (which lies on the boundary of the other), and in each CF of the sequence
/// a CfRoadmap path from its entry to its exit configuration. A failed segment penalises that
/// graph edge and the high level searches again, within an attempt and time budget. Every
/// segment of the result is a compliant local path at the stated resolution, except the motions
/// without contact at either end: in a compliant plan only one guarded approach from a start
/// without contact and one guarded move to a goal without contact (free_motion.h); otherwise
/// free motions through escape points. A ContactPlanner keeps its CF roadmaps across queries.

#include <map>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "cfplan/core/contact.h"
#include "cfplan/core/contact_pair.h"
#include "cfplan/core/random.h"
#include "cfplan/graph/contact_state_graph.h"
#include "cfplan/planning/cf_roadmap.h"
#include "cfplan/planning/cf_sequence_search.h"
#include "cfplan/planning/hybrid_control.h"

namespace cfplan {

/// Budgets, sizes and policies of the planner.
struct PlannerOptions {
  /// Compliant plan: every segment stays in contact; the only motions without contact are one
  /// guarded approach (a straight translation from a start without contact to its first
  /// contact) and one guarded move (from a contact found by a guarded translation from a goal
  /// without contact, straight back to that goal). False: starts and goals without contact are
  /// joined by free motions through escape points.
  bool compliant = false;
  /// High-level searches (CF sequences tried), >= 1.
  int max_attempts = 1000;
  /// Wall-clock budget [s]; 0 for none. Only a run that hits it depends on the clock.
  double time_budget_seconds = 120.0;
  /// Transition configurations tried per pair of consecutive CFs, >= 1; also the number of
  /// departure/arrival configurations (and guarded contacts) tried for a free goal or start.
  int transition_candidates = 6;
  /// How CF sequences are priced.
  CfSequenceCost cost;
  /// Roadmap sizes and the local paths' resolution and global-validity check.
  RoadmapOptions roadmap;
};

/// Outcome of planning.
enum class PlanStatus {
  kOk,               ///< a plan was found
  kStartNotInGraph,  ///< the start configuration's CF is not a node of the graph
  kGoalNotInGraph,   ///< the goal configuration's CF is not a node of the graph
  kNoCfSequence,     ///< no CF sequence joins start and goal
  kBudgetExhausted,  ///< every CF sequence tried failed within the attempt/time budget
};

/// "ok", "start-not-in-graph", "goal-not-in-graph", "no-cf-sequence", "budget-exhausted".
const char* PlanStatusName(PlanStatus status);

/// One configuration of a plan: a pose and the CF it satisfies (empty: no contact).
struct PlanWaypoint {
  ContactFormation cf;
  Eigen::Isometry3d X_BA = Eigen::Isometry3d::Identity();
};

/// What a segment of a plan is.
enum class SegmentKind {
  kCompliant,        ///< inside one CF (a compliant local path per step)
  kGuardedApproach,  ///< compliant plan: from the start without contact to its first contact
  kGuardedMove,      ///< compliant plan: from a contact straight to the goal without contact
  kFree,             ///< non-compliant plan: a free motion (straight or through an escape point)
};

/// "compliant", "guarded-approach", "guarded-move", "free".
const char* SegmentKindName(SegmentKind kind);

/// A segment of a plan: consecutive poses of the dense path.
struct PlanSegment {
  SegmentKind kind = SegmentKind::kCompliant;
  /// The CF the segment moves in (empty for the motions without contact).
  ContactFormation cf;
  /// Indices in PlanResult::path of its first and last pose (consecutive segments share one).
  int first = 0;
  int last = 0;
  /// kCompliant: the CF's constrained and free directions at the segment's first pose.
  HybridControlDirections directions;
};

/// Counters of a planning run (no timings, so that equal seeds give equal results).
struct PlanStats {
  /// High-level searches run, and penalties given to graph edges after a failed segment.
  int attempts = 0;
  int edges_penalised = 0;
  /// Segments (one per CF of a sequence tried) planned and failed.
  int segments_planned = 0;
  int segments_failed = 0;
  /// Transition configurations tried.
  int transitions_tried = 0;
  /// Roadmaps used by this query, of which built by an earlier query of the same planner.
  int roadmaps = 0;
  int roadmaps_reused = 0;
  /// Nodes of the roadmaps used (all of them, earlier queries' included), local paths checked
  /// and configurations judged by this query.
  int roadmap_nodes = 0;
  int local_paths_checked = 0;
  long long configurations_checked = 0;
};

/// The result of planning: the CF sequence, the dense path and its segments, or why not.
struct PlanResult {
  PlanStatus status = PlanStatus::kOk;
  /// Explanation when status != kOk.
  std::string message;
  /// Graph nodes of the CF sequence, start first (when found).
  std::vector<CfId> node_sequence;
  /// The CFs passed, in order; the empty CF (no contact) where a motion without contact is.
  std::vector<ContactFormation> cf_sequence;
  /// Every pose from the start to the goal configuration inclusive, consecutive ones within the
  /// resolution, each with its CF; a transition pose carries the more constrained CF of the two
  /// it joins.
  std::vector<PlanWaypoint> path;
  /// The key poses of `path`, in order: the segments' ends, the roadmap nodes passed and the
  /// corners of free motions.
  std::vector<PlanWaypoint> waypoints;
  /// Index in `path` of each waypoint.
  std::vector<int> waypoint_indices;
  /// The segments, covering `path` in order.
  std::vector<PlanSegment> segments;
  PlanStats stats;
  bool ok() const { return status == PlanStatus::kOk; }
};

/// A planner for one pair of parts that keeps its CF roadmaps (keyed by CF) across queries and
/// across graphs: a later query on the same or a grown graph reuses the samples and checked
/// local paths of the CFs it passes again. Not thread-safe.
class ContactPlanner {
 public:
  /// @param pair the parts; must outlive the planner.
  /// @throws InputError when an option is out of range.
  explicit ContactPlanner(const ContactPair& pair, const PlannerOptions& options = {});
  ~ContactPlanner();
  ContactPlanner(const ContactPlanner&) = delete;
  ContactPlanner& operator=(const ContactPlanner&) = delete;

  /// Plans a contact motion from X_start to X_goal over `graph` (see the file comment). The
  /// start and goal CFs are those identified at the poses. Deterministic for a given generator
  /// state and history of queries (unless the time budget is hit).
  /// @throws InputError when a pose is not rigid, a pose without contact overlaps B, or a pose
  ///         in contact is not a valid configuration of the CF identified there (degenerate
  ///         contact, penetration, or overlap when `options.roadmap.path.check_global`).
  /// @returns the plan or a status with a message.
  PlanResult Plan(const ContactStateGraph& graph, const Eigen::Isometry3d& X_start,
                  const Eigen::Isometry3d& X_goal, RandomGenerator& rng);
  /// As above, with at most `max_attempts` CF sequences (>= 1) instead of the options'.
  PlanResult Plan(const ContactStateGraph& graph, const Eigen::Isometry3d& X_start,
                  const Eigen::Isometry3d& X_goal, RandomGenerator& rng, int max_attempts);

  const ContactPair& pair() const { return pair_; }
  const PlannerOptions& options() const { return options_; }
  /// Roadmaps built so far, and their nodes in total.
  int num_roadmaps() const { return static_cast<int>(roadmaps_.size()); }
  int num_roadmap_nodes() const;

 private:
  const ContactPair& pair_;
  PlannerOptions options_;
  std::map<ContactFormation, std::unique_ptr<CfRoadmap>> roadmaps_;
};

/// One query of a new ContactPlanner.
/// @throws InputError as ContactPlanner::Plan.
PlanResult PlanContactMotion(const ContactPair& pair, const ContactStateGraph& graph,
                             const Eigen::Isometry3d& X_start, const Eigen::Isometry3d& X_goal,
                             RandomGenerator& rng, const PlannerOptions& options = {});

/// The contact-state graph for planning from X_start to X_goal, by the graph policy of
/// `cfplan graph` (BuildTaskGraph, graph/task_graph.h): roots at the goal CF (unless the goal has
/// no contact) and the start CF, so that both are nodes, and at the CFs guarded motions from
/// both poses reach; a goal without contact may stay without goal roots. With `compliant`, the
/// guarded contacts (GuardedContacts) of a start or goal without contact are roots too (up to
/// `guarded_roots` of each): the guarded approach and the guarded move end there.
/// @throws InputError as ContactPlanner::Plan for the poses, and as BuildTaskGraph.
GraphResult GeneratePlanningGraph(const ContactPair& pair, const Eigen::Isometry3d& X_start,
                                  const Eigen::Isometry3d& X_goal, RandomGenerator& rng,
                                  const GraphOptions& options = {}, bool compliant = false,
                                  int guarded_roots = 6);

/// Options of PlanWithGrowingGraph.
struct GrowingGraphOptions {
  /// CFs of the first graph, >= 1.
  int first_nodes = 16;
  /// Each next graph has this many times the CFs of the previous one, >= 2.
  int growth_factor = 4;
  /// The last graph's options; its max_nodes caps every graph.
  GraphOptions graph;
  /// CF sequences tried per CF of a graph that can still grow (at least one), before a bigger
  /// graph is generated: a small graph's few sequences, once tens of them have failed, are
  /// dearer to try on than growing. The AGH peg tilted on the block tried 1000 sequences of the
  /// 64-CF graph (~9 s) before the 256-CF graph's plan; over issue 10's tilted starts (seeds
  /// 0-49), 0.25 gave maxima of 1.6 / 22 / 4.1 s CPU (AGH / Factory tight / blind hole) against
  /// 2.5 / 37 / 6.2 s with 1, the other cases unchanged. The last graph gets the planner's
  /// max_attempts. >= 0; 0 gives every graph max_attempts.
  double attempts_per_cf = 0.25;
};

/// A plan and the graph it was planned over.
struct GrowingGraphPlan {
  PlanResult plan;
  GraphResult graph;
  /// Graphs generated (1 when the first one sufficed).
  int graphs = 0;
};

/// Plans over contact-state graphs of growing size: GeneratePlanningGraph with first_nodes CFs
/// (breadth-first from the roots, so the CFs nearest them come first), then growth_factor times
/// more, up to graph.max_nodes, until a plan is found or the graph is complete (not truncated)
/// or the cap is reached. Each graph is generated anew from the current generator state; the
/// roadmaps of `planner` are kept from graph to graph. Deterministic for a given generator
/// state (unless the time budget is hit).
/// @throws InputError as ContactPlanner::Plan and GeneratePlanningGraph, or for bad options.
GrowingGraphPlan PlanWithGrowingGraph(ContactPlanner& planner, const Eigen::Isometry3d& X_start,
                                      const Eigen::Isometry3d& X_goal, RandomGenerator& rng,
                                      const GrowingGraphOptions& graph_options = {});

/// PlanWithGrowingGraph with a new ContactPlanner(pair, options).
GrowingGraphPlan PlanWithGrowingGraph(const ContactPair& pair, const Eigen::Isometry3d& X_start,
                                      const Eigen::Isometry3d& X_goal, RandomGenerator& rng,
                                      const GrowingGraphOptions& graph_options = {},
                                      const PlannerOptions& options = {});

}  // namespace cfplan
