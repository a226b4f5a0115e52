// `cfplan bench sample [--json]`: the paper's Table 2 (Ji & Xiao 2000) re-measured — seconds per
// 1000 samples for each example, beside the paper's figure — with the convergent-iteration and
// resampling counts, the fraction of samples that identification accepts, and OMPL's
// ProjectedStateSpace sampling the same CF in the same run. With --scale: v-f and f-f sampling
// on generated parts of about 100, 1k and 10k faces on a slab, against the smallest of each
// family. With -j N: each row's wall time on one thread and on N (chains of 64 samples), the
// speed-up, and whether both gave the same samples.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <ctime>
#include <limits>
#include <map>
#include <sstream>

#include "bench_support.h"
#include "cfplan/bench/ompl_projected_sampling.h"
#include "cfplan/bench/paper_examples.h"
#include "cfplan/core/error.h"
#include "cfplan/core/validity.h"
#include "cfplan/sampling/contact_sampler.h"
#include "cli_common.h"
#include "command_registry.h"
#include "progress_bar.h"

#ifndef CFPLAN_DATA_DIR
#define CFPLAN_DATA_DIR "data"
#endif

namespace cfplan::app {
namespace {

// CPU time of this process [s]: the machine may be shared, and the rows are single-threaded.
double CpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

std::string Fixed(double value, int digits) {
  if (!std::isfinite(value)) return "inf";
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.*f", digits, value);
  return buffer;
}

nlohmann::json Number(double value) {
  return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr);
}

// A digest of the samples' poses (FNV-1a over their bytes, as 16 hex digits): two runs, builds
// or versions drew the same samples exactly when their digests are equal.
std::string SamplesDigest(const std::vector<Eigen::Isometry3d>& samples) {
  std::uint64_t h = 14695981039346656037ull;
  for (const Eigen::Isometry3d& X : samples) {
    const auto* bytes = reinterpret_cast<const unsigned char*>(X.matrix().data());
    for (std::size_t i = 0; i < sizeof(double) * 16; ++i) {
      h = (h ^ bytes[i]) * 1099511628211ull;
    }
  }
  char text[17];
  std::snprintf(text, sizeof(text), "%016llx", static_cast<unsigned long long>(h));
  return text;
}

// A row of Table 2: an example and a strategy (both hybrid strategies for the hybrid examples).
struct Row {
  const PaperExample* example;
  SampleStrategy strategy;
};

std::vector<Row> Table2Rows(const std::vector<PaperExample>& examples) {
  std::vector<Row> rows;
  for (const PaperExample& e : examples) {
    if (e.hybrid) {
      rows.push_back({&e, SampleStrategy::kConverge});
      rows.push_back({&e, SampleStrategy::kResample});
    } else {
      rows.push_back({&e, SampleStrategy::kDirect});
    }
  }
  return rows;
}

class BenchSampleCommand final : public Command {
 public:
  void Configure(CLI::App& app) override {
    app.add_option("--data", data_dir_, "Data folder holding models/paper")->capture_default_str();
    AddIntegerOption(app, "--count", &count_, "cfplan samples per row", 1);
    AddIntegerOption(app, "--ompl-count", &ompl_count_, "OMPL ProjectedStateSpace samples per row",
                     0);
    app.add_flag("--scale", scale_,
                 "Instead of Table 2: v-f and f-f sampling on generated parts of ~100, 1k and 10k "
                 "faces on a slab (--count samples per row)");
    app.add_flag("--unchecked", unchecked_,
                 "Return the samples valid by construction unchecked, as in the paper "
                 "(valid_fraction is always measured, outside the timed part)");
    AddIntegerOption(app, "-j,--threads", &threads_,
                     "Instead of Table 2: each row's wall time on 1 and on N threads (chains of "
                     "64 samples) and the speed-up",
                     2, 4096);
    app.add_option("--row", row_names_,
                   "Only the Table 2 rows of these CFs, as the table names them (e.g. "
                   "--row '{f-f}' --row '{v-f, e-f}'); every row by default");
    AddOutputOptions(app, &output_);
  }

  int Run(const CommonOptions& common) override {
    if (scale_) return RunScale(common);
    const std::vector<PaperExample> examples = PaperTable2Examples(data_dir_);
    const std::vector<Row> rows = SelectedRows(Table2Rows(examples));
    if (threads_ > 0) return RunThreads(common, rows);
    nlohmann::json table = nlohmann::json::array();
    std::ostringstream text;
    text << "cfplan bench sample: " << count_ << " samples per row (CPU time, one core"
         << (unchecked_ ? ", samples valid by construction unchecked"
                        : ", every sample checked inside the sampler")
         << "), OMPL ProjectedStateSpace " << ompl_count_ << " samples per row\n";
    text << "CF            strategy  s/1000   paper s/1000  x paper  valid  conv max  resample max"
            "  OMPL samples/s  OMPL valid  OMPL valid/s  cfplan valid/s  x OMPL\n";
    ProgressBar progress("bench sample", static_cast<int>(rows.size()), common.quiet);
    std::map<const PaperExample*, OmplProjectedSampling> ompl_cache;
    for (const Row& row : rows) {
      const PaperExample& e = *row.example;
      const SampleOptions request = RowRequest(row);
      RandomGenerator rng(common.seed);
      const double start = CpuSeconds();
      const SampleResult result = SampleContacts(*e.pair, request, rng);
      const double seconds = CpuSeconds() - start;
      int valid = 0;
      for (const Eigen::Isometry3d& X : result.samples)
        if (CheckConfiguration(*e.pair, e.cf, X).valid) ++valid;
      const double n = static_cast<double>(result.samples.size());
      const double seconds_per_1000 =
          n > 0 ? seconds / n * 1000.0 : std::numeric_limits<double>::infinity();
      const double paper = row.strategy == SampleStrategy::kResample ? e.paper_seconds_resample
                                                                     : e.paper_seconds_converge;
      const double valid_fraction = n > 0 ? valid / n : 0.0;
      const double cfplan_valid_per_second = valid / seconds;
      if (!ompl_cache.count(&e)) {
        ompl_cache[&e] = ompl_count_ > 0 ? SampleWithOmplProjectedStateSpace(
                                               *e.pair, e.cf, e.seed_X_BA, ompl_count_, common.seed)
                                         : OmplProjectedSampling{};
      }
      const OmplProjectedSampling& o = ompl_cache[&e];
      const double ompl_per_second = o.seconds > 0 ? o.samples / o.seconds : 0.0;
      const double ompl_valid_per_second = o.seconds > 0 ? o.valid / o.seconds : 0.0;
      const double ompl_valid_fraction =
          o.samples > 0 ? static_cast<double>(o.valid) / o.samples : 0.0;
      const double ratio_vs_ompl = ompl_valid_per_second > 0
                                       ? cfplan_valid_per_second / ompl_valid_per_second
                                       : std::numeric_limits<double>::infinity();
      table.push_back({{"cf", e.name},
                       {"cf_text", e.cf.ToString()},
                       {"figure", e.figure},
                       {"dof", e.paper_dof},
                       {"strategy", SampleStrategyName(row.strategy)},
                       {"verify_direct", !unchecked_},
                       {"samples", result.samples.size()},
                       {"samples_digest", SamplesDigest(result.samples)},
                       {"status", SampleStatusName(result.status)},
                       {"seconds_per_1000", Number(seconds_per_1000)},
                       {"paper_seconds_per_1000", paper},
                       {"ratio_vs_paper", Number(paper / seconds_per_1000)},
                       {"valid_fraction", valid_fraction},
                       {"tries", result.stats.tries},
                       {"rejections", result.stats.rejections},
                       {"convergent_iterations_max", result.stats.convergent_iterations_max},
                       {"convergent_iterations_total", result.stats.convergent_iterations_total},
                       {"resamplings_max", result.stats.resamplings_max},
                       {"resamplings_total", result.stats.resamplings_total},
                       {"ompl_samples_per_second", ompl_per_second},
                       {"ompl_valid_fraction", ompl_valid_fraction},
                       {"ompl_valid_per_second", ompl_valid_per_second},
                       {"ompl_codimension", o.codimension},
                       {"cfplan_valid_per_second", cfplan_valid_per_second},
                       {"ratio_vs_ompl", Number(ratio_vs_ompl)}});
      char line[512];
      std::snprintf(line, sizeof(line),
                    "%-13s %-9s %-8s %-13s %-8s %-6s %-9d %-13d %-15s %-11s %-13s %-15s %s\n",
                    e.name.c_str(), SampleStrategyName(row.strategy),
                    Fixed(seconds_per_1000, 4).c_str(), Fixed(paper, 2).c_str(),
                    Fixed(paper / seconds_per_1000, 1).c_str(), Fixed(valid_fraction, 3).c_str(),
                    result.stats.convergent_iterations_max, result.stats.resamplings_max,
                    Fixed(ompl_per_second, 0).c_str(), Fixed(ompl_valid_fraction, 3).c_str(),
                    Fixed(ompl_valid_per_second, 1).c_str(),
                    Fixed(cfplan_valid_per_second, 0).c_str(), Fixed(ratio_vs_ompl, 1).c_str());
      text << line;
      progress.Advance();
    }
    Emit(output_, table, text.str());
    return kExitSuccess;
  }

 private:
  // The scale rows: CPU ms per sample of the part resting on its vertex (v-f) and flat on its
  // face (f-f), each checked by CheckConfiguration outside the timed part; ratio = time / time of
  // the family's smallest part in this run.
  int RunScale(const CommonOptions& common) {
    nlohmann::json rows = nlohmann::json::array();
    std::ostringstream text;
    text << "cfplan bench sample --scale: " << count_
         << " samples per row (CPU ms per sample, one core; ratio = time / time of the family's "
            "smallest part)\n";
    const std::vector<GeneratedMesh> meshes = ScaleMeshes();
    ProgressBar progress("bench sample --scale", static_cast<int>(meshes.size()), common.quiet);
    double smallest[2] = {0.0, 0.0};
    for (std::size_t k = 0; k < meshes.size(); ++k) {
      const PartOnSlab part = MakePartOnSlab(meshes[k]);
      nlohmann::json row = {{"mesh", meshes[k].name}, {"faces", part.pair.moving().num_faces()}};
      text << "  " << meshes[k].name << " (" << part.pair.moving().num_faces() << " faces)";
      const std::pair<const char*, std::pair<ContactFormation, Eigen::Isometry3d>> cases[] = {
          {"v-f", {part.on_vertex_cf, part.on_vertex_X_BA}},
          {"f-f", {part.on_face_cf, part.on_face_X_BA}}};
      for (int c = 0; c < 2; ++c) {
        SampleOptions request;
        request.cf = cases[c].second.first;
        request.seed_X_BA = cases[c].second.second;
        request.count = count_;
        request.verify_direct = !unchecked_;
        RandomGenerator rng(common.seed);
        const double start = CpuSeconds();
        const SampleResult result = SampleContacts(part.pair, request, rng);
        const double seconds = CpuSeconds() - start;
        int valid = 0;
        for (const Eigen::Isometry3d& X : result.samples) {
          if (CheckConfiguration(part.pair, request.cf, X).valid) ++valid;
        }
        const double n = static_cast<double>(result.samples.size());
        const double ms = n > 0 ? seconds / n * 1e3 : std::numeric_limits<double>::infinity();
        if (k % 3 == 0) smallest[c] = ms;
        row[cases[c].first] = {{"cf", request.cf.ToString()},
                               {"samples", result.samples.size()},
                               {"status", SampleStatusName(result.status)},
                               {"ms_per_sample", Number(ms)},
                               {"ratio", Number(ms / smallest[c])},
                               {"valid_fraction", n > 0 ? valid / n : 0.0}};
        text << "  " << cases[c].first << " " << Fixed(ms, 4) << " ms (ratio "
             << Fixed(ms / smallest[c], 2) << ", valid " << valid << "/" << result.samples.size()
             << ")";
      }
      text << "\n";
      rows.push_back(row);
      progress.Advance();
    }
    Emit(output_, rows, text.str());
    return kExitSuccess;
  }

  // What a Table 2 row samples: its example's CF from its seed, count_ samples, its strategy.
  SampleOptions RowRequest(const Row& row) const {
    SampleOptions request;
    request.cf = row.example->cf;
    request.seed_X_BA = row.example->seed_X_BA;
    request.count = count_;
    request.strategy = row.strategy;
    request.verify_direct = !unchecked_;
    return request;
  }

  // The thread rows: wall time per 1000 samples of each Table 2 row on one thread and on
  // threads_, chains of kBenchChainLength samples; `same` compares the two sets of poses.
  int RunThreads(const CommonOptions& common, const std::vector<Row>& rows) {
    nlohmann::json table = nlohmann::json::array();
    std::ostringstream text;
    text << "cfplan bench sample -j " << threads_ << ": " << count_
         << " samples per row in chains of " << kBenchChainLength
         << " (wall time; speed-up = 1-thread time / " << threads_ << "-thread time)\n";
    text << "CF            strategy  1t s/1000  " << threads_
         << "t s/1000  speed-up  same  valid\n";
    ProgressBar progress("bench sample -j", static_cast<int>(rows.size()), common.quiet);
    for (const Row& row : rows) {
      const PaperExample& e = *row.example;
      SampleOptions request = RowRequest(row);
      request.chain_length = kBenchChainLength;
      double seconds[2] = {0.0, 0.0};
      SampleResult results[2];
      for (int k = 0; k < 2; ++k) {
        request.threads = k == 0 ? 1 : threads_;
        RandomGenerator rng(common.seed);
        const auto start = std::chrono::steady_clock::now();
        results[k] = SampleContacts(*e.pair, request, rng);
        seconds[k] =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      }
      const bool same = results[0].samples.size() == results[1].samples.size() &&
                        std::equal(results[0].samples.begin(), results[0].samples.end(),
                                   results[1].samples.begin(), [](const auto& a, const auto& b) {
                                     return a.matrix() == b.matrix();
                                   });
      int valid = 0;
      for (const Eigen::Isometry3d& X : results[1].samples) {
        if (CheckConfiguration(*e.pair, e.cf, X).valid) ++valid;
      }
      const double n = static_cast<double>(results[0].samples.size());
      const double per_1000[2] = {seconds[0] / n * 1000.0, seconds[1] / n * 1000.0};
      const double speed_up = seconds[0] / seconds[1];
      table.push_back({{"cf", e.name},
                       {"strategy", SampleStrategyName(row.strategy)},
                       {"samples", results[0].samples.size()},
                       {"threads", threads_},
                       {"chain_length", kBenchChainLength},
                       {"seconds_per_1000_one_thread", Number(per_1000[0])},
                       {"seconds_per_1000_threads", Number(per_1000[1])},
                       {"speed_up", Number(speed_up)},
                       {"same_samples", same},
                       {"valid_fraction", n > 0 ? valid / n : 0.0}});
      char line[256];
      std::snprintf(line, sizeof(line), "%-13s %-9s %-10s %-10s %-9s %-5s %s\n", e.name.c_str(),
                    SampleStrategyName(row.strategy), Fixed(per_1000[0], 4).c_str(),
                    Fixed(per_1000[1], 4).c_str(), Fixed(speed_up, 2).c_str(), same ? "yes" : "NO",
                    Fixed(n > 0 ? valid / n : 0.0, 3).c_str());
      text << line;
      progress.Advance();
    }
    Emit(output_, table, text.str());
    return kExitSuccess;
  }

  // The rows --row names (all when none is named); a name that is no row's is bad input.
  std::vector<Row> SelectedRows(const std::vector<Row>& rows) const {
    if (row_names_.empty()) return rows;
    std::vector<Row> selected;
    for (const std::string& name : row_names_) {
      const std::size_t before = selected.size();
      for (const Row& row : rows) {
        if (row.example->name == name) selected.push_back(row);
      }
      if (selected.size() == before) {
        std::ostringstream message;
        message << "--row: no Table 2 row is named '" << name << "' (rows:";
        for (std::size_t k = 0; k < rows.size(); ++k) {
          // A hybrid example has two rows in a row, one per strategy.
          if (k > 0 && rows[k].example == rows[k - 1].example) continue;
          message << (k > 0 ? ", " : " ") << rows[k].example->name;
        }
        message << ")";
        throw InputError(message.str());
      }
    }
    return selected;
  }

  static constexpr int kBenchChainLength = 64;
  std::vector<std::string> row_names_;
  int threads_ = 0;
  bool scale_ = false;
  std::string data_dir_ = CFPLAN_DATA_DIR;
  int count_ = 1000;
  int ompl_count_ = 1000;
  bool unchecked_ = false;
  OutputOptions output_;
};

}  // namespace
}  // namespace cfplan::app

CFPLAN_REGISTER_COMMAND(cfplan::app::BenchSampleCommand, "bench sample",
                        "The paper's Table 2 re-measured, beside OMPL's ProjectedStateSpace")
