#include "cli_common.h"

#include <cstdio>
#include <iostream>
#include <limits>
#include <sstream>

#include "cfplan/core/atomic_file.h"
#include "cfplan/core/error.h"
#include "cfplan/core/logging.h"
#include "cfplan/core/pose.h"

namespace cfplan::app {

void AddCommonOptions(CLI::App& app, CommonOptions* options) {
  app.add_option("--seed", options->seed, "Seed of the random generator")->capture_default_str();
  CLI::Option* verbose =
      app.add_flag("-v,--verbose", options->verbosity, "Log more (-v debug, -vv trace) to stderr");
  app.add_flag("--quiet", options->quiet, "Print only errors on stderr, no progress bar")
      ->excludes(verbose);
}

void ApplyCommonOptions(const CommonOptions& options, const std::string& command) {
  if (options.quiet) {
    SetLogLevel(spdlog::level::err);
  } else if (options.verbosity >= 2) {
    SetLogLevel(spdlog::level::trace);
  } else if (options.verbosity == 1) {
    SetLogLevel(spdlog::level::debug);
  } else {
    SetLogLevel(spdlog::level::warn);
  }
  Logger().debug("{}: seed {}", command, options.seed);
}

void AddOutputOptions(CLI::App& app, OutputOptions* options) {
  app.add_flag("--json", options->json, "Print JSON instead of text");
  app.add_option("--out", options->out, "Also write the JSON document to FILE (atomically)")
      ->type_name("FILE");
}

void Emit(const OutputOptions& options, const nlohmann::json& document, const std::string& text) {
  if (!options.out.empty()) WriteFileAtomically(options.out, document.dump(2) + "\n");
  if (options.json) {
    std::cout << document.dump(2) << "\n";
  } else {
    std::cout << text;
  }
  std::cout.flush();
}

nlohmann::json PoseJson(const Eigen::Isometry3d& X) {
  const PoseArray values = PoseToArray(X);
  return nlohmann::json(std::vector<double>(values.begin(), values.end()));
}

std::string PoseText(const Eigen::Isometry3d& X) { return PoseToText(X); }

nlohmann::json ContactJson(ContactType type, const ElementRef& a, const ElementRef& b) {
  return {{"type", std::string(ContactTypeName(type))}, {"a", a.ToString()}, {"b", b.ToString()}};
}

nlohmann::json DofJson(const DegreesOfFreedom& dof) {
  return {{"total", dof.total}, {"t", dof.translational}, {"r", dof.rotational}};
}

std::string DofText(const DegreesOfFreedom& dof) {
  std::ostringstream out;
  out << dof.total << " (translational " << dof.translational << ", rotational " << dof.rotational
      << ")";
  return out.str();
}

Eigen::Isometry3d PoseOrStart(const std::string& pose_text, const Scenario& scenario) {
  if (!pose_text.empty()) return ParsePose(pose_text, "--pose");
  CFPLAN_THROW_UNLESS(scenario.start.X_BA.has_value(), scenario.path,
                      ": no --pose given and the scenario has no start.pose");
  return *scenario.start.X_BA;
}

DegreesOfFreedom DofOf(const ContactPair& pair, const ContactFormation& cf,
                       const Eigen::Isometry3d& X_BA) {
  if (cf.empty()) return DegreesOfFreedom{};
  return ComputeDof(pair, cf, X_BA);
}

}  // namespace cfplan::app
