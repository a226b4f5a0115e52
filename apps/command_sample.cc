// `cfplan sample SCENARIO [--cf CF] [--seed-pose P] -n N [--strategy S] [--k K] [--global]
//  [--chain-length L] [-j N] [--seed S] --out samples.json [--vrml samples.wrl] [--vrml-max M]`:
// random contact configurations of a CF (Ji & Xiao 2000, §3), as JSON and optionally VRML 2.0
// (paper §4).

#include <sys/statvfs.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>
#include <vector>

#include "cfplan/core/error.h"
#include "cfplan/core/identification.h"
#include "cfplan/core/pose.h"
#include "cfplan/core/scenario.h"
#include "cfplan/sampling/contact_sampler.h"
#include "cli_common.h"
#include "command_registry.h"
#include "progress_bar.h"
#include "sample_output.h"

namespace cfplan::app {
namespace {

class SampleCommand final : public Command {
 public:
  void Configure(CLI::App& app) override {
    app.add_option("SCENARIO", scenario_path_, "Scenario file (YAML)")->required();
    AddTextOption(app, "--cf", &cf_,
                  "CF to sample, e.g. A.f0-B.f2 (default: the CF identified at the seed pose)");
    AddTextOption(app, "--seed-pose", &pose_,
                  "Seed configuration x,y,z,qw,qx,qy,qz satisfying the CF (default: the "
                  "scenario's start.pose)");
    AddIntegerOption(app, "-n,--count", &count_, "Number of samples", 0)->required();
    app.add_option("--strategy", strategy_text_,
                   "direct (Direct Calculation wherever a range is computable), resample or "
                   "converge (the paper's Hybrid Method)")
        ->capture_default_str()
        ->check(CLI::IsMember({"direct", "resample", "converge"}));
    AddRealOption(app, "--k", &k_, "Convergent-iteration factor", {0.0, 1.0, true, true});
    app.add_option("--measure", measure_text_,
                   "contact-point (the paper's trans_1PC: translations weighted by the elements' "
                   "overlap) or configuration (uniform over the translations that keep the PC: "
                   "reaches faces overhanging a rim)")
        ->capture_default_str()
        ->check(CLI::IsMember({"contact-point", "configuration"}));
    AddIntegerOption(app, "--max-tries", &max_tries_,
                     "Candidates tried per sample before giving up", 1);
    AddIntegerOption(app, "--chain-length", &chain_length_,
                     "Samples per chain: each chain starts from the seed pose with its own random "
                     "stream (0: one chain, each sample drawn from the last)",
                     0);
    AddIntegerOption(app, "-j,--threads", &threads_,
                     "Threads drawing chains (0: every core); the samples are the same for every "
                     "count",
                     0, 4096);
    app.add_flag("--projection", projection_,
                 "Sample by projection onto the constraint manifold instead of the paper's method");
    app.add_flag("--global", global_, "Require globally valid samples (no overlap anywhere)");
    app.add_flag("--unchecked", unchecked_,
                 "Return the samples Direct Calculation makes valid by construction unchecked (the "
                 "paper's method, faster; can return penetrating samples near concave corners and "
                 "hole rims)");
    snap_option_ = AddRealOption(app, "--snap", &snap_,
                                 "Snap the seed pose onto the CF that holds within this distance "
                                 "[model units] first (default: the scenario's snap key, else "
                                 "none)",
                                 {0.0, std::numeric_limits<double>::max(), true, false});
    app.add_option("--out", out_path_, "JSON output file (written atomically)")->required();
    app.add_option("--vrml", vrml_path_, "VRML 2.0 output file: B once and A at the samples");
    AddIntegerOption(app, "--vrml-max", &vrml_max_,
                     "Largest number of samples drawn in the VRML file", 1);
  }

  int Run(const CommonOptions& common) override {
    OutputTransaction outputs;
    StagedFile* out = StageOutput(outputs, out_path_, "--out");
    StagedFile* vrml = StageOutput(outputs, vrml_path_, "--vrml");
    CheckFreeSpace(out_path_, static_cast<std::uint64_t>(count_) * kMaxSampleJsonBytes);
    const Scenario scenario = LoadScenarioFile(scenario_path_, common);
    const ContactPair pair = ScenarioContactPair(scenario);
    SnappedPose seed;
    const SampleOptions request = Request(scenario, pair, &seed);

    // Sample in parts of whole chains, for the progress bar and bounded memory: the samples go
    // to the file as they come. Each part draws its chains' streams from the generator, so the
    // samples depend on the seed, the count and the chain length, not on the thread count.
    RandomGenerator rng(common.seed);
    SamplesJsonWriter writer(
        *out, request, common.seed,
        seed.distance > 0.0 ? nlohmann::json{{"snap", SnapJson(seed)}} : nlohmann::json());
    const std::vector<std::size_t> shown = VrmlInstanceIndices(count_, vrml_max_);
    std::vector<Eigen::Isometry3d> instances;
    SampleStats stats;
    const auto start = std::chrono::steady_clock::now();
    {
      ProgressBar progress("sample", count_, common.quiet);
      SampleOptions part_request = request;
      int done = 0;
      do {  // once with count 0: the sampler still checks the seed
        part_request.count = std::min(PartSize(), count_ - done);
        const SampleResult part = SampleContacts(pair, part_request, rng);
        AccumulateStats(part.stats, &stats);
        if (part.status == SampleStatus::kSeedInvalid)
          throw InputError("--seed-pose: " + part.message);
        if (part.status != SampleStatus::kOk) {
          std::fprintf(stderr, "cfplan: no sample (%s) after %d of %d samples: %s\n",
                       SampleStatusName(part.status), done + static_cast<int>(part.samples.size()),
                       count_, part.message.c_str());
          return kExitNoSolution;  // nothing written
        }
        writer.Add(part.samples);
        for (std::size_t i = 0; i < part.samples.size(); ++i) {
          const std::size_t index = static_cast<std::size_t>(done) + i;
          if (std::binary_search(shown.begin(), shown.end(), index)) {
            instances.push_back(part.samples[i]);
          }
        }
        done += part_request.count;
        // One chain continues from its last sample into the next part.
        if (chain_length_ == 0 && !part.samples.empty()) {
          part_request.seed_X_BA = part.samples.back();
        }
        progress.Advance(part_request.count);
      } while (done < count_);
    }
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    writer.Finish(stats);
    if (vrml != nullptr) vrml->Write(SamplesVrml(pair, instances, count_));
    outputs.Commit();

    std::ostringstream text;
    if (seed.distance > 0.0) text << SnapText(seed, "seed pose: ");
    text << "cf: " << request.cf.ToString() << "\n"
         << "status: ok\n"
         << "samples: " << count_ << " in " << seconds << " s\n"
         << "tries: " << stats.tries << ", rejections: " << stats.rejections
         << ", convergent iterations max " << stats.convergent_iterations_max
         << ", resamplings max " << stats.resamplings_max << "\n"
         << "wrote " << out_path_ << (vrml_path_.empty() ? "" : " and " + vrml_path_) << "\n";
    if (!common.quiet) PrintToStdout(text.str());
    return kExitSuccess;
  }

 private:
  // Largest part of samples held in memory at once.
  static constexpr int kMaxPart = 1024;
  // Default samples per chain: 16 chains per part, enough to keep every core of a workstation
  // busy, and long enough that the per-chain start costs nothing measurable.
  static constexpr int kDefaultChainLength = 64;

  // Samples per part: whole chains (so that the threads share them), or a hundredth of the count
  // for one chain (the progress bar's steps).
  int PartSize() const {
    if (chain_length_ == 0) return std::clamp(count_ / 100, 1, kMaxPart);
    return std::max(1, kMaxPart / chain_length_) * chain_length_;
  }

  // What to sample: --cf (else the CF identified at the seed pose) from --seed-pose (else the
  // scenario's start.pose, snapped when asked: `seed`), which must be a valid configuration of it.
  SampleOptions Request(const Scenario& scenario, const ContactPair& pair,
                        SnappedPose* seed) const {
    SampleOptions request;
    *seed = SnapPose(
        pair, PoseOption(pose_, "--seed-pose", scenario.start.X_BA, scenario, "start.pose", pair),
        SnapDistance(snap_option_, snap_, scenario), snap_option_, scenario);
    request.seed_X_BA = seed->X_BA;
    const std::string pose_source =
        !pose_.given() ? scenario.start.pose_where : std::string("--seed-pose");
    if (cf_.given()) {
      request.cf = CfOption(cf_.text, "--cf", pair);
      CFPLAN_THROW_UNLESS(!request.cf.empty(), "--cf: '", cf_.text,
                          "' is the empty CF (no contact), which has no contact configurations; "
                          "give a CF with PCs, or no --cf for the CF at the seed pose");
    } else {
      request.cf = Identify(pair, request.seed_X_BA).cf;
      CFPLAN_THROW_UNLESS(!request.cf.empty(), pose_source, ": A does not touch B at ",
                          PoseToText(request.seed_X_BA), "; give a seed pose in contact or --cf");
    }
    const std::string reason =
        InvalidConfigurationReason(pair, request.cf, request.seed_X_BA, global_);
    CFPLAN_THROW_UNLESS(reason.empty(), pose_source, ": the seed pose ",
                        PoseToText(request.seed_X_BA), " is not a valid configuration of '",
                        request.cf.ToString(), "'", global_ ? " (--global)" : "", ": ", reason);
    request.strategy = ParseSampleStrategy(strategy_text_);
    request.measure = ParseSampleMeasure(measure_text_);
    request.k = k_;
    request.count = count_;
    request.max_tries_per_sample = max_tries_;
    request.globally_valid = global_;
    request.verify_direct = !unchecked_;
    request.method = projection_ ? SampleMethod::kProjection : SampleMethod::kAuto;
    request.chain_length = chain_length_;
    request.threads = threads_;
    return request;
  }

  // Refuses up front a file that cannot fit: `bytes` more than the file system of `path` has.
  static void CheckFreeSpace(const std::string& path, std::uint64_t bytes) {
    const std::size_t slash = path.find_last_of('/');
    const std::string directory =
        slash == std::string::npos ? "." : (slash == 0 ? "/" : path.substr(0, slash));
    struct statvfs info;
    if (::statvfs(directory.c_str(), &info) != 0) return;  // staging already vetted the path
    const std::uint64_t free = static_cast<std::uint64_t>(info.f_bavail) * info.f_frsize;
    CFPLAN_THROW_UNLESS(bytes <= free, "--count: the samples need up to ", bytes >> 20, " MiB in '",
                        directory, "', which has ", free >> 20, " MiB free");
  }

  std::string scenario_path_;
  double snap_ = 0.0;
  CLI::Option* snap_option_ = nullptr;
  TextOption cf_;
  TextOption pose_;
  int count_ = 0;
  std::string strategy_text_ = "direct";
  std::string measure_text_ = "contact-point";
  double k_ = 0.5;
  int max_tries_ = 1000;
  int chain_length_ = kDefaultChainLength;
  int threads_ = 1;
  bool projection_ = false;
  bool global_ = false;
  bool unchecked_ = false;
  std::string out_path_;
  std::string vrml_path_;
  int vrml_max_ = 100;
};

}  // namespace
}  // namespace cfplan::app

CFPLAN_REGISTER_COMMAND(cfplan::app::SampleCommand, "sample",
                        "Random contact configurations of a CF (Ji & Xiao 2000), as JSON and VRML")
