#pragma once
// Private to cfplan_planning: what one query of ContactPlanner shares between its parts, and the
// two ways its ends without contact are joined (free_ends.cc).

#include "cfplan/core/contact_pair.h"
#include "cfplan/graph/contact_state_graph.h"
#include "cfplan/planning/contact_planner.h"
#include "plan_pieces.h"
#include "sequence_planner.h"

namespace cfplan::planning_internal {

// The CF identified at X, which must be a valid configuration of it, or the empty CF for a pose
// without contact, which must then overlap B nowhere. `what` names the pose in messages.
ContactFormation StateCf(const ContactPair& pair, const Eigen::Isometry3d& X, const char* what,
                         bool check_global);

struct PlannerState {
  const ContactPair& pair;
  const ContactStateGraph& graph;
  const PlannerOptions& options;
  SequencePlanner& sequences;
  const Deadline& deadline;
};

// A compliant plan: a guarded approach from a start without contact to one of its guarded
// contacts, a contact plan, a guarded move from one of the goal's guarded contacts to a goal
// without contact; nothing else leaves contact.
PlanResult PlanCompliant(PlannerState& state, const Eigen::Isometry3d& X_start,
                         const ContactFormation& start_cf, const Eigen::Isometry3d& X_goal,
                         const ContactFormation& goal_cf);

// A plan whose ends without contact are joined by free motions (straight, or through escape
// points) to the start, the goal or seeds of the graph's CFs nearest them.
PlanResult PlanWithFreeMotions(PlannerState& state, const Eigen::Isometry3d& X_start,
                               const ContactFormation& start_cf, const Eigen::Isometry3d& X_goal,
                               const ContactFormation& goal_cf);

}  // namespace cfplan::planning_internal
