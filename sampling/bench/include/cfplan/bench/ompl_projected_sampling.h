#pragma once
/// @file
/// The comparison baseline of `cfplan bench sample` and the sampling Google Benchmark: OMPL's
/// `ProjectedStateSpace` sampling a CF (constraint built from the CF's contact equations over
/// R^7 = position + quaternion). Library cfplan_bench_support, not installed; OMPL headers stay
/// out of this header.

#include <cstdint>

#include <Eigen/Geometry>

#include "cfplan/core/contact.h"
#include "cfplan/core/contact_pair.h"

namespace cfplan {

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
