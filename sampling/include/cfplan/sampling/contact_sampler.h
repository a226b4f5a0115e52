#pragma once
/// @file
/// The contact sampler of Ji & Xiao (2000), Section 3: random configurations of A that satisfy a
/// contact formation (CF) exactly and cause no local penetration, drawn from a seed configuration.
///
/// Methods (chosen automatically from the CF):
/// - one PC: Direct Calculation (`RandomSample1PC`: `Trans1PC` then `Rotate1PC`), paper §3.1;
/// - two PCs: `RandomSample2PC` (`Trans2PC` along CL or a random direction of CP1, then
///   `Rotate1Dof` about the axes X, Y, Z of the paper's Table 1), paper §3.2, with the Hybrid
///   Method (resampling or convergent iteration) where the paper uses it;
/// - three or more PCs, or a two-PC CF whose geometry the paper's table does not cover:
///   projection onto the CF's constraint manifold (Gauss-Newton) from a random perturbation of the
///   previous sample (beyond the paper); also the fallback for the second half of a sample's try
///   budget when the paper's method found no valid candidate in the first half.
/// Every candidate is finally checked with contact identification (`CheckConfiguration`); only
/// valid configurations are returned. Each draw starts from the previous valid sample (paper §3,
/// last paragraph), so disconnected regions of a CF are reached evenly.

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "cfplan/core/contact.h"
#include "cfplan/core/contact_pair.h"
#include "cfplan/core/random.h"

namespace cfplan {

/// How the variables that the paper samples with the Hybrid Method are handled.
enum class SampleStrategy {
  /// Direct Calculation wherever cfplan can compute the valid range — every variable of the
  /// paper's Direct rows, and also the X rotation (whose range cfplan computes from all contact
  /// events, not only PC2's); the combined rotation–translation about Y, whose range cannot be
  /// computed directly, uses resampling. The default.
  kDirect,
  /// Hybrid Method with resampling: a value satisfying one PC is drawn again until the
  /// configuration is valid (paper §3, Step 2).
  kResample,
  /// Hybrid Method with convergent iteration: an invalid value θ is replaced by kθ until the
  /// configuration is valid (paper §3, Step 2).
  kConverge,
};

/// Which sampling method to use.
enum class SampleMethod {
  /// The paper's method for one- and two-PC CFs, projection otherwise. The default.
  kAuto,
  /// Projection onto the constraint manifold for every CF (beyond the paper).
  kProjection,
};

/// The measure the paper's single-PC jump (trans_1PC) draws translations from.
enum class SampleMeasure {
  /// The paper's: a uniform point of A's element meets a uniform point of B's element, so a
  /// translation is drawn in proportion to the overlap of the two elements there (f-f: the
  /// area, e-f and f-e: the length). Configurations where the overlap is small (a face
  /// overhanging a rim, a peg at the edge of a hole) are rarely drawn. The default.
  kContactPoint,
  /// Uniform over the translations that keep the PC: a point uniform in the base face's
  /// bounding box widened by the other element's radius, the other element's centre moved onto
  /// it, and a translation whose elements do not meet drawn again. Differs from kContactPoint
  /// for f-f, e-f and f-e only (v-f, f-v and e-e-c are uniform either way).
  kConfiguration,
};

/// "contact-point", "configuration".
const char* SampleMeasureName(SampleMeasure measure);
/// Parses "contact-point" or "configuration". @throws InputError naming the text.
SampleMeasure ParseSampleMeasure(const std::string& text);

/// "direct", "resample", "converge".
const char* SampleStrategyName(SampleStrategy strategy);
/// Parses "direct", "resample" or "converge". @throws InputError naming the text.
SampleStrategy ParseSampleStrategy(const std::string& text);

/// What to sample.
struct SampleOptions {
  /// The CF to sample; at least one PC.
  ContactFormation cf;
  /// Seed configuration: pose of A in B; must be a valid configuration of `cf`.
  Eigen::Isometry3d seed_X_BA = Eigen::Isometry3d::Identity();
  /// Number of samples wanted, >= 0.
  int count = 1;
  /// Handling of the Hybrid-Method variables.
  SampleStrategy strategy = SampleStrategy::kDirect;
  /// Method (paper or projection).
  SampleMethod method = SampleMethod::kAuto;
  /// Measure of the single-PC jump (paper's method).
  SampleMeasure measure = SampleMeasure::kContactPoint;
  /// Convergent-iteration factor, 0 < k < 1 (paper: θ ← kθ).
  double k = 0.5;
  /// Candidates tried per sample before giving up (status kBudgetExhausted), >= 1.
  int max_tries_per_sample = 1000;
  /// Maximum resamplings / convergent iterations inside one hybrid step, >= 1.
  int max_hybrid_iterations = 200;
  /// Also require global validity: A and B overlap nowhere (for non-convex parts).
  bool globally_valid = false;
  /// Check with identification and the local penetration test also the candidates that Direct
  /// Calculation makes valid by construction (motions bounded by computed contact events, from a
  /// valid configuration). True by default: on the peg-in-hole models the event search misses
  /// events where A's faces turn and slide past the hole's rims and concave corners, and about a
  /// third of the unchecked samples of the Factory 8 mm peg on its hole wall penetrate (see
  /// sampling/README.md). False returns them unchecked, as in the paper ("all sampled
  /// configurations are valid ones"); every other candidate (hybrid steps, trans_1PC jumps whose
  /// straight path meets an event, projection) is always checked. Ignored (always checked) when
  /// globally_valid is set.
  bool verify_direct = true;
  /// Samples per chain, >= 0. 0 (the default): one chain, each sample drawn from the last, with
  /// `rng` itself. Otherwise, when `count` exceeds it, the samples come in independent chains of
  /// this many (the last one shorter), each starting from `seed_X_BA` with its own generator,
  /// seeded by SplitMix64 from one draw of `rng` and the chain's index; they are returned in
  /// chain order. The samples then depend on the seed and on `chain_length`, never on `threads`.
  int chain_length = 0;
  /// Threads drawing chains at once, >= 0; 0: every core. With one chain, one thread draws.
  int threads = 1;
};
using SampleRequest [[deprecated("use SampleOptions")]] = SampleOptions;

/// Outcome of a sampling request.
enum class SampleStatus {
  kOk,               ///< `count` valid samples were drawn.
  kSeedInvalid,      ///< the seed pose is not a valid configuration of the CF.
  kBudgetExhausted,  ///< some sample found no valid candidate within the try budget.
};

/// "ok", "seed-invalid", "budget-exhausted".
const char* SampleStatusName(SampleStatus status);

/// Counters over one request.
struct SampleStats {
  /// Candidate configurations generated (each is checked by identification).
  std::int64_t tries = 0;
  /// Candidates rejected by the final validity check.
  std::int64_t rejections = 0;
  /// Convergent iterations (θ ← kθ) in total, and the most needed by one hybrid step.
  std::int64_t convergent_iterations_total = 0;
  int convergent_iterations_max = 0;
  /// Resamplings in total, and the most needed by one hybrid step.
  std::int64_t resamplings_total = 0;
  int resamplings_max = 0;
  /// Samples drawn with the paper's method and with projection.
  std::int64_t paper_samples = 0;
  std::int64_t projection_samples = 0;
};

/// Adds the counters of `part` to `*total` (sums, and maxima for the `_max` fields).
void AccumulateStats(const SampleStats& part, SampleStats* total);

/// The samples and how they were obtained.
struct SampleResult {
  /// The valid samples, poses of A in B, in draw order.
  std::vector<Eigen::Isometry3d> samples;
  SampleStatus status = SampleStatus::kOk;
  /// Human-readable explanation when status != kOk (names the CF and the reason).
  std::string message;
  SampleStats stats;
};

/// Draws `request.count` valid configurations of `request.cf` from `request.seed_X_BA`, in
/// chains of `request.chain_length` on `request.threads` threads.
/// @param pair the parts A (moving) and B (fixed).
/// @param request what to sample; see SampleOptions.
/// @param rng the only source of randomness; the same seed gives the same samples.
/// @throws InputError when the request is malformed (empty CF, element index out of range,
///         count < 0, k outside (0, 1), budget < 1, chain length or threads < 0, seed pose not
///         rigid).
/// @returns the samples; "seed invalid" and "budget exhausted" are statuses, not exceptions.
SampleResult SampleContacts(const ContactPair& pair, const SampleOptions& request,
                            RandomGenerator& rng);

}  // namespace cfplan
