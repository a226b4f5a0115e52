#include "sequence_planner.h"

#include <algorithm>

#include "cfplan/core/error.h"
#include "cfplan/core/logging.h"
#include "cfplan/core/validity.h"
#include "cfplan/sampling/contact_sampler.h"
#include "cfplan/sampling/seed_search.h"

namespace cfplan::planning_internal {
namespace {

std::pair<CfId, CfId> EdgeKey(CfId a, CfId b) { return {std::min(a, b), std::max(a, b)}; }

}  // namespace

SequencePlanner::SequencePlanner(const ContactPair& pair, const ContactStateGraph& graph,
                                 const PlannerOptions& options, QueryRoadmaps* roadmaps,
                                 RandomGenerator& rng, const Deadline& deadline, PlanStats* stats)
    : pair_(pair), graph_(graph), options_(options), roadmaps_(roadmaps), rng_(rng),
      deadline_(deadline), stats_(stats), metric_(pair) {
  for (const CfEdge& e : graph_.edges()) parent_of_[EdgeKey(e.parent, e.child)] = e.parent;
}

bool SequencePlanner::Valid(const ContactFormation& cf, const Eigen::Isometry3d& X) const {
  return IsValidConfiguration(pair_, cf, X, options_.roadmap.path.check_global);
}

ContactPlan SequencePlanner::Run(const Eigen::Isometry3d& X_start, const ContactFormation& start_cf,
                                 const Eigen::Isometry3d& X_goal, const ContactFormation& goal_cf) {
  ContactPlan result;
  const std::optional<CfId> start_node = graph_.Find(start_cf);
  const std::optional<CfId> goal_node = graph_.Find(goal_cf);
  if (!start_node || !goal_node) {
    result.status = start_node ? PlanStatus::kGoalNotInGraph : PlanStatus::kStartNotInGraph;
    result.message = internal::StrCat(
        "the ", start_node ? "goal" : "start", " CF ", (start_node ? goal_cf : start_cf).ToString(),
        " is not a node of the contact-state graph (", graph_.num_nodes(), " CFs)",
        start_node ? "" : "; grow the graph from the start");
    return result;
  }
  goal_X_ = X_goal;
  goal_cf_ = goal_cf;
  goal_node_ = *goal_node;
  CfSequenceSearch search(graph_, metric_, options_.cost);
  search.SetConfiguration(*start_node, X_start);
  search.SetConfiguration(*goal_node, X_goal);
  std::string last_failure;
  while (true) {
    const std::optional<std::vector<CfId>> sequence = search.Find(*start_node, *goal_node);
    if (!sequence) {
      result.status = PlanStatus::kNoCfSequence;
      result.message =
          internal::StrCat("no CF sequence joins the start CF ", start_cf.ToString(),
                           " to the goal CF ", goal_cf.ToString(), " in the graph (",
                           graph_.num_nodes(), " CFs, ", graph_.num_edges(), " edges)");
      return result;
    }
    if (stats_->attempts >= options_.max_attempts || deadline_.Passed()) {
      result.status = PlanStatus::kBudgetExhausted;
      result.message = internal::StrCat(
          "no plan within ", stats_->attempts, " CF sequences",
          deadline_.Passed() ? internal::StrCat(" and ", options_.time_budget_seconds, " s") : "",
          last_failure.empty() ? "" : " (last failure: " + last_failure + ")");
      return result;
    }
    ++stats_->attempts;
    Logger().debug("plan attempt {}: {} CFs, cost {}", stats_->attempts, sequence->size(),
                   search.SequenceCost(*sequence));
    int failed_edge = -1;
    PlanPieces pieces;
    if (Execute(*sequence, X_start, start_cf, &pieces, &failed_edge, &last_failure)) {
      result.node_sequence = *sequence;
      result.pieces = std::move(pieces);
      return result;
    }
    if (failed_edge < 0) {
      result.status = PlanStatus::kBudgetExhausted;
      result.message = "no plan: " + last_failure;
      return result;
    }
    search.Penalise((*sequence)[failed_edge], (*sequence)[failed_edge + 1]);
    ++stats_->edges_penalised;
  }
}

bool SequencePlanner::LeavesInto(const Eigen::Isometry3d& T, const ContactFormation& more,
                                 const ContactFormation& less) {
  SeedSearchOptions search;
  search.parent_samples = 0;
  search.globally_valid = options_.roadmap.path.check_global;
  const SeedSearchResult near = FindSeedNear(pair_, {T}, less, rng_, search);
  if (!near.seed) return false;
  CompliantPathRequest request;
  request.cf = less;
  request.X_start = T;
  request.start_cf = more;
  request.X_end = *near.seed;
  return PlanCompliantPath(pair_, request, options_.roadmap.path).ok();
}

// Configurations of node `more` to try as transitions, best first: the goal when it is that CF,
// the current configuration when it is, one found near the current configuration, one found
// near the seed of `less` (the other end of the edge; when it is the next CF, that is where the
// motion leaves `more` for it: e.g. an edge on a face next to the face's boundary edge it is
// about to cross), then the CF's seed and samples of it, nearest to the current configuration
// first.
std::vector<Eigen::Isometry3d> SequencePlanner::TransitionPool(CfId more, CfId less,
                                                               const RoadmapEnd& current) {
  const ContactFormation& more_cf = CfOf(more);
  std::vector<Eigen::Isometry3d> pool;
  if (more == goal_node_ && more_cf == goal_cf_) pool.push_back(goal_X_);
  if (current.cf == more_cf) pool.push_back(current.X_BA);
  SeedSearchOptions search;
  search.parent_samples = 0;
  search.globally_valid = options_.roadmap.path.check_global;
  const SeedSearchResult near = FindSeedNear(pair_, {current.X_BA}, more_cf, rng_, search);
  if (near.seed) pool.push_back(*near.seed);
  const SeedSearchResult towards =
      FindSeedNear(pair_, {graph_.nodes()[less].seed_X_BA}, more_cf, rng_, search);
  if (towards.seed) pool.push_back(*towards.seed);
  const Eigen::Isometry3d& seed = graph_.nodes()[more].seed_X_BA;
  SampleOptions request;
  request.cf = more_cf;
  request.seed_X_BA = seed;
  request.count = options_.transition_candidates;
  request.max_tries_per_sample = options_.roadmap.max_tries_per_sample;
  request.globally_valid = options_.roadmap.path.check_global;
  const SampleResult samples = SampleContacts(pair_, request, rng_);
  std::vector<Eigen::Isometry3d> others{seed};
  others.insert(others.end(), samples.samples.begin(), samples.samples.end());
  std::stable_sort(others.begin(), others.end(),
                   [&](const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
                     return metric_.Distance(current.X_BA, a) < metric_.Distance(current.X_BA, b);
                   });
  pool.insert(pool.end(), others.begin(), others.end());
  return pool;
}

// Valid transition configurations between consecutive CFs `from` (entered at `current`) and
// `to`; leaving into a less constrained CF, each must be left into it by a short path.
std::vector<Eigen::Isometry3d> SequencePlanner::TransitionCandidates(CfId from, CfId to,
                                                                     const RoadmapEnd& current) {
  const CfId more = parent_of_.at(EdgeKey(from, to));
  const ContactFormation& more_cf = CfOf(more);
  std::vector<Eigen::Isometry3d> candidates;
  for (const Eigen::Isometry3d& T : TransitionPool(more, more == from ? to : from, current)) {
    if (static_cast<int>(candidates.size()) >= options_.transition_candidates) break;
    const bool duplicate = std::any_of(candidates.begin(), candidates.end(),
                                       [&](const Eigen::Isometry3d& c) { return SamePose(c, T); });
    if (duplicate || !Valid(more_cf, T)) continue;
    if (more == from && !LeavesInto(T, more_cf, CfOf(to))) continue;
    candidates.push_back(T);
  }
  return candidates;
}

// Low level over one CF sequence; on failure sets *failed_edge to the index i of the edge
// (sequence[i], sequence[i + 1]) to blame (-1 for none) and *why.
bool SequencePlanner::Execute(const std::vector<CfId>& sequence, const Eigen::Isometry3d& X_start,
                              const ContactFormation& start_cf, PlanPieces* pieces,
                              int* failed_edge, std::string* why) {
  pieces->Begin(start_cf, X_start);
  RoadmapEnd current{X_start, start_cf};
  const int m = static_cast<int>(sequence.size()) - 1;
  for (int i = 0; i < m; ++i) {
    const CfId from = sequence[i];
    const CfId to = sequence[i + 1];
    const ContactFormation& more_cf = CfOf(parent_of_.at(EdgeKey(from, to)));
    ++stats_->segments_planned;
    bool found = false;
    why->clear();
    for (const Eigen::Isometry3d& T : TransitionCandidates(from, to, current)) {
      ++stats_->transitions_tried;
      CfRoadmap& roadmap = roadmaps_->Get(CfOf(from), graph_.nodes()[from].seed_X_BA);
      const RoadmapQueryResult query = roadmap.Connect(current, {T, more_cf}, rng_);
      if (query.found) {
        pieces->AddSegment(SegmentKind::kCompliant, CfOf(from), query.waypoints, CfOf(from),
                           more_cf, query.node_waypoints);
        current = {T, more_cf};
        found = true;
        break;
      }
      *why = query.message;
      if (deadline_.Passed()) break;
    }
    if (!found) {
      ++stats_->segments_failed;
      if (why->empty()) *why = "no transition configuration";
      *why = internal::StrCat("segment ", i, " in ", CfOf(from).ToString(), " towards ",
                              CfOf(to).ToString(), ": ", *why);
      *failed_edge = i;
      return false;
    }
  }
  if (current.cf == goal_cf_ && SamePose(current.X_BA, goal_X_)) return true;
  ++stats_->segments_planned;
  CfRoadmap& roadmap = roadmaps_->Get(CfOf(sequence[m]), graph_.nodes()[sequence[m]].seed_X_BA);
  const RoadmapQueryResult query = roadmap.Connect(current, {goal_X_, goal_cf_}, rng_);
  if (!query.found) {
    ++stats_->segments_failed;
    *why = internal::StrCat("last segment in ", CfOf(sequence[m]).ToString(), ": ", query.message);
    *failed_edge = m - 1;
    return false;
  }
  pieces->AddSegment(SegmentKind::kCompliant, CfOf(sequence[m]), query.waypoints, CfOf(sequence[m]),
                     goal_cf_, query.node_waypoints);
  return true;
}

}  // namespace cfplan::planning_internal
