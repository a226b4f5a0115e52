// Google Benchmark for the core: BM_Import/<model> for every model under data/models,
// BM_Identify/<scenario>/<pose> over the pose sets of the bundled scenarios (cube/L and peg/hole
// pairs), and BM_TransformVertices/<scenario> as the in-process baseline for ratios.

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "bench_support.h"
#include "cfplan/core/error.h"
#include "cfplan/core/identification.h"
#include "cfplan/core/mesh_import.h"
#include "cfplan/core/scenario.h"

namespace {

namespace fs = std::filesystem;

// Scenarios whose pose sets are measured.
const char* const kScenarios[] = {"cube_on_l.yaml", "agh_4gon.yaml", "factory_8mm.yaml"};

void RegisterImportBenchmarks() {
  for (const std::string& model : cfplan::app::ModelFiles(CFPLAN_DATA_DIR)) {
    const std::string name = "BM_Import/" + fs::relative(model, CFPLAN_DATA_DIR).string();
    benchmark::RegisterBenchmark(name.c_str(), [model](benchmark::State& state) {
      for (auto _ : state) {
        try {
          benchmark::DoNotOptimize(cfplan::LoadPolyhedron(model));
        } catch (const cfplan::InputError& e) {
          state.SkipWithError(e.what());
          break;
        }
      }
    })->Unit(benchmark::kMillisecond);
  }
}

void RegisterIdentifyBenchmarks(std::vector<std::shared_ptr<cfplan::ContactPair>>* pairs) {
  for (const char* file : kScenarios) {
    const std::string path = (fs::path(CFPLAN_DATA_DIR) / "scenarios" / file).string();
    try {
      const cfplan::Scenario scenario = cfplan::LoadScenario(path);
      auto pair = std::make_shared<cfplan::ContactPair>(cfplan::ScenarioContactPair(scenario));
      pairs->push_back(pair);
      const std::vector<cfplan::app::LabelledPose> poses =
          cfplan::app::IdentifyPoseSet(*pair, scenario);
      for (const cfplan::app::LabelledPose& pose : poses) {
        std::string label = pose.label;
        for (char& c : label) c = c == ' ' ? '_' : c;
        const std::string name = "BM_Identify/" + scenario.name + "/" + label;
        const Eigen::Isometry3d X_BA = pose.X_BA;
        benchmark::RegisterBenchmark(name.c_str(), [pair, X_BA](benchmark::State& state) {
          for (auto _ : state) benchmark::DoNotOptimize(cfplan::Identify(*pair, X_BA));
        })->Unit(benchmark::kMicrosecond);
      }
      const std::string baseline = "BM_TransformVertices/" + scenario.name;
      const Eigen::Isometry3d X_BA =
          poses.empty() ? Eigen::Isometry3d::Identity() : poses.front().X_BA;
      benchmark::RegisterBenchmark(baseline.c_str(), [pair, X_BA](benchmark::State& state) {
        for (auto _ : state) {
          benchmark::DoNotOptimize(cfplan::app::TransformVerticesBaseline(pair->moving(), X_BA));
        }
      })->Unit(benchmark::kMicrosecond);
    } catch (const cfplan::InputError& e) {
      std::fprintf(stderr, "core_bench: skipping %s: %s\n", path.c_str(), e.what());
    }
  }
}

// Identification on generated parts of ~100 to ~10k faces resting on a vertex on a slab, and
// lifted clear of it (the scale rows of `cfplan bench core`). The parts are built lazily, on the
// first run of a benchmark, so that filtering them out costs nothing.
void RegisterScaleBenchmarks() {
  for (const cfplan::app::GeneratedMesh& mesh : cfplan::app::ScaleMeshes()) {
    auto part = std::make_shared<std::unique_ptr<cfplan::app::PartOnSlab>>();
    auto get = [part, mesh]() -> const cfplan::app::PartOnSlab& {
      if (!*part) {
        *part = std::make_unique<cfplan::app::PartOnSlab>(cfplan::app::MakePartOnSlab(mesh));
      }
      return **part;
    };
    std::string name = mesh.name;
    for (char& c : name) c = c == ' ' ? '_' : c;
    using Pose = Eigen::Isometry3d cfplan::app::PartOnSlab::*;
    for (const auto& [label, pose] :
         {std::pair<const char*, Pose>{"on_vertex", &cfplan::app::PartOnSlab::on_vertex_X_BA},
          {"free", &cfplan::app::PartOnSlab::free_X_BA}}) {
      benchmark::RegisterBenchmark(("BM_IdentifyScale/" + name + "/" + label).c_str(),
                                   [get, pose = pose](benchmark::State& state) {
                                     const cfplan::app::PartOnSlab& p = get();
                                     for (auto _ : state)
                                       benchmark::DoNotOptimize(cfplan::Identify(p.pair, p.*pose));
                                   })
          ->Unit(benchmark::kMicrosecond);
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  std::vector<std::shared_ptr<cfplan::ContactPair>> pairs;
  RegisterImportBenchmarks();
  RegisterIdentifyBenchmarks(&pairs);
  RegisterScaleBenchmarks();
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
