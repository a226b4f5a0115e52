#pragma once
// Private to cfplan_planning: the two levels between two configurations in contact — CF
// sequences from CfSequenceSearch, and for each a transition configuration per pair of
// consecutive CFs and a roadmap path inside each CF (DESIGN.md, "Planning").

#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "cfplan/core/contact_pair.h"
#include "cfplan/core/random.h"
#include "cfplan/graph/contact_state_graph.h"
#include "cfplan/planning/contact_planner.h"
#include "cfplan/sampling/guarded_motion.h"
#include "cfplan/sampling/seed_search.h"
#include "plan_pieces.h"

namespace cfplan::planning_internal {

// A plan between two configurations in contact, or why not.
struct ContactPlan {
  PlanStatus status = PlanStatus::kOk;
  std::string message;
  std::vector<CfId> node_sequence;
  PlanPieces pieces;
  bool ok() const { return status == PlanStatus::kOk; }
};

class SequencePlanner {
 public:
  SequencePlanner(const ContactPair& pair, const ContactStateGraph& graph,
                  const PlannerOptions& options, int max_attempts, QueryRoadmaps* roadmaps,
                  RandomGenerator& rng, const Deadline& deadline, PlanStats* stats);

  // From X_start (a valid configuration of start_cf) to X_goal (of goal_cf), both in contact:
  // CF sequences by A*, each executed; a failed segment penalises its edge.
  ContactPlan Run(const Eigen::Isometry3d& X_start, const ContactFormation& start_cf,
                  const Eigen::Isometry3d& X_goal, const ContactFormation& goal_cf);

  // True when X is a valid configuration of cf (globally when the options say so).
  bool Valid(const ContactFormation& cf, const Eigen::Isometry3d& X) const;

 private:
  const ContactFormation& CfOf(CfId node) const { return graph_.nodes()[node].cf; }
  SeedSearchOptions NearSearch() const;
  bool PathInto(const Eigen::Isometry3d& T, const ContactFormation& more,
                const ContactFormation& less, const Eigen::Isometry3d& X) const;
  std::optional<Eigen::Isometry3d> LeavingPoint(const Eigen::Isometry3d& T,
                                                const ContactFormation& more,
                                                const ContactFormation& less);
  const std::vector<Eigen::Isometry3d>& TransitionSamples(CfId more);
  std::vector<Eigen::Isometry3d> TransitionPool(CfId more, CfId less, const RoadmapEnd& current,
                                                bool sampled);
  std::vector<Eigen::Isometry3d> TransitionCandidates(CfId from, CfId to, const RoadmapEnd& current,
                                                      bool sampled,
                                                      std::vector<Eigen::Isometry3d>* tried);
  bool Execute(const std::vector<CfId>& sequence, const Eigen::Isometry3d& X_start,
               const ContactFormation& start_cf, PlanPieces* pieces, int* failed_edge,
               std::string* why);

  // The plan so far on arriving at the last node of a sequence prefix.
  struct Arrival {
    PlanPieces pieces;
    RoadmapEnd current;
  };
  std::pair<int, Arrival> Resume(const std::vector<CfId>& sequence,
                                 const Eigen::Isometry3d& X_start,
                                 const ContactFormation& start_cf) const;

  const ContactPair& pair_;
  const ContactStateGraph& graph_;
  const PlannerOptions& options_;
  int max_attempts_;
  QueryRoadmaps* roadmaps_;
  RandomGenerator& rng_;
  const Deadline& deadline_;
  PlanStats* stats_;
  PoseMetric metric_;
  GuardedMotions motions_;
  std::map<std::pair<CfId, CfId>, CfId> parent_of_;  // the more constrained end of each edge
  Eigen::Isometry3d goal_X_ = Eigen::Isometry3d::Identity();
  ContactFormation goal_cf_;
  CfId goal_node_;
  // Samples of a node's CF for its transition pools, and whether the sampler fell short.
  struct PooledSamples {
    std::vector<Eigen::Isometry3d> samples;
    bool exhausted = false;
  };
  static constexpr int kMaxTransitionSamples = 4;
  std::map<CfId, PooledSamples> transition_samples_;
  // Arrivals of the sequences executed so far, by node prefix (two nodes at least).
  std::map<std::vector<CfId>, Arrival> arrivals_;
};

}  // namespace cfplan::planning_internal
