#pragma once
// Output of `cfplan sample`: the JSON document and the VRML 2.0 scene (paper §4).

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "cfplan/core/contact_pair.h"
#include "cfplan/sampling/contact_sampler.h"

namespace cfplan::app {

/// `{"cf", "seed", "seed_pose", "strategy", "k", "global", "count", "status", "message",
/// "samples": [[x,y,z,qw,qx,qy,qz], ...], "stats": {...}}`; no timings, so the same seed gives
/// byte-identical output.
nlohmann::json SamplesJson(const SampleRequest& request, std::uint64_t seed,
                           const SampleResult& result);

/// A VRML 2.0 scene: B once, and A at up to `max_instances` of the samples (evenly spaced over
/// the list, first and last included).
std::string SamplesVrml(const ContactPair& pair, const std::vector<Eigen::Isometry3d>& samples,
                        int max_instances);

}  // namespace cfplan::app
