#include "sequence_planner.h"

#include <algorithm>

#include "cfplan/core/error.h"
#include "cfplan/core/logging.h"
#include "cfplan/core/projection.h"
#include "cfplan/core/validity.h"
#include "cfplan/sampling/contact_sampler.h"
#include "cfplan/sampling/seed_search.h"

namespace cfplan::planning_internal {
namespace {

std::pair<CfId, CfId> EdgeKey(CfId a, CfId b) { return {std::min(a, b), std::max(a, b)}; }

}  // namespace

SequencePlanner::SequencePlanner(const ContactPair& pair, const ContactStateGraph& graph,
                                 const PlannerOptions& options, int max_attempts,
                                 QueryRoadmaps* roadmaps, RandomGenerator& rng,
                                 const Deadline& deadline, PlanStats* stats)
    : pair_(pair), graph_(graph), options_(options), max_attempts_(max_attempts),
      roadmaps_(roadmaps), rng_(rng), deadline_(deadline), stats_(stats), metric_(pair),
      motions_(pair) {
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
    if (stats_->attempts >= max_attempts_ || deadline_.Passed()) {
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
    Logger().debug("plan attempt {} failed: {}", stats_->attempts, last_failure);
    search.Penalise((*sequence)[failed_edge], (*sequence)[failed_edge + 1]);
    ++stats_->edges_penalised;
  }
}

// The random search for a configuration of a CF near one given configuration.
SeedSearchOptions SequencePlanner::NearSearch() const {
  SeedSearchOptions search;
  search.parent_samples = 0;
  search.globally_valid = options_.roadmap.path.check_global;
  return search;
}

// True when a short path goes from T (a configuration of `more`) to X in `less`.
bool SequencePlanner::PathInto(const Eigen::Isometry3d& T, const ContactFormation& more,
                               const ContactFormation& less, const Eigen::Isometry3d& X) const {
  CompliantPathRequest request;
  request.cf = less;
  request.X_start = T;
  request.start_cf = more;
  request.X_end = X;
  return PlanCompliantPath(pair_, request, options_.roadmap.path).ok();
}

// Where the motion from T (a configuration of `more`) leaves `more` for `less`, if it does.
// First the separating motion is constructed (the tilt about the edge that stays, the pivot
// about the point that stays), two path steps long at most. When the new PC's elements are
// apart at T, the construction first slides A, keeping `more`: then the motion leaves from the
// slide's end, the constructed configuration projected back onto `more`. Else a configuration
// of `less` is searched near T (the random search of the seeds). Either must be reached by a
// short path. Measured on the AGH peg tilted on the block, seed 3: from the peg's bottom flat on
// the block to that face on the hole's rim, the random search alone left no candidate in 902 of
// 996 pools.
std::optional<Eigen::Isometry3d> SequencePlanner::LeavingPoint(const Eigen::Isometry3d& T,
                                                               const ContactFormation& more,
                                                               const ContactFormation& less) {
  const PathResolution& resolution = options_.roadmap.path.resolution;
  SeedConstructionOptions construction;
  construction.globally_valid = options_.roadmap.path.check_global;
  construction.max_rotation = 2.0 * resolution.max_rotation_step;
  construction.max_translation = 2.0 * resolution.max_translation_step / pair_.moving().diagonal();
  const ConstructedSeed built = ConstructNeighbourSeed(motions_, more, T, less, construction);
  if (built.seed) {
    const std::optional<Eigen::Isometry3d> back =
        ProjectOntoContactFormation(pair_, more, *built.seed);
    const Eigen::Isometry3d& leaving = back && Valid(more, *back) ? *back : T;
    if (PathInto(leaving, more, less, *built.seed)) return leaving;
  }
  const SeedSearchResult near = FindSeedNear(pair_, {T}, less, rng_, NearSearch());
  if (near.seed && PathInto(T, more, less, *near.seed)) return T;
  return std::nullopt;
}

// Configurations of node `more` to try as transitions, best first, in two tiers. Near: the goal
// when it is that CF, the current configuration when it is, one found near the current
// configuration, one found near the seed of `less` (the other end of the edge; when it is the
// next CF, that is where the motion leaves `more` for it: e.g. an edge on a face next to the
// face's boundary edge it is about to cross). Sampled, tried only when no near one was
// connected: the CF's seed and samples of it, nearest to the current configuration first.
std::vector<Eigen::Isometry3d> SequencePlanner::TransitionPool(CfId more, CfId less,
                                                               const RoadmapEnd& current,
                                                               bool sampled) {
  const ContactFormation& more_cf = CfOf(more);
  std::vector<Eigen::Isometry3d> pool;
  if (!sampled) {
    if (more == goal_node_ && more_cf == goal_cf_) pool.push_back(goal_X_);
    if (current.cf == more_cf) pool.push_back(current.X_BA);
    for (const Eigen::Isometry3d& X : {current.X_BA, graph_.nodes()[less].seed_X_BA}) {
      const SeedSearchResult near = FindSeedNear(pair_, {X}, more_cf, rng_, NearSearch());
      if (near.seed) pool.push_back(*near.seed);
    }
    return pool;
  }
  const std::vector<Eigen::Isometry3d>& samples = TransitionSamples(more);
  pool.push_back(graph_.nodes()[more].seed_X_BA);
  pool.insert(pool.end(), samples.begin(), samples.end());
  std::stable_sort(pool.begin(), pool.end(),
                   [&](const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
                     return metric_.Distance(current.X_BA, a) < metric_.Distance(current.X_BA, b);
                   });
  return pool;
}

// Samples of node `more`'s CF for its transition pools, kept from visit to visit: the first
// visit draws transition_candidates, each later one adds one, up to kMaxTransitionSamples
// times that, until the sampler falls short. Drawing them anew at every visit cost three
// quarters of the time of the Factory tight peg tilted on the plate (perf, seed 4): the
// two-PC CFs at the rim are narrow, and each sample took up to max_tries_per_sample tries (of
// up to RoadmapOptions::max_hybrid_iterations resamplings each).
const std::vector<Eigen::Isometry3d>& SequencePlanner::TransitionSamples(CfId more) {
  PooledSamples& pooled = transition_samples_[more];
  const int wanted = pooled.samples.empty() ? options_.transition_candidates : 1;
  const int cap = kMaxTransitionSamples * options_.transition_candidates;
  if (pooled.exhausted || static_cast<int>(pooled.samples.size()) >= cap) return pooled.samples;
  const SampleOptions request =
      RoadmapSampleRequest(options_.roadmap, CfOf(more), graph_.nodes()[more].seed_X_BA, wanted);
  const SampleResult drawn = SampleContacts(pair_, request, rng_);
  pooled.samples.insert(pooled.samples.end(), drawn.samples.begin(), drawn.samples.end());
  pooled.exhausted = static_cast<int>(drawn.samples.size()) < wanted;
  return pooled.samples;
}

// Valid transition configurations between consecutive CFs `from` (entered at `current`) and
// `to`, of one tier of the pool, not among *tried, which they join (at most
// transition_candidates in all); leaving into a less constrained CF, each must be left into it
// by a short path.
std::vector<Eigen::Isometry3d> SequencePlanner::TransitionCandidates(
    CfId from, CfId to, const RoadmapEnd& current, bool sampled,
    std::vector<Eigen::Isometry3d>* tried) {
  const CfId more = parent_of_.at(EdgeKey(from, to));
  const ContactFormation& more_cf = CfOf(more);
  std::vector<Eigen::Isometry3d> candidates;
  for (const Eigen::Isometry3d& T :
       TransitionPool(more, more == from ? to : from, current, sampled)) {
    if (static_cast<int>(tried->size()) >= options_.transition_candidates) break;
    if (!Valid(more_cf, T)) continue;
    const std::optional<Eigen::Isometry3d> leaving =
        more == from ? LeavingPoint(T, more_cf, CfOf(to)) : T;
    if (!leaving) continue;
    const bool duplicate =
        std::any_of(tried->begin(), tried->end(),
                    [&](const Eigen::Isometry3d& c) { return SamePose(c, *leaving); });
    if (duplicate) continue;
    tried->push_back(*leaving);
    candidates.push_back(*leaving);
  }
  return candidates;
}

// Where executing `sequence` resumes: its longest prefix that an earlier sequence arrived at
// (the index of that prefix's last node and the plan so far), else its start.
std::pair<int, SequencePlanner::Arrival> SequencePlanner::Resume(
    const std::vector<CfId>& sequence, const Eigen::Isometry3d& X_start,
    const ContactFormation& start_cf) const {
  for (int k = static_cast<int>(sequence.size()) - 1; k >= 1; --k) {
    const auto it = arrivals_.find(std::vector<CfId>(sequence.begin(), sequence.begin() + k + 1));
    if (it != arrivals_.end()) return {k, it->second};
  }
  Arrival start{PlanPieces{}, RoadmapEnd{X_start, start_cf}};
  start.pieces.Begin(start_cf, X_start);
  return {0, std::move(start)};
}

// Low level over one CF sequence; on failure sets *failed_edge to the index i of the edge
// (sequence[i], sequence[i + 1]) to blame (-1 for none) and *why. Segments that an earlier
// sequence with the same prefix planned are not planned again: each arrival is kept, and the
// one at the failed segment's CF is dropped, so that the next sequence through that edge enters
// the CF at a new transition configuration.
bool SequencePlanner::Execute(const std::vector<CfId>& sequence, const Eigen::Isometry3d& X_start,
                              const ContactFormation& start_cf, PlanPieces* pieces,
                              int* failed_edge, std::string* why) {
  auto [resumed, arrival] = Resume(sequence, X_start, start_cf);
  *pieces = std::move(arrival.pieces);
  RoadmapEnd current = arrival.current;
  const int m = static_cast<int>(sequence.size()) - 1;
  const auto forget = [&](int i) {
    arrivals_.erase(std::vector<CfId>(sequence.begin(), sequence.begin() + i + 1));
  };
  for (int i = resumed; i < m; ++i) {
    const CfId from = sequence[i];
    const CfId to = sequence[i + 1];
    const ContactFormation& more_cf = CfOf(parent_of_.at(EdgeKey(from, to)));
    ++stats_->segments_planned;
    bool found = false;
    why->clear();
    std::vector<Eigen::Isometry3d> tried;
    for (const bool sampled : {false, true}) {
      if (found || deadline_.Passed()) break;
      for (const Eigen::Isometry3d& T : TransitionCandidates(from, to, current, sampled, &tried)) {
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
    }
    if (!found) {
      ++stats_->segments_failed;
      if (why->empty()) *why = "no transition configuration";
      *why = internal::StrCat("segment ", i, " in ", CfOf(from).ToString(), " towards ",
                              CfOf(to).ToString(), ": ", *why);
      *failed_edge = i;
      forget(i);
      return false;
    }
    arrivals_[std::vector<CfId>(sequence.begin(), sequence.begin() + i + 2)] = {*pieces, current};
  }
  if (current.cf == goal_cf_ && SamePose(current.X_BA, goal_X_)) return true;
  ++stats_->segments_planned;
  CfRoadmap& roadmap = roadmaps_->Get(CfOf(sequence[m]), graph_.nodes()[sequence[m]].seed_X_BA);
  const RoadmapQueryResult query = roadmap.Connect(current, {goal_X_, goal_cf_}, rng_);
  if (!query.found) {
    ++stats_->segments_failed;
    *why = internal::StrCat("last segment in ", CfOf(sequence[m]).ToString(), ": ", query.message);
    *failed_edge = m - 1;
    forget(m);
    return false;
  }
  pieces->AddSegment(SegmentKind::kCompliant, CfOf(sequence[m]), query.waypoints, CfOf(sequence[m]),
                     goal_cf_, query.node_waypoints);
  return true;
}

}  // namespace cfplan::planning_internal
