#include "cfplan/sampling/seed_search.h"

#include <cmath>
#include <vector>

#include "cfplan/core/contact_constraints.h"
#include "cfplan/core/error.h"
#include "cfplan/core/logging.h"
#include "cfplan/core/projection.h"
#include "cfplan/core/validity.h"
#include "cfplan/sampling/contact_sampler.h"

namespace cfplan {
namespace {

// A unit vector with a uniformly random direction.
Eigen::Vector3d RandomUnit(RandomGenerator& rng) {
  Eigen::Vector3d v;
  do {
    v = Eigen::Vector3d(rng.Normal(), rng.Normal(), rng.Normal());
  } while (v.squaredNorm() < 1e-12);
  return v.normalized();
}

// X moved by a random twist: translation of `length` and rotation of `angle` about A's centre.
Eigen::Isometry3d Perturbed(const ContactPair& pair, const Eigen::Isometry3d& X, double length,
                            double angle, RandomGenerator& rng) {
  const Eigen::Vector3d centre = X * pair.moving().bounding_box().center();
  const Eigen::Matrix3d R = Eigen::AngleAxisd(angle, RandomUnit(rng)).toRotationMatrix();
  Eigen::Isometry3d Y = Eigen::Isometry3d::Identity();
  Y.linear() = R * X.linear();
  Y.translation() = centre + R * (X.translation() - centre) + length * RandomUnit(rng);
  return Y;
}

}  // namespace

namespace {

void CheckOptions(const SeedSearchOptions& options) {
  CFPLAN_THROW_UNLESS(options.parent_samples >= 0, "parent_samples ", options.parent_samples,
                      " must be >= 0");
  CFPLAN_THROW_UNLESS(options.tries_per_start >= 1, "tries_per_start ", options.tries_per_start,
                      " must be >= 1");
  CFPLAN_THROW_UNLESS(options.min_step > 0.0 && options.min_step <= options.max_step,
                      "seed-search steps must satisfy 0 < min_step <= max_step (got ",
                      options.min_step, ", ", options.max_step, ")");
}

}  // namespace

std::vector<Eigen::Isometry3d> SeedSearchStarts(const ContactPair& pair,
                                                const ContactFormation& parent,
                                                const Eigen::Isometry3d& parent_seed,
                                                RandomGenerator& rng,
                                                const SeedSearchOptions& options) {
  CheckOptions(options);
  CFPLAN_THROW_UNLESS(CheckConfiguration(pair, parent, parent_seed).valid,
                      "the parent seed does not satisfy the parent CF '", parent.ToString(), "'");
  std::vector<Eigen::Isometry3d> starts = {parent_seed};
  if (options.parent_samples > 0 && !parent.empty()) {
    SampleOptions request;
    request.cf = parent;
    request.seed_X_BA = parent_seed;
    request.count = options.parent_samples;
    const SampleResult samples = SampleContacts(pair, request, rng);
    starts.insert(starts.end(), samples.samples.begin(), samples.samples.end());
  }
  return starts;
}

SeedSearchResult FindSeedNear(const ContactPair& pair, const std::vector<Eigen::Isometry3d>& starts,
                              const ContactFormation& target, RandomGenerator& rng,
                              const SeedSearchOptions& options) {
  CheckOptions(options);
  for (const PrincipalContact& pc : target.pcs()) {
    CheckElementExists(pair.moving(), pc.a, "A");
    CheckElementExists(pair.fixed(), pc.b, "B");
  }
  const double diagonal = pair.moving().diagonal();
  const double log_min = std::log(options.min_step), log_max = std::log(options.max_step);
  SeedSearchResult result;
  for (const Eigen::Isometry3d& start : starts) {
    for (int i = 0; i < options.tries_per_start; ++i) {
      const double step = std::exp(rng.Uniform(log_min, log_max));
      const Eigen::Isometry3d X = Perturbed(pair, start, step * diagonal, step, rng);
      const std::optional<Eigen::Isometry3d> P = target.empty()
                                                     ? std::optional<Eigen::Isometry3d>(X)
                                                     : ProjectOntoContactFormation(pair, target, X);
      if (!P) continue;
      ++result.tries;
      if (IsValidConfiguration(pair, target, *P, options.globally_valid)) {
        result.seed = *P;
        return result;
      }
    }
  }
  Logger().debug("no seed for CF '{}' in {} tries", target.ToString(), result.tries);
  return result;
}

SeedSearchResult FindNeighbourSeed(const ContactPair& pair, const ContactFormation& parent,
                                   const Eigen::Isometry3d& parent_seed,
                                   const ContactFormation& target, RandomGenerator& rng,
                                   const SeedSearchOptions& options) {
  return FindSeedNear(pair, SeedSearchStarts(pair, parent, parent_seed, rng, options), target, rng,
                      options);
}

}  // namespace cfplan

namespace cfplan {

const char* ConstructionOutcomeName(ConstructionOutcome outcome) {
  switch (outcome) {
    case ConstructionOutcome::kRealised: return "realised";
    case ConstructionOutcome::kNotOneStep: return "not-one-step";
    case ConstructionOutcome::kNoMotion: return "no-motion";
    case ConstructionOutcome::kApart: return "apart";
    case ConstructionOutcome::kBlocked: return "blocked";
    case ConstructionOutcome::kRejected: return "rejected";
  }
  return "?";
}

}  // namespace cfplan
