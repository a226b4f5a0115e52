// `cfplan sample SCENARIO [--cf CF] [--seed-pose P] -n N [--strategy S] [--k K] [--global]
//  [--seed S] --out samples.json [--vrml samples.wrl] [--vrml-max M]`: random contact
// configurations of a CF (Ji & Xiao 2000, §3), as JSON and optionally VRML 2.0 (paper §4).

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

#include "cfplan/core/atomic_file.h"
#include "cfplan/core/error.h"
#include "cfplan/core/identification.h"
#include "cfplan/core/pose.h"
#include "cfplan/core/scenario.h"
#include "cfplan/sampling/contact_sampler.h"
#include "sample_output.h"
#include "cli_common.h"
#include "command_registry.h"
#include "progress_bar.h"

namespace cfplan::app {
namespace {

class SampleCommand final : public Command {
 public:
  void Configure(CLI::App& app) override {
    app.add_option("SCENARIO", scenario_path_, "Scenario file (YAML)")->required();
    app.add_option("--cf", cf_text_,
                   "CF to sample, e.g. A.f0-B.f2 (default: the CF identified at the seed pose)");
    app.add_option("--seed-pose", pose_text_,
                   "Seed configuration x,y,z,qw,qx,qy,qz satisfying the CF (default: the "
                   "scenario's start.pose)");
    app.add_option("-n,--count", count_, "Number of samples")->required()->check(CLI::NonNegativeNumber);
    app.add_option("--strategy", strategy_text_,
                   "direct (Direct Calculation wherever a range is computable), resample or "
                   "converge (the paper's Hybrid Method)")
        ->capture_default_str()
        ->check(CLI::IsMember({"direct", "resample", "converge"}));
    app.add_option("--k", k_, "Convergent-iteration factor in (0, 1)")->capture_default_str();
    app.add_option("--max-tries", max_tries_, "Candidates tried per sample before giving up")
        ->capture_default_str()
        ->check(CLI::PositiveNumber);
    app.add_flag("--projection", projection_,
                 "Sample by projection onto the constraint manifold instead of the paper's method");
    app.add_flag("--global", global_, "Require globally valid samples (no overlap anywhere)");
    app.add_flag("--unchecked", unchecked_,
                 "Return the samples Direct Calculation makes valid by construction unchecked (the "
                 "paper's method, faster; can return penetrating samples near concave corners and "
                 "hole rims)");
    app.add_option("--out", out_path_, "JSON output file (written atomically)")->required();
    app.add_option("--vrml", vrml_path_, "VRML 2.0 output file: B once and A at the samples");
    app.add_option("--vrml-max", vrml_max_, "Largest number of samples drawn in the VRML file")
        ->capture_default_str()
        ->check(CLI::PositiveNumber);
  }

  int Run(const CommonOptions& common) override {
    const Scenario scenario = LoadScenario(scenario_path_);
    const ContactPair pair = ScenarioContactPair(scenario);
    Eigen::Isometry3d seed_pose;
    if (!pose_text_.empty()) {
      seed_pose = ParsePose(pose_text_, "--seed-pose");
    } else {
      CFPLAN_THROW_UNLESS(scenario.start.X_BA.has_value(), scenario.path,
                          ": no --seed-pose given and the scenario has no start.pose");
      seed_pose = *scenario.start.X_BA;
    }
    SampleRequest request;
    if (!cf_text_.empty()) {
      try {
        request.cf = ContactFormation::Parse(cf_text_, &pair.moving(), &pair.fixed());
      } catch (const InputError& e) {
        throw InputError(std::string("--cf: ") + e.what());
      }
    } else {
      request.cf = Identify(pair, seed_pose).cf;
      CFPLAN_THROW_UNLESS(!request.cf.empty(), "--seed-pose: A does not touch B at ",
                          PoseText(seed_pose), "; give a seed pose in contact or --cf");
    }
    CFPLAN_THROW_UNLESS(k_ > 0.0 && k_ < 1.0, "--k: ", k_, " is not in (0, 1)");
    request.seed_X_BA = seed_pose;
    request.strategy = ParseSampleStrategy(strategy_text_);
    request.k = k_;
    request.max_tries_per_sample = max_tries_;
    request.globally_valid = global_;
    request.verify_direct = !unchecked_;
    request.method = projection_ ? SampleMethod::kProjection : SampleMethod::kAuto;

    // Sample in chunks (each continuing from the last sample, same generator) for the progress
    // bar; the result does not depend on the chunk size.
    RandomGenerator rng(common.seed);
    SampleResult result;
    const auto start = std::chrono::steady_clock::now();
    {
      ProgressBar progress("sample", count_, common.quiet);
      const int chunk = std::max(1, count_ / 100);
      int done = 0;
      Eigen::Isometry3d from = seed_pose;
      while (done < count_) {
        request.seed_X_BA = from;
        request.count = std::min(chunk, count_ - done);
        SampleResult part = SampleContacts(pair, request, rng);
        AccumulateStats(part.stats, &result.stats);
        result.samples.insert(result.samples.end(), part.samples.begin(), part.samples.end());
        result.status = part.status;
        result.message = part.message;
        if (part.status != SampleStatus::kOk) break;
        done += request.count;
        if (!result.samples.empty()) from = result.samples.back();
        progress.Advance(request.count);
      }
      if (count_ == 0) {
        request.count = 0;
        SampleResult part = SampleContacts(pair, request, rng);  // still checks the seed
        result.status = part.status;
        result.message = part.message;
      }
    }
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    request.seed_X_BA = seed_pose;
    request.count = count_;

    const nlohmann::json document = SamplesJson(request, common.seed, result);
    WriteFileAtomically(out_path_, document.dump(2) + "\n");
    if (!vrml_path_.empty()) {
      WriteFileAtomically(vrml_path_, SamplesVrml(pair, result.samples, vrml_max_));
    }
    std::ostringstream text;
    text << "cf: " << request.cf.ToString() << "\n"
         << "status: " << SampleStatusName(result.status)
         << (result.message.empty() ? "" : " (" + result.message + ")") << "\n"
         << "samples: " << result.samples.size() << " of " << count_ << " in " << seconds
         << " s\n"
         << "tries: " << result.stats.tries << ", rejections: " << result.stats.rejections
         << ", convergent iterations max " << result.stats.convergent_iterations_max
         << ", resamplings max " << result.stats.resamplings_max << "\n"
         << "wrote " << out_path_ << (vrml_path_.empty() ? "" : " and " + vrml_path_) << "\n";
    if (!common.quiet) std::fputs(text.str().c_str(), stdout);
    switch (result.status) {
      case SampleStatus::kOk: return kExitSuccess;
      case SampleStatus::kSeedInvalid: return kExitBadInput;
      default: return kExitNoSolution;
    }
  }

 private:
  std::string scenario_path_;
  std::string cf_text_;
  std::string pose_text_;
  int count_ = 0;
  std::string strategy_text_ = "direct";
  double k_ = 0.5;
  int max_tries_ = 1000;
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
