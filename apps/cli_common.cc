#include "cli_common.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <sstream>

#include "cfplan/core/error.h"
#include "cfplan/core/logging.h"
#include "cfplan/core/number_text.h"
#include "cfplan/core/penetration.h"
#include "cfplan/core/pose.h"
#include "cfplan/core/validity.h"

namespace cfplan::app {
namespace {

// `--max-file-size` text: bytes, or a number with a binary suffix K, M, G or T (1K = 1024).
std::uint64_t ParseByteSize(const std::string& text) {
  std::string digits = text;
  std::uint64_t unit = 1;
  if (!digits.empty()) {
    const char suffix = digits.back();
    const char* units = "KMGT";
    for (int i = 0; units[i] != '\0'; ++i) {
      if (suffix == units[i] || suffix == units[i] + ('a' - 'A')) {
        unit = std::uint64_t{1} << (10 * (i + 1));
        digits.pop_back();
      }
    }
  }
  const std::uint64_t count = ParseUnsigned(digits, "--max-file-size");
  CFPLAN_THROW_UNLESS(count >= 1 && count <= std::numeric_limits<std::uint64_t>::max() / unit,
                      "--max-file-size: ", text, " is out of range (1 byte to 16E)");
  return count * unit;
}

std::string RangeText(const RealRange& range) {
  const bool low = range.min != std::numeric_limits<double>::lowest();
  const bool high = range.max != std::numeric_limits<double>::max();
  if (low && high) {
    return internal::StrCat(range.open_min ? "(" : "[", CompactNumber(range.min), ", ",
                            CompactNumber(range.max), range.open_max ? ")" : "]");
  }
  if (low) return internal::StrCat(range.open_min ? "> " : ">= ", CompactNumber(range.min));
  if (high) return internal::StrCat(range.open_max ? "< " : "<= ", CompactNumber(range.max));
  return "finite";
}

// "by 5 (A.v3 into B.f1, at (x, y, z))": the depth and elements of a penetration.
std::string PenetrationDetail(const Penetration& p) {
  const auto name = [](const char* part, const ElementRef& e) {
    return !e.is_valid() ? std::string(part) : std::string(part) + "." + e.ToString();
  };
  return internal::StrCat("by ", CompactNumber(p.depth), " (", name("A", p.a), " and ",
                          name("B", p.b), ", at (", CompactNumber(p.p_B.x()), ", ",
                          CompactNumber(p.p_B.y()), ", ", CompactNumber(p.p_B.z()), "))");
}

}  // namespace

void AddCommonOptions(CLI::App& app, CommonOptions* options) {
  app.add_option_function<std::string>(
         "--seed",
         [options](const std::string& text) {
           try {
             options->seed = ParseUnsigned(text, "--seed");
           } catch (const InputError& e) {
             throw CLI::ValidationError(e.what());
           }
         },
         "Seed of the random generator (0 to 18446744073709551615)")
      ->type_name("UINT64")
      ->default_str("0");
  app.add_option_function<std::string>(
         "--max-file-size",
         [options](const std::string& text) {
           try {
             options->max_file_bytes = ParseByteSize(text);
           } catch (const InputError& e) {
             throw CLI::ValidationError(e.what());
           }
         },
         "Largest input file (scenario or mesh) read, in bytes or with a suffix K, M, G "
         "(default: 256K for scenario files, 1G for meshes)")
      ->type_name("SIZE");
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

CLI::Option* AddRealOption(CLI::App& app, const std::string& name, double* value,
                           const std::string& description, const RealRange& range) {
  const std::string option = name.substr(name.rfind(',') + 1);  // "--k" of "-k,--k"
  return app
      .add_option_function<std::string>(
          name,
          [value, option, range](const std::string& text) {
            double parsed = 0.0;
            try {
              parsed = ParseReal(text, option);
            } catch (const InputError& e) {
              throw CLI::ValidationError(e.what());
            }
            const bool above = range.open_min ? parsed > range.min : parsed >= range.min;
            const bool below = range.open_max ? parsed < range.max : parsed <= range.max;
            if (!above || !below) {
              throw CLI::ValidationError(internal::StrCat(
                  option, ": ", text, " is out of range (must be ", RangeText(range), ")"));
            }
            *value = parsed;
          },
          description + " (" + RangeText(range) + ")")
      ->type_name("NUMBER")
      ->default_str(CompactNumber(*value));
}

CLI::Option* AddIntegerOption(CLI::App& app, const std::string& name, int* value,
                              const std::string& description, int min, int max) {
  const std::string option = name.substr(name.rfind(',') + 1);
  return app
      .add_option_function<std::string>(
          name,
          [value, option, min, max](const std::string& text) {
            try {
              *value = static_cast<int>(ParseInteger(text, option, min, max));
            } catch (const InputError& e) {
              throw CLI::ValidationError(e.what());
            }
          },
          description + (max == std::numeric_limits<int>::max()
                             ? " (>= " + std::to_string(min) + ")"
                             : " (" + std::to_string(min) + " to " + std::to_string(max) + ")"))
      ->type_name("INT")
      ->default_str(std::to_string(*value));
}

CLI::Option* AddTextOption(CLI::App& app, const std::string& name, TextOption* target,
                           const std::string& description) {
  target->option = app.add_option(name, target->text, description);
  return target->option;
}

ScenarioLoadOptions ScenarioLoadOptionsFor(const CommonOptions& options) {
  ScenarioLoadOptions load_options;
  if (options.max_file_bytes) {
    load_options.max_file_bytes = *options.max_file_bytes;
    load_options.max_mesh_file_bytes = *options.max_file_bytes;
  }
  return load_options;
}

Scenario LoadScenarioFile(const std::string& path, const CommonOptions& options) {
  return LoadScenario(path, ScenarioLoadOptionsFor(options));
}

void AddOutputOptions(CLI::App& app, OutputOptions* options) {
  app.add_flag("--json", options->json, "Print JSON instead of text");
  app.add_option("--out", options->out,
                 "Also write the JSON document to FILE (a regular file; written atomically)")
      ->type_name("FILE");
}

StagedFile* StageOutput(OutputTransaction& outputs, const std::string& path, const char* option) {
  if (path.empty()) return nullptr;
  return &outputs.Stage(path, option);
}

void Emit(const OutputOptions& options, OutputTransaction& outputs, StagedFile* out,
          const nlohmann::json& document, const std::string& text) {
  const std::string json = JsonText(document);
  if (out != nullptr) out->Write(json);
  outputs.Commit();
  PrintToStdout(options.json ? json : text);
}

void PrintToStdout(const std::string& text) {
  errno = 0;
  const bool written =
      std::fwrite(text.data(), 1, text.size(), stdout) == text.size() && std::fflush(stdout) == 0;
  CFPLAN_THROW_UNLESS(written, "cannot write to standard output: ",
                      errno != 0 ? std::strerror(errno) : "write error");
}

void Emit(const OutputOptions& options, const nlohmann::json& document, const std::string& text) {
  OutputTransaction outputs;
  Emit(options, outputs, StageOutput(outputs, options.out, "--out"), document, text);
}

std::string JsonText(const nlohmann::json& document) {
  return document.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

nlohmann::json PoseJson(const Eigen::Isometry3d& X) {
  const PoseArray values = PoseToArray(X);
  return nlohmann::json(std::vector<double>(values.begin(), values.end()));
}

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

Eigen::Isometry3d PoseOption(const TextOption& pose, const char* option,
                             const std::optional<Eigen::Isometry3d>& fallback,
                             const Scenario& scenario, const char* key, const ContactPair& pair) {
  if (!pose.given()) {
    CFPLAN_THROW_UNLESS(fallback.has_value(), scenario.path, ": no ", option,
                        " given and the scenario has no ", key);
    return *fallback;  // ScenarioContactPair checked its range
  }
  const Eigen::Isometry3d X = ParsePose(pose.text, option);
  CheckPoseRange(pair, X, option);
  return X;
}

ContactFormation CfOption(const std::string& text, const char* option, const ContactPair& pair) {
  try {
    return ContactFormation::Parse(text, &pair.moving(), &pair.fixed());
  } catch (const InputError& e) {
    throw InputError(std::string(option) + ": " + e.what());
  }
}

double SnapDistance(const CLI::Option* option, double value, const Scenario& scenario) {
  return option != nullptr && option->count() > 0 ? value : scenario.snap;
}

SnappedPose SnapPose(const ContactPair& pair, const Eigen::Isometry3d& X_given, double distance,
                     const CLI::Option* option, const Scenario& scenario) {
  SnappedPose pose;
  pose.X_given = X_given;
  pose.X_BA = X_given;
  pose.distance = distance;
  if (distance <= 0.0) return pose;
  try {
    pose.snapped = SnapToContact(pair, X_given, distance, &pose.failure);
  } catch (const InputError& e) {
    const bool from_option = option != nullptr && option->count() > 0;
    throw InputError((from_option ? std::string("--snap") : scenario.snap_where) + ": " + e.what());
  }
  if (pose.snapped) pose.X_BA = pose.snapped->X_BA;
  return pose;
}

nlohmann::json SnapJson(const SnappedPose& pose) {
  nlohmann::json snap = {{"distance", pose.distance},
                         {"from", PoseJson(pose.X_given)},
                         {"snapped", pose.snapped.has_value()}};
  if (pose.snapped) {
    snap["moved"] = pose.snapped->moved;
    snap["cf"] = pose.snapped->cf.ToString();
  } else {
    snap["reason"] = pose.failure;
  }
  return snap;
}

std::string SnapText(const SnappedPose& pose, const std::string& label) {
  std::ostringstream out;
  out << label;
  if (pose.snapped) {
    out << "snapped onto CF '" << pose.snapped->cf.ToString() << "': moved by "
        << pose.snapped->moved << " (largest displacement of a vertex of A)\n";
  } else {
    out << "not snapped: " << pose.failure << "\n";
  }
  return out.str();
}

std::string InvalidConfigurationReason(const ContactPair& pair, const ContactFormation& cf,
                                       const Eigen::Isometry3d& X_BA, bool check_global) {
  const ValidityReport report = CheckConfiguration(pair, cf, X_BA, check_global);
  if (report.valid) return "";
  std::vector<std::string> reasons;
  if (!report.cf_matches) {
    const ContactFormation& found = report.identified.cf;
    reasons.push_back(found.empty() ? "A does not touch B there"
                                    : "the CF that holds there is '" + found.ToString() + "'");
  }
  if (!report.identified.degenerate.empty()) {
    std::string list;
    for (const Contact& c : report.identified.degenerate) {
      list +=
          (list.empty() ? "" : ", ") + std::string(ContactTypeName(c.type)) + " " + c.ToString();
    }
    reasons.push_back("it has degenerate contacts (" + list + ")");
  }
  if (!report.locally_valid) {
    const std::optional<Penetration> local = FindLocalPenetration(pair, cf, X_BA, true);
    reasons.push_back("A penetrates B locally " +
                      (local
                           ? PenetrationDetail(*local)
                           : "(through an element of '" + cf.ToString() + "' or one next to it)"));
  }
  if (check_global && !report.globally_valid) {
    const std::optional<Penetration> overlap = FindPenetration(pair, X_BA);
    reasons.push_back("A and B overlap" + (overlap ? " " + PenetrationDetail(*overlap) : ""));
  }
  std::string text;
  for (std::size_t i = 0; i < reasons.size(); ++i) {
    text += (i == 0 ? "" : i + 1 == reasons.size() ? " and " : ", ") + reasons[i];
  }
  return text;
}

DegreesOfFreedom DofOf(const ContactPair& pair, const ContactFormation& cf,
                       const Eigen::Isometry3d& X_BA) {
  if (cf.empty()) return DegreesOfFreedom{};
  return ComputeDof(pair, cf, X_BA);
}

}  // namespace cfplan::app
