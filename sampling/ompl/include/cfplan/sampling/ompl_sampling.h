#pragma once
/// @file
/// OMPL integration of the contact sampler, with OMPL headers kept out of this header: a
/// `ompl::base::ValidStateSampler` over `ompl::base::SE3StateSpace` drawing contact samples of one
/// CF, so that any OMPL planner can use them. Library `cfplan::sampling_ompl`, the package's
/// optional component `sampling_ompl` (`find_package(cfplan COMPONENTS sampling_ompl)`): only
/// its users need OMPL.

#include <cstdint>
#include <memory>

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
    const ompl::base::SpaceInformation* si, const ContactPair& pair, const SampleOptions& request,
    std::uint64_t seed);

}  // namespace cfplan
