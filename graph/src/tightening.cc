#include "tightening.h"

#include <algorithm>
#include <cmath>

#include "cfplan/core/constants.h"
#include "cfplan/core/validity.h"

namespace cfplan::graph_internal {

std::optional<TighteningStep> ClassifyTightening(const ContactPair& pair,
                                                 const ContactFormation& less,
                                                 const ContactFormation& more) {
  std::vector<PrincipalContact> removed, added;
  for (const PrincipalContact& pc : less.pcs()) {
    if (!more.Contains(pc)) removed.push_back(pc);
  }
  for (const PrincipalContact& pc : more.pcs()) {
    if (!less.Contains(pc)) added.push_back(pc);
  }
  if (added.size() != 1 || removed.size() > 1) return std::nullopt;
  TighteningStep step;
  step.cf = more;
  step.to = added.front();
  if (removed.empty()) {
    step.kind = StepKind::kAdd;
    return step;
  }
  // A raise: the removed PC is a topological neighbour one dimension lower of the added one.
  const std::vector<PrincipalContact> lower =
      TopologicalNeighbours(pair.moving(), pair.fixed(), step.to);
  if (std::find(lower.begin(), lower.end(), removed.front()) == lower.end()) return std::nullopt;
  step.kind = StepKind::kRaise;
  step.from = removed.front();
  return step;
}

std::vector<TighteningStep> Tighten(const GuardedMotions& motions, const ContactFormation& cf,
                                    const std::vector<Eigen::Isometry3d>& starts,
                                    const TighteningOptions& options, GraphCounters* counters) {
  const ContactPair& pair = motions.pair();
  std::vector<TighteningStep> out;
  for (const Eigen::Isometry3d& X : starts) {
    for (const RigidMotion& motion : motions.FreeMotions(cf, X)) {
      const bool turning = motion.kind == RigidMotion::Kind::kRotation;
      // A full turn either way: the rotation interval is computed on the whole circle.
      const double limit = turning ? kPi : options.max_distance;
      ++counters->guarded_motions;
      const std::optional<GuardedContact> stop =
          motions.MoveToContact(cf, X, motion, limit, options.max_events);
      if (!stop) continue;
      const std::optional<TighteningStep> step = ClassifyTightening(pair, cf, stop->identified.cf);
      if (!step) {
        ++counters->tighten_not_one_step;
        continue;
      }
      const bool known = std::any_of(out.begin(), out.end(),
                                     [&](const TighteningStep& s) { return s.cf == step->cf; });
      if (known) continue;
      if (!IsValidConfiguration(pair, step->cf, stop->X_BA, options.globally_valid)) continue;
      ++counters->tighten_steps;
      out.push_back(*step);
      out.back().X_BA = stop->X_BA;
    }
  }
  return out;
}

}  // namespace cfplan::graph_internal
