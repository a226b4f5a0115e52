#include "plan_pieces.h"

#include "cfplan/core/error.h"

namespace cfplan::planning_internal {

void PlanPieces::Begin(const ContactFormation& cf, const Eigen::Isometry3d& X) {
  CFPLAN_DEMAND(path.empty(), "plan pieces: Begin on a started path");
  path.push_back({cf, X});
  keys.insert(0);
}

void PlanPieces::AddSegment(SegmentKind kind, const ContactFormation& segment_cf,
                            const std::vector<Eigen::Isometry3d>& poses,
                            const ContactFormation& interior, const ContactFormation& last,
                            const std::vector<int>& corners) {
  CFPLAN_DEMAND(!path.empty(), "plan pieces: segment before Begin");
  PlanSegment segment;
  segment.kind = kind;
  segment.cf = segment_cf;
  segment.first = static_cast<int>(path.size()) - 1;
  const std::set<int> corner_set(corners.begin(), corners.end());
  for (std::size_t n = 1; n < poses.size(); ++n) {
    const bool is_last = n + 1 == poses.size();
    if (SamePose(poses[n], path.back().X_BA)) {
      if (is_last) path.back().cf = last;  // the repeated end carries the end's CF
      continue;
    }
    path.push_back({is_last ? last : interior, poses[n]});
    if (corner_set.count(static_cast<int>(n))) keys.insert(static_cast<int>(path.size()) - 1);
  }
  segment.last = static_cast<int>(path.size()) - 1;
  keys.insert(segment.last);
  // A segment without a step (a transition configuration passed through: the pose where one CF
  // is left for the next is already the path's last) is no motion; its CF is that pose's.
  if (segment.last > segment.first) segments.push_back(std::move(segment));
}

void PlanPieces::Append(const PlanPieces& tail) {
  CFPLAN_DEMAND(!path.empty() && !tail.path.empty(), "plan pieces: empty append");
  const int offset = static_cast<int>(path.size()) - 1;  // tail.path[0] is path.back()
  path.back().cf = tail.path.front().cf;
  path.insert(path.end(), tail.path.begin() + 1, tail.path.end());
  for (PlanSegment segment : tail.segments) {
    segment.first += offset;
    segment.last += offset;
    segments.push_back(std::move(segment));
  }
  for (int key : tail.keys) keys.insert(key + offset);
}

void FinishPlan(const ContactPair& pair, PlanPieces pieces, PlanResult* result) {
  for (PlanSegment& segment : pieces.segments) {
    if (segment.kind == SegmentKind::kCompliant) {
      segment.directions =
          ComputeHybridControlDirections(pair, segment.cf, pieces.path[segment.first].X_BA);
    }
  }
  result->waypoints.clear();
  result->waypoint_indices.clear();
  for (int key : pieces.keys) {
    result->waypoints.push_back(pieces.path[key]);
    result->waypoint_indices.push_back(key);
  }
  result->cf_sequence.clear();
  if (!pieces.path.empty()) result->cf_sequence.push_back(pieces.path.front().cf);
  // Each segment's first pose (a transition configuration: the more constrained CF of the two it
  // joins, or the CF a segment without a step passed through), then the segment's CF.
  for (const PlanSegment& segment : pieces.segments) {
    const ContactFormation* both[] = {&pieces.path[segment.first].cf, &segment.cf};
    for (const ContactFormation* cf : both) {
      if (result->cf_sequence.empty() || result->cf_sequence.back() != *cf) {
        result->cf_sequence.push_back(*cf);
      }
    }
  }
  // The last pose's CF (the goal's, or a transition's) closes the sequence.
  if (!pieces.path.empty() &&
      (result->cf_sequence.empty() || result->cf_sequence.back() != pieces.path.back().cf)) {
    result->cf_sequence.push_back(pieces.path.back().cf);
  }
  result->path = std::move(pieces.path);
  result->segments = std::move(pieces.segments);
}

Deadline::Deadline(double seconds) {
  if (seconds > 0.0) {
    at_ = std::chrono::steady_clock::now() +
          std::chrono::duration_cast<std::chrono::steady_clock::duration>(
              std::chrono::duration<double>(seconds));
  }
}

QueryRoadmaps::QueryRoadmaps(const ContactPair& pair, const RoadmapOptions& options,
                             std::map<ContactFormation, std::unique_ptr<CfRoadmap>>* store)
    : pair_(pair), options_(options), store_(store) {}

CfRoadmap& QueryRoadmaps::Get(const ContactFormation& cf, const Eigen::Isometry3d& seed_X_BA) {
  auto found = store_->find(cf);
  if (found == store_->end()) {
    found = store_->emplace(cf, std::make_unique<CfRoadmap>(pair_, cf, seed_X_BA, options_)).first;
    before_.emplace(cf, RoadmapStats{});
  } else if (!before_.count(cf)) {
    before_.emplace(cf, found->second->stats());
    reused_.insert(cf);
  }
  return *found->second;
}

void QueryRoadmaps::AddStats(PlanStats* stats) const {
  for (const auto& [cf, before] : before_) {
    const CfRoadmap& roadmap = *store_->at(cf);
    ++stats->roadmaps;
    stats->roadmap_nodes += roadmap.num_nodes();
    stats->local_paths_checked += roadmap.stats().edges_checked - before.edges_checked;
    stats->configurations_checked +=
        roadmap.stats().configurations_checked - before.configurations_checked;
  }
  stats->roadmaps_reused += static_cast<int>(reused_.size());
}

}  // namespace cfplan::planning_internal
