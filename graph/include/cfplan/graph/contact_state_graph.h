#pragma once
/// @file
/// The contact-state graph and its divide-and-merge generator (DESIGN.md, "Contact-state graph"):
/// nodes are CFs with their dofs and a seed configuration, edges join neighbouring CFs, found by
/// relaxing a CF (a PC dropped or lowered) and by tightening it (guarded motions to the first
/// contact event: a PC added or raised), breadth-first from roots, in parallel and
/// deterministically.

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "cfplan/core/contact.h"
#include "cfplan/core/contact_pair.h"
#include "cfplan/core/dof.h"
#include "cfplan/core/random.h"
#include "cfplan/core/typed_index.h"
#include "cfplan/graph/relaxation.h"
#include "cfplan/sampling/seed_search.h"

namespace cfplan {

struct CfTag {};
/// Index of a node (a CF) of a ContactStateGraph: `graph.nodes()[id]`; ids are assigned 0, 1, ...
/// in the order the nodes are added, and files and the CLI print them as plain numbers.
using CfId = TypedIndex<CfTag>;

/// The step an edge records, from its more constrained end (`parent`) to its less constrained
/// end (`child`) or back.
enum class StepKind {
  kDrop,     ///< relax: the parent's PC `from` dropped
  kReplace,  ///< relax: the parent's PC `from` replaced by the child's lower PC `to`
  kAdd,      ///< tighten: the child gains the parent's PC `to` (a guarded motion reached it)
  kRaise,    ///< tighten: the child's PC `from` raised to the parent's PC `to` (v-f -> e-f -> f-f)
};

/// "drop", "replace", "add", "raise".
const char* StepKindName(StepKind kind);
/// True for kAdd and kRaise (found by a guarded motion from the child), false for relaxations
/// (found from the parent).
bool IsTightening(StepKind kind);

/// Why a node is a root of the growth (bit flags).
enum RootRole : unsigned {
  kNotARoot = 0,
  kGoalRoot = 1,      ///< the goal CF, or a CF guarded motions from the goal pose reached
  kStartRoot = 2,     ///< the start CF, or a CF guarded motions from the start pose reached
  kScenarioRoot = 4,  ///< a root the scenario names (or a CF reached from it)
  kGuardedRoot = 8,   ///< reached by guarded motions from a root pose (not the pose's own CF)
};

/// A node: a CF, its dofs at the seed, and the seed (a valid configuration of the CF).
struct CfNode {
  ContactFormation cf;
  DegreesOfFreedom dof;
  Eigen::Isometry3d seed_X_BA = Eigen::Isometry3d::Identity();
  /// True for goal roots (roles & kGoalRoot).
  bool goal = false;
  /// RootRole flags; kNotARoot for a CF the growth found.
  unsigned roles = kNotARoot;
  /// Breadth-first layer: 0 for roots.
  int depth = 0;
  /// Distance from the seed to the nearest contact not in the CF [model units]
  /// (GuardedMotions::NearestOtherContact); +infinity when there is none.
  double margin = 0.0;
};

/// An edge between a CF (`parent`) and a less constrained neighbour (`child`).
struct CfEdge {
  /// The more constrained end.
  CfId parent{0};
  /// The less constrained end.
  CfId child{0};
  /// The step, and which end it was found from (the parent for relaxations, the child for
  /// tightenings).
  StepKind kind = StepKind::kDrop;
  /// kDrop: the parent's dropped PC; kReplace: the parent's replaced PC; kRaise: the child's
  /// raised PC; unset for kAdd.
  PrincipalContact from;
  /// kReplace: the child's replacement; kAdd: the parent's added PC; kRaise: the parent's raised
  /// PC; unset for kDrop.
  PrincipalContact to;
};

/// A contact-state graph: nodes unique by CF (canonical form), at most one edge per node pair.
class ContactStateGraph {
 public:
  /// The node of `cf`, or nullopt.
  std::optional<CfId> Find(const ContactFormation& cf) const;
  /// Adds a node (its CF must be new); returns its id (the number of nodes before).
  CfId AddNode(CfNode node);
  /// True when nodes i and j are joined by an edge.
  bool Joined(CfId i, CfId j) const;
  /// Adds the edge unless the two nodes are already joined; returns whether it was added.
  bool AddEdge(const CfEdge& edge);
  const std::vector<CfNode>& nodes() const { return nodes_; }
  const std::vector<CfEdge>& edges() const { return edges_; }
  int num_nodes() const { return static_cast<int>(nodes_.size()); }
  int num_edges() const { return static_cast<int>(edges_.size()); }
  /// The nodes joined to node i, ascending.
  std::vector<CfId> Neighbours(CfId i) const;
  /// Adds RootRole flags to node i (and sets its `goal` flag for kGoalRoot).
  void AddRoles(CfId i, unsigned roles);

  /// The plain-int spellings of 0.1.0, kept until 1.0.
  [[deprecated("pass CfIds")]] bool Joined(int i, int j) const { return Joined(CfId(i), CfId(j)); }
  [[deprecated("pass a CfId")]] std::vector<int> Neighbours(int i) const {
    const std::vector<CfId> ids = Neighbours(CfId(i));
    return std::vector<int>(ids.begin(), ids.end());
  }
  [[deprecated("pass a CfId")]] void AddRoles(int i, unsigned roles) { AddRoles(CfId(i), roles); }

 private:
  std::vector<CfNode> nodes_;
  std::vector<CfEdge> edges_;
  std::map<ContactFormation, CfId> index_;  // node of each CF
  std::set<std::pair<CfId, CfId>> joined_;  // (smaller, larger) node of each edge
};

/// A CF the generator starts from, with a valid configuration of it (a goal root).
struct GoalCf {
  ContactFormation cf;
  Eigen::Isometry3d seed_X_BA = Eigen::Isometry3d::Identity();
};

/// A root of the growth: a CF, a valid configuration of it, and why it is a root.
struct GraphRoot {
  ContactFormation cf;
  Eigen::Isometry3d seed_X_BA = Eigen::Isometry3d::Identity();
  /// RootRole flags, at least one.
  unsigned roles = kGoalRoot;
  /// Push the seed away from the nearest other contact (WidenSeedMargin) before growing; false
  /// keeps a given pose (a goal or start) as the seed.
  bool widen = false;
};

/// Where A may be: seeds outside are not kept, candidates whose PCs cannot touch inside are
/// not searched (DESIGN.md step 6).
struct RegionOfInterest {
  /// When set, A's origin must lie in this box (in B).
  std::optional<Eigen::AlignedBox3d> box;
  /// When > 0, A's origin must lie within this distance [model units] of one of `centres`.
  double distance = 0.0;
  /// Centres for `distance` (e.g. A's origin at the start and at the goal), in B.
  std::vector<Eigen::Vector3d> centres;
  /// True when no bound is set.
  bool unbounded() const { return !box && !(distance > 0.0); }
  /// True when A's origin at X_BA is in the region.
  bool Contains(const Eigen::Isometry3d& X_BA) const;
  /// False when no point of B's box `box_B` is within `reach` of the region (e.g. an element of
  /// B out of reach of an element of A whose points are within `reach` of A's origin).
  bool Reaches(const Eigen::AlignedBox3d& box_B, double reach) const;
};

/// The bound that cut the growth.
enum class GraphBound {
  kNone,       ///< the graph is complete (within the region of interest)
  kMaxNodes,   ///< max_nodes reached: candidates that would be new CFs were not kept
  kMaxDepth,   ///< CFs at max_depth were not expanded
  kTimeLimit,  ///< time_limit_seconds ran out (the only bound that depends on the clock)
};

/// "none", "max-nodes", "max-depth", "time-limit".
const char* GraphBoundName(GraphBound bound);

/// Options of the generator.
struct GraphOptions {
  /// Stop growing once the graph has this many nodes, >= 1 (the result says it was cut).
  int max_nodes = 1000;
  /// Expand CFs only up to this breadth-first depth (roots are depth 0); -1: no limit.
  int max_depth = -1;
  /// Wall-clock budget [s]; 0: none. A graph cut by it depends on the machine.
  double time_limit_seconds = 0.0;
  /// Where A may be.
  RegionOfInterest region;
  /// Worker threads for the candidates of one layer, >= 0; 0: every core. The graph is the same
  /// for every value.
  int threads = 0;
  /// Configurations of each CF, besides its seed, that tightening and constructions start from
  /// (SampleContacts from the seed, globally valid), >= 0.
  int parent_samples = 2;
  /// Candidates the sampler tries per such sample (by projection: local moves from the previous
  /// sample are enough for starts) before it gives up on it, >= 1.
  int parent_sample_tries = 20;
  /// Of those, the first this many (seed included) start guarded motions, >= 1.
  int tighten_starts = 3;
  /// Of those, the first this many (seed included) start a candidate's construction, >= 1.
  int construct_starts = 3;
  /// Contact events a guarded motion passes without a change of CF before it gives up, >= 1.
  int tighten_events = 6;
  /// Longest guarded translation, times the sum of A's and B's bounding-box diagonals, > 0.
  double tighten_distance = 1.0;
  /// How seeds are constructed, and the random search after a construction failed (its
  /// parent_samples is ignored: the starts above are used).
  SeedConstructionOptions construction;
  SeedSearchOptions seed_search{0, 6, 1e-3, 0.2, true};  // no samples, 6 tries per start, global
  /// How new seeds are pushed inside their CF.
  SeedMarginOptions margin;
  /// A new CF is kept only when its seed, pushed inside it, keeps this many contact tolerances
  /// from every contact not in the CF (GuardedMotions::NearestOtherContact) and its line and
  /// plane PCs' regions are at least this long / wide (TouchingRegion: a region thinner than that
  /// lowers its PC when it shrinks), >= 0; roots are kept as given.
  double min_margin_tolerances = 100.0;
  /// Called after each CF's candidates were merged, with the CFs examined so far and the CFs in
  /// the graph so far (e.g. for a progress bar); from the calling thread. May be empty.
  std::function<void(int examined, int known)> on_progress;
};

/// Why a candidate neighbour has no seed.
enum class UnseededReason {
  kOutsideRegion,  ///< its PCs cannot touch with A's origin in the region (or its seed lies
                   ///< outside)
  kImpossibleByConstruction,  ///< the motion that realises it is blocked or does not exist from
                              ///< every start, and the random search found nothing
  kBudgetSpent,  ///< the construction's end was not valid, and the random search spent its budget
  kNoMargin,     ///< every seed found lies closer than GraphOptions::min_margin to
                 ///< another contact (a CF that exists only within the tolerance)
};

/// "outside-region", "impossible-by-construction", "budget-spent", "no-margin".
const char* UnseededReasonName(UnseededReason reason);

/// A relaxation candidate without a seed.
struct UnseededCandidate {
  /// The node it was a candidate of.
  CfId parent{0};
  /// The candidate CF, and the relaxation that gives it.
  ContactFormation cf;
  StepKind kind = StepKind::kDrop;
  UnseededReason reason = UnseededReason::kBudgetSpent;
  /// The construction's verdict from the parent's seed, in words.
  std::string detail;
};

/// Counters of a generation (no timings: equal seeds give equal counters).
struct GraphCounters {
  /// Relaxation candidates examined (not counting those already joined), seeded and not.
  int candidates = 0;
  int constructed = 0;  ///< seeded by construction
  int searched = 0;     ///< seeded by the random search after the construction failed
  /// Guarded motions run by tightening, and those that reached a CF one step away.
  long long guarded_motions = 0;
  long long tighten_steps = 0;
  /// Stops of guarded motions whose CF is not one step away (two PCs at once, a PC lost).
  long long tighten_not_one_step = 0;
  /// Tightenings to a new CF whose seed could not be given the minimum margin (not kept).
  long long tighten_no_margin = 0;
};

/// The generator's result.
struct GraphResult {
  ContactStateGraph graph;
  /// True when a bound cut the growth (`cut_by`).
  bool truncated = false;
  GraphBound cut_by = GraphBound::kNone;
  /// Relaxation candidates examined, and those left without a seed (`unseeded_candidates`: not
  /// counting a candidate whose CF another step joined to its parent after all).
  int candidates = 0;
  int unseeded = 0;
  std::vector<UnseededCandidate> unseeded_candidates;
  GraphCounters counters;
};

/// Divide and merge from goal CFs (GenerateContactStateGraph with each goal as a goal root whose
/// seed is kept).
/// @throws InputError when a goal's seed does not satisfy its CF or an option is out of range.
GraphResult GenerateContactStateGraph(const ContactPair& pair, const std::vector<GoalCf>& goals,
                                      RandomGenerator& rng, const GraphOptions& options = {});

/// Divide and merge (DESIGN.md, "Contact-state graph"): breadth-first from the roots, layer by
/// layer. For each CF of a layer: its relaxation candidates (LessConstrainedNeighbours) are
/// realised by ConstructNeighbourSeed from its seed or samples, else by FindSeedNear; its
/// tightenings are the CFs one step away (a PC added, or raised) that guarded motions along its
/// FreeMotions reach from its seed and samples (GuardedMotions::MoveToContact). Every seed is
/// judged by CheckConfiguration with global overlap, kept only inside the region of interest,
/// and pushed inside its CF (WidenSeedMargin). A neighbour already in the graph is joined, a new
/// one is kept with its seed; one node per canonical CF. The candidates of a layer are realised
/// on `options.threads` threads with random streams derived from one draw of `rng`, the CF and
/// the candidate, and merged in a fixed order: the graph is the same for every thread count.
/// @throws InputError when a root's seed is not a globally valid configuration of its CF or an
///         option is out of range.
GraphResult GenerateContactStateGraph(const ContactPair& pair, const std::vector<GraphRoot>& roots,
                                      RandomGenerator& rng, const GraphOptions& options = {});

/// GraphViz DOT of the graph (Boost's writer): node labels are the CFs' type summaries and dofs,
/// with the canonical CF and seed pose as attributes; edge labels are the step kinds.
std::string ContactStateGraphToDot(const ContactStateGraph& graph);

/// GraphML of the graph (Boost's writer), with the same attributes as the DOT output.
std::string ContactStateGraphToGraphMl(const ContactStateGraph& graph);

}  // namespace cfplan
