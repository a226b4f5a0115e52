// Google Benchmark of the contact sampler on the paper's Table 2 examples (Ji & Xiao 2000), and of
// OMPL's ProjectedStateSpace sampling the same CFs. items_per_second = valid samples per second.

#include <benchmark/benchmark.h>

#include "cfplan/bench/ompl_projected_sampling.h"
#include "cfplan/bench/paper_examples.h"
#include "cfplan/sampling/contact_sampler.h"

namespace {

const std::vector<cfplan::PaperExample>& Examples() {
  static const std::vector<cfplan::PaperExample> examples =
      cfplan::PaperTable2Examples(CFPLAN_DATA_DIR);
  return examples;
}

// Draws 100 samples per iteration, each draw continuing from the previous sample.
void BM_Sample(benchmark::State& state, int index, cfplan::SampleStrategy strategy) {
  const cfplan::PaperExample& e = Examples()[index];
  cfplan::SampleOptions request;
  request.cf = e.cf;
  request.seed_X_BA = e.seed_X_BA;
  request.count = 100;
  request.strategy = strategy;
  cfplan::RandomGenerator rng(1);
  std::int64_t samples = 0;
  for (auto _ : state) {
    const cfplan::SampleResult result = cfplan::SampleContacts(*e.pair, request, rng);
    if (!result.samples.empty()) request.seed_X_BA = result.samples.back();
    samples += static_cast<std::int64_t>(result.samples.size());
    benchmark::DoNotOptimize(result.samples.data());
  }
  state.SetItemsProcessed(samples);
  state.counters["paper_s_per_1000"] = strategy == cfplan::SampleStrategy::kResample
                                           ? e.paper_seconds_resample
                                           : e.paper_seconds_converge;
}

// OMPL ProjectedStateSpace: 100 ambient samples projected per iteration; items = valid ones.
void BM_OmplProjected(benchmark::State& state, int index) {
  const cfplan::PaperExample& e = Examples()[index];
  std::int64_t valid = 0, samples = 0;
  for (auto _ : state) {
    const cfplan::OmplProjectedSampling o =
        cfplan::SampleWithOmplProjectedStateSpace(*e.pair, e.cf, e.seed_X_BA, 100, 1);
    valid += o.valid;
    samples += o.samples;
  }
  state.SetItemsProcessed(valid);
  state.counters["valid_fraction"] = samples > 0 ? static_cast<double>(valid) / samples : 0.0;
}

const bool registered = [] {
  for (int i = 0; i < static_cast<int>(Examples().size()); ++i) {
    const cfplan::PaperExample& e = Examples()[i];
    const std::vector<cfplan::SampleStrategy> strategies =
        e.hybrid ? std::vector<cfplan::SampleStrategy>{cfplan::SampleStrategy::kConverge,
                                                       cfplan::SampleStrategy::kResample}
                 : std::vector<cfplan::SampleStrategy>{cfplan::SampleStrategy::kDirect};
    for (cfplan::SampleStrategy s : strategies) {
      benchmark::RegisterBenchmark(
          ("BM_Sample/" + e.name + "/" + cfplan::SampleStrategyName(s)).c_str(), BM_Sample, i, s)
          ->Unit(benchmark::kMillisecond);
    }
    benchmark::RegisterBenchmark(("BM_OmplProjected/" + e.name).c_str(), BM_OmplProjected, i)
        ->Unit(benchmark::kMillisecond);
  }
  return true;
}();

}  // namespace

BENCHMARK_MAIN();
