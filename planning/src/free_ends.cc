// The ends of a plan without contact (DESIGN.md, "Planning"): joined by one guarded approach and
// one guarded move in a compliant plan, by free motions through escape points otherwise.

#include <algorithm>
#include <optional>

#include "cfplan/core/error.h"
#include "cfplan/planning/free_motion.h"
#include "planner_state.h"

namespace cfplan::planning_internal {
namespace {

// The plan of `contact` (ok) with its ends.
PlanResult Finish(PlannerState& state, const ContactPlan& contact, PlanPieces pieces) {
  PlanResult result;
  result.node_sequence = contact.node_sequence;
  FinishPlan(state.pair, std::move(pieces), &result);
  return result;
}

PlanResult Failure(PlanStatus status, std::string message) {
  PlanResult result;
  result.status = status;
  result.message = std::move(message);
  return result;
}

// The guarded contacts of a pose without contact whose CF is in the graph (at most
// transition_candidates), or {nullopt} for a pose in contact.
std::vector<std::optional<FirstContact>> Ends(PlannerState& state, const Eigen::Isometry3d& X,
                                              const ContactFormation& cf,
                                              const Eigen::Isometry3d& X_towards) {
  if (!cf.empty()) return {std::nullopt};
  std::vector<std::optional<FirstContact>> ends;
  for (FirstContact& c :
       GuardedContacts(state.pair, X, X_towards, state.options.roadmap.path.resolution)) {
    if (static_cast<int>(ends.size()) >= state.options.transition_candidates) break;
    if (state.graph.Find(c.cf)) ends.push_back(std::move(c));
  }
  return ends;
}

// The poses of the straight motion from `from` to `to` (one of them in contact, the other not),
// `from` first; every pose but the one in contact is free (GuardedContacts checked it).
std::vector<Eigen::Isometry3d> GuardedPoses(PlannerState& state, const FirstContact& c,
                                            bool towards_contact) {
  CompliantPathOptions options = state.options.roadmap.path;
  const CompliantPathResult path = PlanFreePath(state.pair, c.X_contact, c.X_free, options);
  CFPLAN_DEMAND(path.ok(), "guarded contact path: ", path.message);
  std::vector<Eigen::Isometry3d> poses = path.waypoints;  // contact first
  if (towards_contact) std::reverse(poses.begin(), poses.end());
  return poses;
}

}  // namespace

PlanResult PlanCompliant(PlannerState& state, const Eigen::Isometry3d& X_start,
                         const ContactFormation& start_cf, const Eigen::Isometry3d& X_goal,
                         const ContactFormation& goal_cf) {
  const auto approaches = Ends(state, X_start, start_cf, X_goal);
  const auto moves = Ends(state, X_goal, goal_cf, X_start);
  if (approaches.empty() || moves.empty()) {
    const char* which = approaches.empty() ? "start" : "goal";
    return Failure(approaches.empty() ? PlanStatus::kStartNotInGraph : PlanStatus::kGoalNotInGraph,
                   internal::StrCat("compliant plan: no guarded translation from the ", which,
                                    " (no contact) reaches a CF of the contact-state graph"));
  }
  PlanResult failure = Failure(PlanStatus::kBudgetExhausted, "compliant plan: no attempt made");
  for (const std::optional<FirstContact>& approach : approaches) {
    for (const std::optional<FirstContact>& move : moves) {
      if (state.deadline.Passed()) return failure;
      const Eigen::Isometry3d& X_from = approach ? approach->X_contact : X_start;
      const ContactFormation& from_cf = approach ? approach->cf : start_cf;
      const Eigen::Isometry3d& X_to = move ? move->X_contact : X_goal;
      const ContactFormation& to_cf = move ? move->cf : goal_cf;
      const ContactPlan contact = state.sequences.Run(X_from, from_cf, X_to, to_cf);
      if (!contact.ok()) {
        failure = Failure(contact.status, contact.message);
        continue;
      }
      PlanPieces pieces;
      if (approach) {
        pieces.Begin(ContactFormation{}, X_start);
        pieces.AddSegment(SegmentKind::kGuardedApproach, ContactFormation{},
                          GuardedPoses(state, *approach, true), ContactFormation{}, from_cf);
        pieces.Append(contact.pieces);
      } else {
        pieces = contact.pieces;
      }
      if (move) {
        pieces.AddSegment(SegmentKind::kGuardedMove, ContactFormation{},
                          GuardedPoses(state, *move, false), ContactFormation{},
                          ContactFormation{});
      }
      return Finish(state, contact, std::move(pieces));
    }
  }
  return failure;
}

namespace {

// Nodes of the graph by the distance of their seeds to X, nearest first.
std::vector<CfId> NodesNearest(const PlannerState& state, const Eigen::Isometry3d& X) {
  const PoseMetric metric(state.pair);
  std::vector<CfId> nodes;
  for (CfId n(0); n < state.graph.num_nodes(); ++n) nodes.push_back(n);
  std::stable_sort(nodes.begin(), nodes.end(), [&](CfId a, CfId b) {
    return metric.Distance(state.graph.nodes()[a].seed_X_BA, X) <
           metric.Distance(state.graph.nodes()[b].seed_X_BA, X);
  });
  nodes.resize(std::min<int>(state.options.transition_candidates, state.graph.num_nodes()));
  return nodes;
}

// Appends the free motion from the path's last pose.
void AddFree(PlanPieces* pieces, const FreeMotion& motion, const ContactFormation& last) {
  std::vector<Eigen::Isometry3d> poses{pieces->path.back().X_BA};
  poses.insert(poses.end(), motion.poses.begin(), motion.poses.end());
  std::vector<int> corners;
  for (int c : motion.corners) corners.push_back(c + 1);
  pieces->AddSegment(SegmentKind::kFree, ContactFormation{}, poses, ContactFormation{}, last,
                     corners);
}

// A goal without contact: a contact plan to a departure configuration (the start, else graph
// seeds nearest the goal) from which a free motion reaches the goal.
PlanResult ToFreeGoal(PlannerState& state, const Eigen::Isometry3d& X_start,
                      const ContactFormation& start_cf, const Eigen::Isometry3d& X_goal) {
  const std::vector<Eigen::Isometry3d> escapes =
      EscapePoints(state.pair, X_goal, state.options.roadmap.path.resolution);
  PlanResult failure =
      Failure(PlanStatus::kBudgetExhausted,
              internal::StrCat("no free motion to the goal from the start (straight or through ",
                               escapes.size(), " escape points of the goal)"));
  const std::vector<CfId> nodes = NodesNearest(state, X_goal);
  for (int d = -1; d < static_cast<int>(nodes.size()) && !state.deadline.Passed(); ++d) {
    const Eigen::Isometry3d& X_depart = d < 0 ? X_start : state.graph.nodes()[nodes[d]].seed_X_BA;
    const ContactFormation& depart_cf = d < 0 ? start_cf : state.graph.nodes()[nodes[d]].cf;
    if (d >= 0 && !state.sequences.Valid(depart_cf, X_depart)) continue;
    const std::optional<FreeMotion> free =
        PlanFreeMotion(state.pair, X_depart, X_goal, escapes, state.options.roadmap.path);
    if (!free) continue;
    ContactPlan contact;
    if (d < 0) {
      contact.pieces.Begin(start_cf, X_start);
      if (const std::optional<CfId> node = state.graph.Find(start_cf))
        contact.node_sequence = {*node};
    } else {
      contact = state.sequences.Run(X_start, start_cf, X_depart, depart_cf);
      if (!contact.ok()) {
        failure.message = "no contact plan to a departure configuration: " + contact.message;
        continue;
      }
    }
    PlanPieces pieces = contact.pieces;
    AddFree(&pieces, *free, ContactFormation{});
    return Finish(state, contact, std::move(pieces));
  }
  return failure;
}

// A start without contact: a free motion (planned backwards) to an arrival configuration (the
// goal, else graph seeds nearest the start), then a contact plan to the goal.
PlanResult FromFreeStart(PlannerState& state, const Eigen::Isometry3d& X_start,
                         const Eigen::Isometry3d& X_goal, const ContactFormation& goal_cf) {
  const PathResolution& resolution = state.options.roadmap.path.resolution;
  std::vector<Eigen::Isometry3d> escapes = EscapePoints(state.pair, X_start, resolution);
  if (goal_cf.empty()) {
    const std::vector<Eigen::Isometry3d> more = EscapePoints(state.pair, X_goal, resolution);
    escapes.insert(escapes.end(), more.begin(), more.end());
    const std::optional<FreeMotion> free =
        PlanFreeMotion(state.pair, X_start, X_goal, escapes, state.options.roadmap.path);
    if (!free) {
      return Failure(PlanStatus::kBudgetExhausted,
                     internal::StrCat("no free motion from the start to the goal (straight or "
                                      "through ",
                                      escapes.size(), " escape points)"));
    }
    PlanPieces pieces;
    pieces.Begin(ContactFormation{}, X_start);
    AddFree(&pieces, *free, ContactFormation{});
    return Finish(state, ContactPlan{}, std::move(pieces));
  }
  PlanResult failure =
      Failure(PlanStatus::kBudgetExhausted,
              "no free motion from the start to the goal or to a seed of the graph");
  const std::vector<CfId> nodes = NodesNearest(state, X_start);
  for (int d = -1; d < static_cast<int>(nodes.size()) && !state.deadline.Passed(); ++d) {
    const Eigen::Isometry3d& X_arrive = d < 0 ? X_goal : state.graph.nodes()[nodes[d]].seed_X_BA;
    const ContactFormation& arrive_cf = d < 0 ? goal_cf : state.graph.nodes()[nodes[d]].cf;
    if (d >= 0 && !state.sequences.Valid(arrive_cf, X_arrive)) continue;
    // Planned backwards, from the arrival (in contact, not judged) to the free start.
    const std::optional<FreeMotion> back =
        PlanFreeMotion(state.pair, X_arrive, X_start, escapes, state.options.roadmap.path);
    if (!back) continue;
    ContactPlan contact;
    if (d < 0) {
      contact.pieces.Begin(goal_cf, X_goal);
      if (const std::optional<CfId> node = state.graph.Find(goal_cf))
        contact.node_sequence = {*node};
    } else {
      contact = state.sequences.Run(X_arrive, arrive_cf, X_goal, goal_cf);
      if (!contact.ok()) {
        failure.message = "no contact plan from an arrival configuration: " + contact.message;
        continue;
      }
    }
    FreeMotion forward;
    const int n = static_cast<int>(back->poses.size());
    for (int k = n - 2; k >= 0; --k) forward.poses.push_back(back->poses[k]);  // start excluded
    forward.poses.push_back(X_arrive);
    for (int c : back->corners) forward.corners.push_back(n - 2 - c);
    PlanPieces pieces;
    pieces.Begin(ContactFormation{}, X_start);
    AddFree(&pieces, forward, arrive_cf);
    pieces.Append(contact.pieces);
    return Finish(state, contact, std::move(pieces));
  }
  return failure;
}

}  // namespace

PlanResult PlanWithFreeMotions(PlannerState& state, const Eigen::Isometry3d& X_start,
                               const ContactFormation& start_cf, const Eigen::Isometry3d& X_goal,
                               const ContactFormation& goal_cf) {
  if (start_cf.empty()) return FromFreeStart(state, X_start, X_goal, goal_cf);
  if (goal_cf.empty()) return ToFreeGoal(state, X_start, start_cf, X_goal);
  const ContactPlan contact = state.sequences.Run(X_start, start_cf, X_goal, goal_cf);
  if (!contact.ok()) return Failure(contact.status, contact.message);
  return Finish(state, contact, contact.pieces);
}

}  // namespace cfplan::planning_internal
