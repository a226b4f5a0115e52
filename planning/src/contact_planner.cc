#include "cfplan/planning/contact_planner.h"

#include <algorithm>
#include <chrono>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <utility>

#include "cfplan/core/error.h"
#include "cfplan/core/identification.h"
#include "cfplan/core/logging.h"
#include "cfplan/core/penetration.h"
#include "cfplan/core/pose.h"
#include "cfplan/core/validity.h"
#include "cfplan/graph/seed_search.h"
#include "cfplan/graph/task_graph.h"
#include "cfplan/sampling/contact_sampler.h"
#include "cfplan/sampling/guarded_motion.h"
#include "weighted_graph.h"

namespace cfplan {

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

namespace {

// The CF identified at X, which must be a valid configuration of it; with `allow_free`, X may
// also be a configuration without contact (the empty CF), which must then overlap B nowhere.
ContactFormation StateCf(const ContactPair& pair, const Eigen::Isometry3d& X, const char* what,
                         bool check_global, bool allow_free = false) {
  CFPLAN_THROW_UNLESS(IsRigidTransform(X), "the ", what, " pose is not a rigid transform");
  const Identification identified = Identify(pair, X);
  if (allow_free && identified.cf.empty() && identified.degenerate.empty()) {
    CFPLAN_THROW_UNLESS(!HasGlobalOverlap(pair, X), "the ", what, " pose ", PoseToText(X),
                        " has no contact but A overlaps B there");
    return identified.cf;
  }
  CFPLAN_THROW_UNLESS(!identified.cf.empty(), "the ", what, " pose ", PoseToText(X),
                      " has no contact (A does not touch B); give a ", what,
                      " configuration in contact");
  const ValidityReport report = CheckConfiguration(pair, identified.cf, X, check_global);
  CFPLAN_THROW_UNLESS(report.valid, "the ", what, " pose ", PoseToText(X),
                      " is not a valid configuration of its CF ", identified.cf.ToString(),
                      identified.degenerate.empty() ? "" : " (degenerate contact)",
                      report.locally_valid ? "" : " (local penetration)",
                      check_global && !report.globally_valid ? " (A and B overlap)" : "");
  return identified.cf;
}

using UndirectedEdge = std::pair<int, int>;  // (lower, higher) node

UndirectedEdge EdgeKey(int a, int b) { return {std::min(a, b), std::max(a, b)}; }

// Exactly the same pose.
bool SamePose(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return a.matrix() == b.matrix();
}

class Planner {
 public:
  Planner(const ContactPair& pair, const ContactStateGraph& graph, RandomGenerator& rng,
          const PlannerOptions& options)
      : pair_(pair), graph_(graph), rng_(rng), options_(options), metric_(pair) {
    if (options_.time_budget_seconds > 0.0) {
      deadline_ = std::chrono::steady_clock::now() +
                  std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                      std::chrono::duration<double>(options_.time_budget_seconds));
    }
    for (const CfEdge& e : graph_.edges()) parent_of_[EdgeKey(e.parent, e.child)] = e.parent;
  }

  PlanResult Run(const Eigen::Isometry3d& X_start, const ContactFormation& start_cf,
                 const Eigen::Isometry3d& X_goal, const ContactFormation& goal_cf) {
    PlanResult result;
    const std::optional<int> start_node = graph_.Find(start_cf);
    const std::optional<int> goal_node = graph_.Find(goal_cf);
    if (!start_node) {
      result.status = PlanStatus::kStartNotInGraph;
      result.message = "the start CF " + start_cf.ToString() +
                       " is not a node of the contact-state graph (" +
                       std::to_string(graph_.num_nodes()) + " CFs); grow the graph from the start";
      return result;
    }
    if (!goal_node) {
      result.status = PlanStatus::kGoalNotInGraph;
      result.message = "the goal CF " + goal_cf.ToString() +
                       " is not a node of the contact-state graph (" +
                       std::to_string(graph_.num_nodes()) + " CFs)";
      return result;
    }
    goal_X_ = X_goal;
    goal_node_ = *goal_node;
    removed_.clear();  // edges fail towards a goal; a new goal gets them back
    std::string last_failure;
    while (true) {
      const std::optional<std::vector<int>> sequence = CfSequence(*start_node, *goal_node);
      if (!sequence) {
        result.status = PlanStatus::kNoCfSequence;
        result.message = internal::StrCat(
            "no CF sequence joins the start CF ", start_cf.ToString(), " to the goal CF ",
            goal_cf.ToString(), " in the graph",
            removed_.empty() ? "" : internal::StrCat(" after removing ", removed_.size(),
                                                     " edges whose segments failed (last: ",
                                                     last_failure, ")"));
        break;
      }
      if (stats_.attempts >= options_.max_attempts || OutOfTime()) {
        result.status = PlanStatus::kBudgetExhausted;
        result.message = internal::StrCat(
            "no plan within ", stats_.attempts, " CF sequences",
            OutOfTime() ? internal::StrCat(" and ", options_.time_budget_seconds, " s") : "",
            last_failure.empty() ? "" : " (last failure: " + last_failure + ")");
        break;
      }
      ++stats_.attempts;
      Logger().debug("plan attempt {}: {} CFs", stats_.attempts, sequence->size());
      int failed_edge = -1;
      std::optional<std::vector<PlanWaypoint>> waypoints =
          Execute(*sequence, X_start, start_cf, X_goal, goal_cf, &failed_edge, &last_failure);
      if (waypoints) {
        result.status = PlanStatus::kOk;
        result.node_sequence = *sequence;
        for (int node : *sequence) result.cf_sequence.push_back(graph_.nodes()[node].cf);
        result.waypoints = std::move(*waypoints);
        break;
      }
      if (failed_edge < 0) {
        result.status = PlanStatus::kBudgetExhausted;
        result.message = "no plan: " + last_failure;
        break;
      }
      removed_.insert(EdgeKey((*sequence)[failed_edge], (*sequence)[failed_edge + 1]));
      ++stats_.edges_removed;
    }
    return result;
  }

  // Escape points of a goal without contact: the goal translated along each axis of B and of A
  // (both signs) as far as nothing is met (A's and B's diagonals together when nothing is, else
  // half way to the first contact, by GuardedTranslation: exact); nearest to `from` first.
  std::vector<Eigen::Isometry3d> EscapePoints(const Eigen::Isometry3d& X_goal) const {
    const double reach = pair_.moving().diagonal() + pair_.fixed().diagonal();
    std::vector<Eigen::Vector3d> directions;
    for (int i = 0; i < 3; ++i) {
      for (const Eigen::Vector3d& axis :
           {Eigen::Vector3d(Eigen::Vector3d::Unit(i)), Eigen::Vector3d(X_goal.linear().col(i))}) {
        for (double sign : {1.0, -1.0}) {
          const Eigen::Vector3d v = sign * axis.normalized();
          const bool known = std::any_of(directions.begin(), directions.end(),
                                         [&](const Eigen::Vector3d& u) { return u.dot(v) > 1.0 - 1e-9; });
          if (!known) directions.push_back(v);
        }
      }
    }
    std::vector<Eigen::Isometry3d> points;
    for (const Eigen::Vector3d& v : directions) {
      const std::optional<GuardedStop> stop =
          GuardedTranslation(pair_, ContactFormation{}, X_goal, v, reach);
      const double d = stop ? 0.5 * stop->distance : reach;
      const double step = options_.roadmap.path.resolution.max_translation_step > 0.0
                              ? options_.roadmap.path.resolution.max_translation_step
                              : DefaultPathResolution(pair_).max_translation_step;
      if (d <= step) continue;
      Eigen::Isometry3d X = X_goal;
      X.translation() += d * v;
      points.push_back(X);
    }
    return points;
  }

  // The free motion from X_depart (in contact or not) to X_goal (free): the straight path, else
  // through one of `escapes` (two straight paths), nearest to X_depart first. The waypoints
  // after X_depart, or nullopt.
  std::optional<std::vector<Eigen::Isometry3d>> FreeMotion(
      const Eigen::Isometry3d& X_depart, const Eigen::Isometry3d& X_goal,
      const std::vector<Eigen::Isometry3d>& escapes) const {
    const CompliantPathResult direct = PlanFreePath(pair_, X_depart, X_goal, options_.roadmap.path);
    if (direct.ok()) {
      return std::vector<Eigen::Isometry3d>(direct.waypoints.begin() + 1, direct.waypoints.end());
    }
    std::vector<const Eigen::Isometry3d*> order;
    for (const Eigen::Isometry3d& X : escapes) order.push_back(&X);
    std::stable_sort(order.begin(), order.end(), [&](const Eigen::Isometry3d* a,
                                                     const Eigen::Isometry3d* b) {
      return metric_.Distance(X_depart, *a) < metric_.Distance(X_depart, *b);
    });
    for (const Eigen::Isometry3d* via : order) {
      const CompliantPathResult out = PlanFreePath(pair_, X_depart, *via, options_.roadmap.path);
      if (!out.ok()) continue;
      const CompliantPathResult in = PlanFreePath(pair_, *via, X_goal, options_.roadmap.path);
      if (!in.ok()) continue;
      std::vector<Eigen::Isometry3d> waypoints(out.waypoints.begin() + 1, out.waypoints.end());
      waypoints.insert(waypoints.end(), in.waypoints.begin() + 1, in.waypoints.end());
      return waypoints;
    }
    return std::nullopt;
  }

  // A plan to a goal without contact (`X_goal` free): a contact plan to a departure
  // configuration — the start itself, else graph seeds nearest the goal — from which a free
  // motion (FreeMotion: straight, or through an escape point of the goal, e.g. above a hole
  // along its axis) reaches the goal.
  PlanResult RunToFreeGoal(const Eigen::Isometry3d& X_start, const ContactFormation& start_cf,
                           const Eigen::Isometry3d& X_goal) {
    std::vector<int> nodes(graph_.num_nodes());
    for (int n = 0; n < graph_.num_nodes(); ++n) nodes[n] = n;
    std::stable_sort(nodes.begin(), nodes.end(), [&](int a, int b) {
      return metric_.Distance(graph_.nodes()[a].seed_X_BA, X_goal) <
             metric_.Distance(graph_.nodes()[b].seed_X_BA, X_goal);
    });
    const std::vector<Eigen::Isometry3d> escapes = EscapePoints(X_goal);
    PlanResult result;
    result.status = PlanStatus::kBudgetExhausted;
    result.message = internal::StrCat("no free motion to the goal from the start (straight or through ",
                                      escapes.size(), " escape points of the goal)");
    const int departures = std::min<int>(options_.transition_candidates, graph_.num_nodes());
    for (int d = -1; d < departures && !OutOfTime(); ++d) {
      const Eigen::Isometry3d& X_depart = d < 0 ? X_start : graph_.nodes()[nodes[d]].seed_X_BA;
      if (d >= 0 && !Valid(CfOf(nodes[d]), X_depart)) continue;
      const std::optional<std::vector<Eigen::Isometry3d>> free = FreeMotion(X_depart, X_goal, escapes);
      if (!free) continue;
      PlanResult contact;
      if (d < 0) {
        contact.node_sequence = {*graph_.Find(start_cf)};
        contact.cf_sequence = {start_cf};
        contact.waypoints = {{start_cf, X_start}};
      } else {
        contact = Run(X_start, start_cf, X_depart, CfOf(nodes[d]));
        if (!contact.ok()) {
          result.message = "no contact plan to a departure configuration: " + contact.message;
          continue;
        }
      }
      result = std::move(contact);
      result.cf_sequence.push_back(ContactFormation{});
      std::vector<PlanWaypoint>& w = result.waypoints;
      for (const Eigen::Isometry3d& X : *free) w.push_back({ContactFormation{}, X});
      result.status = PlanStatus::kOk;
      result.message.clear();
      break;
    }
    return result;
  }

  // From a start without contact: a free motion (FreeMotion, through escape points of the free
  // start and goal) to an arrival configuration — the goal itself, else the seeds of the graph's
  // CFs nearest the start — then a contact plan from there to the goal.
  PlanResult RunFromFreeStart(const Eigen::Isometry3d& X_start, const Eigen::Isometry3d& X_goal,
                              const ContactFormation& goal_cf) {
    std::vector<Eigen::Isometry3d> escapes = EscapePoints(X_start);
    PlanResult result;
    result.status = PlanStatus::kBudgetExhausted;
    if (goal_cf.empty()) {
      const std::vector<Eigen::Isometry3d> more = EscapePoints(X_goal);
      escapes.insert(escapes.end(), more.begin(), more.end());
      const std::optional<std::vector<Eigen::Isometry3d>> free = FreeMotion(X_start, X_goal, escapes);
      if (!free) {
        result.message = internal::StrCat("no free motion from the start to the goal (straight or "
                                          "through ", escapes.size(), " escape points)");
        return result;
      }
      result.status = PlanStatus::kOk;
      result.cf_sequence = {ContactFormation{}};
      result.waypoints = {{ContactFormation{}, X_start}};
      for (const Eigen::Isometry3d& X : *free) result.waypoints.push_back({ContactFormation{}, X});
      return result;
    }
    result.message = "no free motion from the start to the goal or to a seed of the graph";
    std::vector<int> nodes(graph_.num_nodes());
    for (int n = 0; n < graph_.num_nodes(); ++n) nodes[n] = n;
    std::stable_sort(nodes.begin(), nodes.end(), [&](int a, int b) {
      return metric_.Distance(graph_.nodes()[a].seed_X_BA, X_start) <
             metric_.Distance(graph_.nodes()[b].seed_X_BA, X_start);
    });
    const int arrivals = std::min<int>(options_.transition_candidates, graph_.num_nodes());
    for (int d = -1; d < arrivals && !OutOfTime(); ++d) {
      const Eigen::Isometry3d& X_arrive = d < 0 ? X_goal : graph_.nodes()[nodes[d]].seed_X_BA;
      const ContactFormation arrive_cf = d < 0 ? goal_cf : CfOf(nodes[d]);
      if (d >= 0 && !Valid(arrive_cf, X_arrive)) continue;
      // Planned backwards, from the arrival (in contact, not judged) to the free start.
      const std::optional<std::vector<Eigen::Isometry3d>> back =
          FreeMotion(X_arrive, X_start, escapes);
      if (!back) continue;
      PlanResult contact;
      if (d < 0) {
        const std::optional<int> node = graph_.Find(goal_cf);
        if (node) contact.node_sequence = {*node};
        contact.cf_sequence = {goal_cf};
        contact.waypoints = {{goal_cf, X_goal}};
      } else {
        contact = Run(X_arrive, arrive_cf, X_goal, goal_cf);
        if (!contact.ok()) {
          result.message = "no contact plan from an arrival configuration: " + contact.message;
          continue;
        }
      }
      result = std::move(contact);
      result.cf_sequence.insert(result.cf_sequence.begin(), ContactFormation{});
      std::vector<PlanWaypoint> waypoints;
      for (auto it = back->rbegin(); it != back->rend(); ++it) {
        waypoints.push_back({ContactFormation{}, *it});  // the start first
      }
      waypoints.insert(waypoints.end(), result.waypoints.begin(), result.waypoints.end());
      result.waypoints = std::move(waypoints);
      result.status = PlanStatus::kOk;
      result.message.clear();
      break;
    }
    return result;
  }

  // Adds the roadmaps' counters to `result`.
  void Finish(PlanResult* result) {
    for (const auto& [node, roadmap] : roadmaps_) {
      stats_.roadmap_nodes += roadmap->num_nodes();
      stats_.local_paths_checked += roadmap->stats().edges_checked;
      stats_.configurations_checked += roadmap->stats().configurations_checked;
    }
    stats_.roadmaps = static_cast<int>(roadmaps_.size());
    result->stats = stats_;
  }

 private:
  bool OutOfTime() const {
    return deadline_ && std::chrono::steady_clock::now() > *deadline_;
  }

  const ContactFormation& CfOf(int node) const { return graph_.nodes()[node].cf; }

  // High level: shortest CF sequence over the edges not removed (unit lengths).
  std::optional<std::vector<int>> CfSequence(int from, int to) const {
    using Graph = planning_internal::WeightedGraph;
    const int n = graph_.num_nodes();
    Graph g(n);
    for (const CfEdge& e : graph_.edges()) {
      if (removed_.count(EdgeKey(e.parent, e.child))) continue;
      boost::add_edge(e.parent, e.child, 1.0, g);
    }
    return planning_internal::ShortestPath(g, from, to);
  }

  CfRoadmap& RoadmapOf(int node) {
    auto found = roadmaps_.find(node);
    if (found == roadmaps_.end()) {
      found = roadmaps_
                  .emplace(node, std::make_unique<CfRoadmap>(pair_, CfOf(node),
                                                             graph_.nodes()[node].seed_X_BA,
                                                             options_.roadmap))
                  .first;
    }
    return *found->second;
  }

  bool Valid(const ContactFormation& cf, const Eigen::Isometry3d& X) const {
    return IsValidConfiguration(pair_, cf, X, options_.roadmap.path.check_global);
  }

  SeedSearchOptions SearchOptions() const {
    SeedSearchOptions search;
    search.parent_samples = 0;
    search.globally_valid = options_.roadmap.path.check_global;
    return search;
  }

  // True when a short compliant path leaves T (a configuration of `more`) into `less`.
  bool LeavesInto(const Eigen::Isometry3d& T, const ContactFormation& more,
                  const ContactFormation& less) {
    const SeedSearchResult near = FindSeedNear(pair_, {T}, less, rng_, SearchOptions());
    if (!near.seed) return false;
    CompliantPathRequest request;
    request.cf = less;
    request.X_start = T;
    request.start_cf = more;
    request.X_end = *near.seed;
    const CompliantPathResult path = PlanCompliantPath(pair_, request, options_.roadmap.path);
    return path.ok();
  }

  // Transition configurations between consecutive CFs `from` (entered at `current`) and `to`:
  // valid configurations of the more constrained of the two, nearest to `current` first (the
  // goal first when it is one). Leaving into a less constrained CF, each must be left into it.
  std::vector<Eigen::Isometry3d> TransitionCandidates(int from, int to, const RoadmapEnd& current) {
    const int more = parent_of_.at(EdgeKey(from, to));
    const ContactFormation& more_cf = CfOf(more);
    std::vector<Eigen::Isometry3d> pool;
    if (more == to && to == goal_node_) pool.push_back(goal_X_);
    if (current.cf == more_cf) pool.push_back(current.X_BA);
    const SeedSearchResult near = FindSeedNear(pair_, {current.X_BA}, more_cf, rng_, SearchOptions());
    if (near.seed) pool.push_back(*near.seed);
    const Eigen::Isometry3d& seed = graph_.nodes()[more].seed_X_BA;
    SampleRequest request;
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
                       return metric_.Distance(current.X_BA, a) <
                              metric_.Distance(current.X_BA, b);
                     });
    pool.insert(pool.end(), others.begin(), others.end());

    std::vector<Eigen::Isometry3d> candidates;
    for (const Eigen::Isometry3d& T : pool) {
      if (static_cast<int>(candidates.size()) >= options_.transition_candidates) break;
      const bool duplicate = std::any_of(candidates.begin(), candidates.end(),
                                         [&](const Eigen::Isometry3d& c) { return SamePose(c, T); });
      if (duplicate || !Valid(more_cf, T)) continue;
      if (more == from && !LeavesInto(T, more_cf, CfOf(to))) continue;
      candidates.push_back(T);
    }
    return candidates;
  }

  static void Append(const std::vector<Eigen::Isometry3d>& path, const ContactFormation& interior,
                     const ContactFormation& last, std::vector<PlanWaypoint>* out) {
    for (std::size_t n = 1; n < path.size(); ++n) {
      if (SamePose(path[n], out->back().X_BA)) continue;  // repeated pose
      out->push_back({n + 1 == path.size() ? last : interior, path[n]});
    }
  }

  // Low level over one CF sequence; on failure sets *failed_edge to the index i of the edge
  // (sequence[i], sequence[i + 1]) to blame (-1 for none) and *why.
  std::optional<std::vector<PlanWaypoint>> Execute(const std::vector<int>& sequence,
                                                   const Eigen::Isometry3d& X_start,
                                                   const ContactFormation& start_cf,
                                                   const Eigen::Isometry3d& X_goal,
                                                   const ContactFormation& goal_cf,
                                                   int* failed_edge, std::string* why) {
    std::vector<PlanWaypoint> waypoints{{start_cf, X_start}};
    RoadmapEnd current{X_start, start_cf};
    const int m = static_cast<int>(sequence.size()) - 1;
    for (int i = 0; i < m; ++i) {
      const int from = sequence[i];
      const int to = sequence[i + 1];
      const ContactFormation& more_cf = CfOf(parent_of_.at(EdgeKey(from, to)));
      ++stats_.segments_planned;
      bool found = false;
      for (const Eigen::Isometry3d& T : TransitionCandidates(from, to, current)) {
        ++stats_.transitions_tried;
        const RoadmapQueryResult query = RoadmapOf(from).Connect(current, {T, more_cf}, rng_);
        if (query.found) {
          Append(query.waypoints, CfOf(from), more_cf, &waypoints);
          current = {T, more_cf};
          found = true;
          break;
        }
        *why = query.message;
        if (OutOfTime()) break;
      }
      if (!found) {
        ++stats_.segments_failed;
        if (why->empty()) *why = "no transition configuration";
        *why = internal::StrCat("segment ", i, " in ", CfOf(from).ToString(), " towards ",
                                CfOf(to).ToString(), ": ", *why);
        *failed_edge = i;
        return std::nullopt;
      }
    }
    if (!(current.cf == goal_cf && SamePose(current.X_BA, X_goal))) {
      ++stats_.segments_planned;
      const RoadmapQueryResult query =
          RoadmapOf(sequence[m]).Connect(current, {X_goal, goal_cf}, rng_);
      if (!query.found) {
        ++stats_.segments_failed;
        *why = internal::StrCat("last segment in ", CfOf(sequence[m]).ToString(), ": ",
                                query.message);
        *failed_edge = m - 1;
        return std::nullopt;
      }
      Append(query.waypoints, CfOf(sequence[m]), goal_cf, &waypoints);
    }
    return waypoints;
  }

  const ContactPair& pair_;
  const ContactStateGraph& graph_;
  RandomGenerator& rng_;
  const PlannerOptions& options_;
  PoseMetric metric_;
  std::optional<std::chrono::steady_clock::time_point> deadline_;
  std::map<UndirectedEdge, int> parent_of_;  // the more constrained end of each graph edge
  std::set<UndirectedEdge> removed_;
  std::map<int, std::unique_ptr<CfRoadmap>> roadmaps_;
  Eigen::Isometry3d goal_X_ = Eigen::Isometry3d::Identity();
  int goal_node_ = -1;
  PlanStats stats_;
};

}  // namespace

PlanResult PlanContactMotion(const ContactPair& pair, const ContactStateGraph& graph,
                             const Eigen::Isometry3d& X_start, const Eigen::Isometry3d& X_goal,
                             RandomGenerator& rng, const PlannerOptions& options) {
  CFPLAN_THROW_UNLESS(options.max_attempts >= 1, "planner: max_attempts ", options.max_attempts,
                      " < 1");
  CFPLAN_THROW_UNLESS(options.transition_candidates >= 1, "planner: transition_candidates ",
                      options.transition_candidates, " < 1");
  CFPLAN_THROW_UNLESS(options.time_budget_seconds >= 0.0, "planner: time_budget_seconds ",
                      options.time_budget_seconds, " < 0");
  const bool global = options.roadmap.path.check_global;
  const ContactFormation start_cf = StateCf(pair, X_start, "start", global, /*allow_free=*/true);
  const ContactFormation goal_cf = StateCf(pair, X_goal, "goal", global, /*allow_free=*/true);
  Planner planner(pair, graph, rng, options);
  PlanResult result;
  if (start_cf.empty()) {
    result = planner.RunFromFreeStart(X_start, X_goal, goal_cf);
  } else if (goal_cf.empty() && !graph.Find(start_cf)) {
    result.status = PlanStatus::kStartNotInGraph;
    result.message = "the start CF " + start_cf.ToString() + " is not a node of the graph";
  } else {
    result = goal_cf.empty() ? planner.RunToFreeGoal(X_start, start_cf, X_goal)
                             : planner.Run(X_start, start_cf, X_goal, goal_cf);
  }
  planner.Finish(&result);
  Logger().debug("plan: {} ({} waypoints, {} attempts)", PlanStatusName(result.status),
                 result.waypoints.size(), result.stats.attempts);
  return result;
}

GraphResult GeneratePlanningGraph(const ContactPair& pair, const Eigen::Isometry3d& X_start,
                                  const Eigen::Isometry3d& X_goal, RandomGenerator& rng,
                                  const GraphOptions& options) {
  // The poses are checked as the planner checks them (the graph policy then checks them too).
  StateCf(pair, X_goal, "goal", false, /*allow_free=*/true);
  StateCf(pair, X_start, "start", false, /*allow_free=*/true);
  GraphTask task;
  task.goal = TaskPose{X_goal, std::nullopt};
  task.start = TaskPose{X_start, std::nullopt};
  TaskGraphOptions task_options;
  task_options.allow_free_goal = true;  // a goal without contact is reached by a free motion
  task_options.graph = options;
  return BuildTaskGraph(pair, task, rng, task_options).result;
}

GrowingGraphPlan PlanWithGrowingGraph(const ContactPair& pair, const Eigen::Isometry3d& X_start,
                                      const Eigen::Isometry3d& X_goal, RandomGenerator& rng,
                                      const GrowingGraphOptions& graph_options,
                                      const PlannerOptions& options) {
  CFPLAN_THROW_UNLESS(graph_options.first_nodes >= 1, "growing graph: first_nodes ",
                      graph_options.first_nodes, " < 1");
  CFPLAN_THROW_UNLESS(graph_options.growth_factor >= 2, "growing graph: growth_factor ",
                      graph_options.growth_factor, " < 2");
  CFPLAN_THROW_UNLESS(graph_options.graph.max_nodes >= 1, "growing graph: max_nodes ",
                      graph_options.graph.max_nodes, " < 1");
  GrowingGraphPlan result;
  long long nodes = std::min(graph_options.first_nodes, graph_options.graph.max_nodes);
  while (true) {
    GraphOptions options_now = graph_options.graph;
    options_now.max_nodes = static_cast<int>(nodes);
    result.graph = GeneratePlanningGraph(pair, X_start, X_goal, rng, options_now);
    ++result.graphs;
    result.plan = PlanContactMotion(pair, result.graph.graph, X_start, X_goal, rng, options);
    Logger().debug("growing graph: {} CFs: {}", result.graph.graph.num_nodes(),
                   PlanStatusName(result.plan.status));
    if (result.plan.ok() || !result.graph.truncated || nodes >= graph_options.graph.max_nodes) {
      return result;
    }
    nodes = std::min<long long>(nodes * graph_options.growth_factor, graph_options.graph.max_nodes);
  }
}

}  // namespace cfplan
