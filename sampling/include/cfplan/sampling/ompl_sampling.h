#pragma once
/// @file
/// OMPL integration of the contact sampler, with OMPL headers kept out of this header:
/// - a `ompl::base::ValidStateSampler` over `ompl::base::SE3StateSpace` drawing contact samples
///   of one CF, so that any OMPL planner can use them;
/// - the comparison baseline of `cfplan bench sample`: OMPL's `ProjectedStateSpace` sampling the
///   same CF (constraint built from the CF's contact equations over R^7 = position + quaternion).

#include <cstdint>
#include <memory>

#include <Eigen/Geometry>

#include "cfplan/core/contact.h"
#include "cfplan/core/contact_pair.h"
#include "cfplan/sampling/contact_sampler.h"

namespace ompl::base {
class SpaceInformation;
class ValidStateSampler;
}  // namespace ompl::base

namespace cfplan {

/// A ValidStateSampler whose `sample` draws the next contact sample of `request.cf` (each from
/// the previous one, starting at `request.seed_X_BA`) and whose `sampleNear` starts from `near`
/// when that is a valid configuration of the CF.
/// @param si space information of an `ompl::base::SE3StateSpace` (positions in B's frame).
/// @param pair the parts; must outlive the sampler.
/// @param request CF, seed, strategy and budgets (its `count` is ignored).
/// @param seed seed of the sampler's RandomGenerator.
/// @throws InputError when the state space is not an SE3StateSpace or the request is malformed.
std::shared_ptr<ompl::base::ValidStateSampler> MakeContactValidStateSampler(
    const ompl::base::SpaceInformation* si, const ContactPair& pair, const SampleRequest& request,
    std::uint64_t seed);

/// Counters of a run of OMPL's ProjectedStateSpace sampler on a CF.
struct OmplProjectedSampling {
  /// Ambient samples drawn and projected by OMPL.
  std::int64_t samples = 0;
  /// Samples whose projection satisfies the constraint within its tolerance.
  std::int64_t projected = 0;
  /// Samples that contact identification accepts as valid configurations of the CF.
  std::int64_t valid = 0;
  /// CPU time of sampling and projection (identification excluded) [s].
  double seconds = 0.0;
  /// Co-dimension of the constraint given to OMPL.
  int codimension = 0;
};

/// Samples `cf` with OMPL's ProjectedStateSpace (uniform ambient samples in a box around B and
/// the quaternion cube [-1, 1]^4, projected by OMPL's Newton iteration onto the constraint made
/// of the CF's independent contact equations at the seed and |q|^2 = 1), for `count` samples.
/// OMPL's global RNG is seeded with `seed` on first use in the process.
OmplProjectedSampling SampleWithOmplProjectedStateSpace(const ContactPair& pair,
                                                        const ContactFormation& cf,
                                                        const Eigen::Isometry3d& seed_X_BA,
                                                        int count, std::uint64_t seed);

}  // namespace cfplan
