#include "cfplan/sampling/contact_sampler.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <memory>

#include <spdlog/spdlog.h>

#include "cfplan/core/error.h"
#include "cfplan/core/parallel_for.h"
#include "cfplan/core/pose.h"
#include "cfplan/core/validity.h"
#include "paper_sampler.h"

namespace cfplan {

const char* SampleMeasureName(SampleMeasure measure) {
  switch (measure) {
    case SampleMeasure::kContactPoint: return "contact-point";
    case SampleMeasure::kConfiguration: return "configuration";
  }
  return "?";
}

SampleMeasure ParseSampleMeasure(const std::string& text) {
  if (text == "contact-point") return SampleMeasure::kContactPoint;
  if (text == "configuration") return SampleMeasure::kConfiguration;
  throw InputError(internal::StrCat("unknown sampling measure '", text,
                                    "' (use contact-point or configuration)"));
}

const char* SampleStrategyName(SampleStrategy strategy) {
  switch (strategy) {
    case SampleStrategy::kDirect: return "direct";
    case SampleStrategy::kResample: return "resample";
    case SampleStrategy::kConverge: return "converge";
  }
  return "?";
}

SampleStrategy ParseSampleStrategy(const std::string& text) {
  if (text == "direct") return SampleStrategy::kDirect;
  if (text == "resample") return SampleStrategy::kResample;
  if (text == "converge") return SampleStrategy::kConverge;
  throw InputError(internal::StrCat("unknown sampling strategy '", text,
                                    "' (use direct, resample or converge)"));
}

const char* SampleStatusName(SampleStatus status) {
  switch (status) {
    case SampleStatus::kOk: return "ok";
    case SampleStatus::kSeedInvalid: return "seed-invalid";
    case SampleStatus::kBudgetExhausted: return "budget-exhausted";
  }
  return "?";
}

void AccumulateStats(const SampleStats& part, SampleStats* total) {
  total->tries += part.tries;
  total->rejections += part.rejections;
  total->convergent_iterations_total += part.convergent_iterations_total;
  total->convergent_iterations_max =
      std::max(total->convergent_iterations_max, part.convergent_iterations_max);
  total->resamplings_total += part.resamplings_total;
  total->resamplings_max = std::max(total->resamplings_max, part.resamplings_max);
  total->paper_samples += part.paper_samples;
  total->projection_samples += part.projection_samples;
}

namespace {

void ValidateRequest(const ContactPair& pair, const SampleOptions& request) {
  CFPLAN_THROW_UNLESS(!request.cf.empty(), "sampling needs a non-empty CF");
  // Re-parse checks every element index against the two parts.
  (void)ContactFormation::Parse(request.cf.ToString(), &pair.moving(), &pair.fixed());
  CFPLAN_THROW_UNLESS(request.count >= 0, "sample count ", request.count, " must be >= 0");
  CFPLAN_THROW_UNLESS(request.k > 0.0 && request.k < 1.0,
                      "convergent-iteration factor k = ", request.k, " must be in (0, 1)");
  CFPLAN_THROW_UNLESS(request.max_tries_per_sample >= 1, "try budget ",
                      request.max_tries_per_sample, " must be >= 1");
  CFPLAN_THROW_UNLESS(request.max_hybrid_iterations >= 1, "hybrid iteration budget ",
                      request.max_hybrid_iterations, " must be >= 1");
  CFPLAN_THROW_UNLESS(request.chain_length >= 0, "chain length ", request.chain_length,
                      " must be >= 0");
  CFPLAN_THROW_UNLESS(request.threads >= 0, "thread count ", request.threads, " must be >= 0");
  CFPLAN_THROW_UNLESS(IsRigidTransform(request.seed_X_BA), "seed pose is not a rigid transform");
}

// One chain: `count` samples, each drawn from the last, from `request.seed_X_BA`, with the
// chain's generator and counters in `state` (StartChain). `first` is the index of the chain's
// first sample in the request, for the message of an exhausted budget.
struct ChainResult {
  std::vector<Eigen::Isometry3d> samples;
  SampleStats stats;
  bool exhausted = false;
  std::string message;
};

ChainResult SampleChain(sampling_internal::SamplerState& state, int first, int count) {
  const SampleOptions& request = state.request;
  const ContactFormation& cf = request.cf;
  // PC1 is the PC with fewer dofs (paper §3.2); ties keep the canonical order.
  PrincipalContact pc1, pc2;
  if (cf.size() == 2) {
    pc1 = cf[0];
    pc2 = cf[1];
    if (pc2.dof() < pc1.dof()) std::swap(pc1, pc2);
  }
  const bool use_projection = request.method == SampleMethod::kProjection || cf.size() > 2;
  ChainResult chain;
  Eigen::Isometry3d previous = request.seed_X_BA;
  chain.samples.reserve(count);
  for (int i = 0; i < count; ++i) {
    bool found = false;
    for (int attempt = 0; attempt < request.max_tries_per_sample && !found; ++attempt) {
      ++state.stats.tries;
      std::optional<sampling_internal::Candidate> candidate;
      // After half the budget without a valid paper sample, fall back to projection.
      const bool project = use_projection || 2 * attempt >= request.max_tries_per_sample;
      if (project) {
        candidate = sampling_internal::ProjectionSample(state, previous, cf);
      } else if (cf.size() == 1) {
        candidate = sampling_internal::RandomSample1PC(state, previous, cf[0]);
      } else {
        candidate = sampling_internal::RandomSample2PC(state, previous, pc1, pc2);
      }
      const bool trusted =
          candidate &&
          (candidate->validated ||
           (candidate->by_construction && !request.verify_direct && !request.globally_valid));
      if (!candidate || (!trusted && !state.IsValid(candidate->X_BA))) {
        ++state.stats.rejections;
        state.last_rejected = true;
        continue;
      }
      state.last_rejected = false;
      previous = candidate->X_BA;
      chain.samples.push_back(previous);
      if (project) {
        ++state.stats.projection_samples;
      } else {
        ++state.stats.paper_samples;
      }
      found = true;
    }
    if (!found) {
      chain.exhausted = true;
      chain.message = internal::StrCat("no valid sample of CF '", cf.ToString(), "' within ",
                                       request.max_tries_per_sample, " tries (sample ",
                                       first + i + 1, " of ", request.count, ")");
      break;
    }
  }
  chain.stats = state.stats;
  return chain;
}

// The chains of a request with chain_length > 0 and more samples than one chain holds, on
// request.threads threads (one SamplerState each, its tables and event contexts kept across
// the chains it draws). The result is the chains in order, up to the first exhausted one.
void SampleChains(const ContactPair& pair, const SampleOptions& request, RandomGenerator& rng,
                  SampleResult* result) {
  const int length = request.chain_length;
  const int chains = (request.count + length - 1) / length;
  const std::uint64_t base = rng();
  const int threads = std::min(ThreadCount(request.threads), chains);
  std::vector<std::unique_ptr<sampling_internal::SamplerState>> states(threads);
  std::vector<ChainResult> results(chains);
  std::atomic<int> first_exhausted{chains};
  ParallelFor(chains, threads, [&](int c, int worker) {
    if (c > first_exhausted.load()) return;  // not part of the result
    if (!states[worker])
      states[worker] = std::make_unique<sampling_internal::SamplerState>(pair, request);
    sampling_internal::SamplerState& state = *states[worker];
    state.StartChain(RandomGenerator(SplitMix64(base ^ static_cast<std::uint64_t>(c))));
    const int first = c * length;
    results[c] = SampleChain(state, first, std::min(length, request.count - first));
    if (results[c].exhausted) {
      int known = first_exhausted.load();
      while (c < known && !first_exhausted.compare_exchange_weak(known, c)) {
      }
    }
  });
  result->samples.reserve(request.count);
  for (const ChainResult& chain : results) {
    result->samples.insert(result->samples.end(), chain.samples.begin(), chain.samples.end());
    AccumulateStats(chain.stats, &result->stats);
    if (chain.exhausted) {
      result->status = SampleStatus::kBudgetExhausted;
      result->message = chain.message;
      return;
    }
  }
}

}  // namespace

SampleResult SampleContacts(const ContactPair& pair, const SampleOptions& request,
                            RandomGenerator& rng) {
  ValidateRequest(pair, request);
  SampleResult result;
  const ContactFormation& cf = request.cf;
  const ValidityReport seed_report =
      CheckConfiguration(pair, cf, request.seed_X_BA, request.globally_valid);
  if (!seed_report.valid) {
    result.status = SampleStatus::kSeedInvalid;
    result.message = internal::StrCat(
        "seed pose does not satisfy CF '", cf.ToString(), "': identified CF '",
        seed_report.identified.cf.ToString(), "'",
        seed_report.locally_valid ? "" : ", local penetration",
        request.globally_valid && !seed_report.globally_valid ? ", global overlap" : "");
    return result;
  }
  spdlog::debug("sampling {} samples of CF {} (strategy {}, chains of {}, {} threads)",
                request.count, cf.ToString(), SampleStrategyName(request.strategy),
                request.chain_length, request.threads);
  if (request.chain_length > 0 && request.count > request.chain_length) {
    SampleChains(pair, request, rng, &result);
    return result;
  }
  // One chain, drawn with `rng` itself.
  sampling_internal::SamplerState state(pair, request);
  state.StartChain(rng);
  ChainResult chain = SampleChain(state, 0, request.count);
  rng = state.rng;
  result.samples = std::move(chain.samples);
  result.stats = chain.stats;
  if (chain.exhausted) {
    result.status = SampleStatus::kBudgetExhausted;
    result.message = std::move(chain.message);
  }
  return result;
}

}  // namespace cfplan
