#pragma once
// Output of `cfplan sample` (and the VRML of `cfplan plan`): the JSON document, written as the
// samples arrive, and the VRML 2.0 scene (paper §4).

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "cfplan/core/atomic_file.h"
#include "cfplan/core/contact_pair.h"
#include "cfplan/sampling/contact_sampler.h"

namespace cfplan::app {

/// Streams the JSON document of `cfplan sample` to a file: `{"cf", "count", "global", "k",
/// "message", "method", "samples": [[x,y,z,qw,qx,qy,qz], ...], "seed", "seed_pose", "stats",
/// "status", "strategy"}` — the bytes of nlohmann's dump(2) of that document, without ever
/// holding the samples (memory does not grow with the count). No timings, so the same seed gives
/// byte-identical output. Only a complete run is written, so `status` is "ok".
class SamplesJsonWriter {
 public:
  /// @param file where the document goes; @param request, @param seed what is sampled.
  SamplesJsonWriter(StagedFile& file, const SampleOptions& request, std::uint64_t seed,
                    nlohmann::json extra = nullptr);
  /// Appends samples, in draw order.
  void Add(const std::vector<Eigen::Isometry3d>& samples);
  /// Writes the rest of the document (the counters of the whole run).
  void Finish(const SampleStats& stats);

 private:
  nlohmann::json Document(const SampleStats& stats) const;

  StagedFile& file_;
  SampleOptions request_;
  std::uint64_t seed_;
  nlohmann::json extra_;  // further keys of the document (e.g. "snap")
  std::size_t written_ = 0;
};

/// Upper bound of the bytes SamplesJsonWriter writes per sample (for a disk-space check).
inline constexpr std::uint64_t kMaxSampleJsonBytes = 240;

/// Indices of the instances a VRML scene of `count` poses shows: at most `max_instances`, evenly
/// spaced over [0, count), first and last included; sorted.
std::vector<std::size_t> VrmlInstanceIndices(std::size_t count, int max_instances);

/// A VRML 2.0 scene: B once, and A at each pose of `instances` (chosen by VrmlInstanceIndices
/// out of `total` poses, a number the header comment states).
std::string SamplesVrml(const ContactPair& pair, const std::vector<Eigen::Isometry3d>& instances,
                        std::size_t total);

}  // namespace cfplan::app
