#pragma once
// Private to cfplan_planning: a plan under construction (the dense path, its segments and its
// key poses), the roadmaps of one query, and the planner's clock.

#include <chrono>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <vector>

#include "cfplan/planning/contact_planner.h"

namespace cfplan::planning_internal {

// The dense path of a plan being built, its segments (directions not yet computed) and the
// indices of its key poses.
struct PlanPieces {
  std::vector<PlanWaypoint> path;
  std::vector<PlanSegment> segments;
  std::set<int> keys;

  // Starts the path at X (a key pose).
  void Begin(const ContactFormation& cf, const Eigen::Isometry3d& X);
  // Appends a segment whose poses are `poses` (poses[0] is the path's last pose, not repeated):
  // the interior poses carry `interior`, the last one `last`; poses[i] for i in `corners` and the
  // last pose are key poses. Poses equal to the previous one are skipped; a segment left without
  // a step is not recorded (the path's last pose then carries `last`).
  void AddSegment(SegmentKind kind, const ContactFormation& segment_cf,
                  const std::vector<Eigen::Isometry3d>& poses, const ContactFormation& interior,
                  const ContactFormation& last, const std::vector<int>& corners = {});
  // Appends `tail`, whose first pose is this path's last one.
  void Append(const PlanPieces& tail);
};

// Moves `pieces` into `result` (path, key waypoints, segments with their hybrid control
// directions).
void FinishPlan(const ContactPair& pair, PlanPieces pieces, PlanResult* result);

// Exactly the same pose.
inline bool SamePose(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return a.matrix() == b.matrix();
}

// The wall-clock budget of one query.
class Deadline {
 public:
  explicit Deadline(double seconds);
  bool Passed() const { return at_ && std::chrono::steady_clock::now() > *at_; }

 private:
  std::optional<std::chrono::steady_clock::time_point> at_;
};

// The roadmaps a query uses, from the planner's store (by CF), and their counters.
class QueryRoadmaps {
 public:
  QueryRoadmaps(const ContactPair& pair, const RoadmapOptions& options,
                std::map<ContactFormation, std::unique_ptr<CfRoadmap>>* store);
  // The roadmap of `cf`, built from `seed_X_BA` when the store has none.
  CfRoadmap& Get(const ContactFormation& cf, const Eigen::Isometry3d& seed_X_BA);
  // Adds this query's roadmap counters to *stats.
  void AddStats(PlanStats* stats) const;

 private:
  const ContactPair& pair_;
  const RoadmapOptions& options_;
  std::map<ContactFormation, std::unique_ptr<CfRoadmap>>* store_;
  std::map<ContactFormation, RoadmapStats> before_;  // counters when first used by this query
  std::set<ContactFormation> reused_;
};

}  // namespace cfplan::planning_internal
