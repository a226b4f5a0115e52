#pragma once
// Internal to the generator: tightening (DESIGN.md, "Contact-state graph", step 3) — the more
// constrained neighbours of a CF that guarded motions from its configurations reach.

#include <optional>
#include <vector>

#include <Eigen/Geometry>

#include "cfplan/graph/contact_state_graph.h"
#include "cfplan/sampling/guarded_motion.h"

namespace cfplan::graph_internal {

// A more constrained neighbour reached by a guarded motion.
struct TighteningStep {
  ContactFormation cf;  // the neighbour
  StepKind kind = StepKind::kAdd;
  PrincipalContact from, to;  // as CfEdge, with the neighbour as parent
  Eigen::Isometry3d X_BA = Eigen::Isometry3d::Identity();  // where the motion stopped
};

// The step from `less` to `more` when it is one tightening step: one PC added (kAdd), or one PC
// replaced by a PC whose elements contain it (kRaise); std::nullopt otherwise.
std::optional<TighteningStep> ClassifyTightening(const ContactPair& pair,
                                                 const ContactFormation& less,
                                                 const ContactFormation& more);

// Options of Tighten.
struct TighteningOptions {
  int max_events = 6;          // events passed per motion (GuardedMotions::MoveToContact)
  double max_distance = 1.0;   // longest translation [model units]
  bool globally_valid = true;  // the stop must overlap nowhere
};

// Guarded motions along every FreeMotion of `cf` from each start (valid configurations of it):
// the CFs one step more constrained that they reach, each once (the first stop found), in the
// order found, with the stop as its configuration. Counts motions and stops in *counters.
std::vector<TighteningStep> Tighten(const GuardedMotions& motions, const ContactFormation& cf,
                                    const std::vector<Eigen::Isometry3d>& starts,
                                    const TighteningOptions& options, GraphCounters* counters);

}  // namespace cfplan::graph_internal
