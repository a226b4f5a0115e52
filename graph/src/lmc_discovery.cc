#include "cfplan/graph/lmc_discovery.h"

#include <algorithm>
#include <string>

#include <spdlog/spdlog.h>

#include "cfplan/core/error.h"
#include "cfplan/core/identification.h"
#include "cfplan/core/logging.h"
#include "cfplan/core/pose.h"
#include "cfplan/core/validity.h"
#include "cfplan/sampling/guarded_motion.h"
#include "graph_tolerances.h"

namespace cfplan {
namespace {

// A unit vector uniform on the sphere of the span of `basis` (orthonormal, non-empty).
Eigen::Vector3d RandomDirection(const std::vector<Eigen::Vector3d>& basis, RandomGenerator& rng) {
  for (;;) {
    Eigen::Vector3d v = Eigen::Vector3d::Zero();
    for (const Eigen::Vector3d& b : basis) v += rng.Normal() * b;
    const double norm = v.norm();
    if (norm > kRandomDirectionMinNorm) return v / norm;
  }
}

bool Holds(const ContactFormation& outer, const ContactFormation& inner) {
  return std::all_of(inner.pcs().begin(), inner.pcs().end(),
                     [&](const PrincipalContact& pc) { return outer.Contains(pc); });
}

}  // namespace

LmcSearchResult DiscoverLmcCfs(const ContactPair& pair, const ContactFormation& cf,
                               const Eigen::Isometry3d& X_BA, RandomGenerator& rng,
                               const LmcSearchOptions& options) {
  CFPLAN_THROW_UNLESS(options.walks >= 1, "LMC search: walks ", options.walks, " must be >= 1");
  CFPLAN_THROW_UNLESS(options.max_steps >= 1, "LMC search: max_steps ", options.max_steps,
                      " must be >= 1");
  CFPLAN_THROW_UNLESS(options.directions_per_step >= 1, "LMC search: directions_per_step ",
                      options.directions_per_step, " must be >= 1");
  CFPLAN_THROW_UNLESS(options.max_distance > 0.0, "LMC search: max_distance ", options.max_distance,
                      " must be positive");
  // Without a contact there is nothing local to judge: a start in free space must not overlap B
  // anywhere.
  CFPLAN_THROW_UNLESS(IsValidConfiguration(pair, cf, X_BA, cf.empty()), "LMC search: the pose ",
                      PoseToText(X_BA), " is not a valid configuration of ",
                      cf.empty() ? std::string("free space (no contact, but A overlaps B)")
                                 : "CF '" + cf.ToString() + "'");
  const double max_distance =
      options.max_distance * (pair.moving().diagonal() + pair.fixed().diagonal());
  LmcSearchResult result;
  for (int walk = 0; walk < options.walks; ++walk) {
    ContactFormation current = cf;
    Eigen::Isometry3d X = X_BA;
    std::vector<Eigen::Isometry3d> path = {X_BA};
    for (int step = 0; step < options.max_steps; ++step) {
      const std::vector<Eigen::Vector3d> free = FreeTranslationDirections(pair, current, X);
      if (free.empty()) break;
      // A direction that meets nothing, or whose stop gains no PC (e.g. a degenerate touch),
      // is replaced by another one, a few times.
      bool moved = false;
      for (int attempt = 0; attempt < options.directions_per_step && !moved; ++attempt) {
        const Eigen::Vector3d v = RandomDirection(free, rng);
        const std::optional<GuardedStop> stop =
            GuardedTranslation(pair, current, X, v, max_distance);
        ++result.motions;
        if (!stop) continue;
        const ContactFormation reached = Identify(pair, stop->X_BA).cf;
        if (reached.size() <= current.size() || !Holds(reached, current) ||
            !IsValidConfiguration(pair, reached, stop->X_BA, false)) {
          Logger().debug("LMC walk {}: stop at '{}' after {:.4g} not kept", walk,
                         reached.ToString(), stop->distance);
          continue;
        }
        ++result.kept;
        current = reached;
        X = stop->X_BA;
        path.push_back(X);
        moved = true;
      }
      if (!moved) break;
    }
    if (current.empty() || current == cf) continue;
    const bool known = std::any_of(result.cfs.begin(), result.cfs.end(),
                                   [&](const GoalCf& g) { return g.cf == current; });
    if (!known) {
      result.cfs.push_back(GoalCf{current, X});
      result.paths.push_back(std::move(path));
    }
  }
  return result;
}

}  // namespace cfplan
