#pragma once
// Helpers shared by the commands of the `cfplan` tool: common options, numeric options parsed
// with cfplan's one number grammar, output (stdout, --json, every output file of a command
// written in one transaction) and JSON forms of cfplan values.

#include <cstdint>
#include <limits>
#include <string>

#include <CLI/CLI.hpp>
#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "cfplan/core/atomic_file.h"
#include "cfplan/core/contact.h"
#include "cfplan/core/dof.h"
#include "cfplan/core/identification.h"
#include "cfplan/core/mesh_import.h"
#include "cfplan/core/scenario.h"
#include "cfplan/core/snap.h"
#include "command_registry.h"

namespace cfplan::app {

/// Adds `--seed`, `--max-file-size`, `-v/--verbose` and `--quiet` to `app`.
void AddCommonOptions(CLI::App& app, CommonOptions* options);

/// Sets the library logger's level from the common options and logs the seed.
void ApplyCommonOptions(const CommonOptions& options, const std::string& command);

/// Accepted values of a real-valued option: [min, max], each end open when asked.
struct RealRange {
  /// Smallest value.
  double min = std::numeric_limits<double>::lowest();
  /// Largest value.
  double max = std::numeric_limits<double>::max();
  /// Exclude `min` itself (e.g. "positive": (0, max]).
  bool open_min = false;
  /// Exclude `max` itself.
  bool open_max = false;
};

/// Adds an option whose text is read with ParseReal (number_text.h: finite numbers only, the same
/// grammar as scenario files) and must lie in `range`; otherwise the parse fails naming the
/// option. The option's help shows `*value` as its default.
CLI::Option* AddRealOption(CLI::App& app, const std::string& name, double* value,
                           const std::string& description, const RealRange& range);

/// Adds an integer option (decimal digits, ParseInteger) accepted in [min, max].
CLI::Option* AddIntegerOption(CLI::App& app, const std::string& name, int* value,
                              const std::string& description, int min,
                              int max = std::numeric_limits<int>::max());

/// A text option that may be absent; given as "" it is still given (and parsed).
struct TextOption {
  /// The option's text ("" when not given).
  std::string text;
  /// The option, once added.
  CLI::Option* option = nullptr;
  /// True when the command line gives the option.
  bool given() const { return option != nullptr && option->count() > 0; }
};

/// Adds a text option that records whether it was given.
CLI::Option* AddTextOption(CLI::App& app, const std::string& name, TextOption* target,
                           const std::string& description);

/// Scenario-file limits from the common options (`--max-file-size`).
ScenarioLoadOptions ScenarioLoadOptionsFor(const CommonOptions& options);

/// LoadScenario with the common options' limits.
Scenario LoadScenarioFile(const std::string& path, const CommonOptions& options);

/// Output options of commands that produce a JSON document.
struct OutputOptions {
  /// Print JSON instead of text on stdout.
  bool json = false;
  /// When not empty, also write the JSON document to this file.
  std::string out;
};

/// Adds `--json` and `--out FILE` to `app`.
void AddOutputOptions(CLI::App& app, OutputOptions* options);

/// Stages `path` in `outputs` as the file of `option`, or returns null when `path` is empty.
/// Commands stage every output before their work, so that a bad output path fails at once.
/// @throws InputError naming the option and the path (see OutputTransaction::Stage).
StagedFile* StageOutput(OutputTransaction& outputs, const std::string& path, const char* option);

/// Writes `document` to `out` (unless null), commits `outputs` (every output file of the command
/// at once), then prints `document` (with --json) or `text` on stdout.
void Emit(const OutputOptions& options, OutputTransaction& outputs, StagedFile* out,
          const nlohmann::json& document, const std::string& text);

/// Emit for commands that stage nothing before their work (the benchmarks): `--out`, when given,
/// is written in a transaction of its own.
void Emit(const OutputOptions& options, const nlohmann::json& document, const std::string& text);

/// Prints `text` on stdout and flushes it. @throws InputError when stdout cannot take it (a full
/// disk, a closed pipe with SIGPIPE ignored): the command must not report success.
void PrintToStdout(const std::string& text);

/// `document` as indented JSON text and a final newline. Bytes that are not UTF-8 (in file
/// names, say) are replaced by U+FFFD, so the text is always valid JSON.
std::string JsonText(const nlohmann::json& document);

/// `[x, y, z, qw, qx, qy, qz]` (the text form is PoseToText, cfplan/core/pose.h).
nlohmann::json PoseJson(const Eigen::Isometry3d& X);
/// `{type, a, b}` of a contact, e.g. `{"type": "f-f", "a": "f3", "b": "f1"}`.
nlohmann::json ContactJson(ContactType type, const ElementRef& a, const ElementRef& b);
/// `{total, t, r}`.
nlohmann::json DofJson(const DegreesOfFreedom& dof);
/// `{3,2,1}` style text: "total 3 (translational 2, rotational 1)".
std::string DofText(const DegreesOfFreedom& dof);

/// The pose of option `option` (`pose.text`, when given: every text is parsed), else the
/// scenario's pose `fallback` (named `key` in messages); checked with CheckPoseRange against
/// `pair`.
/// @throws InputError when neither is given, the text is not a pose or the pose is out of range.
Eigen::Isometry3d PoseOption(const TextOption& pose, const char* option,
                             const std::optional<Eigen::Isometry3d>& fallback,
                             const Scenario& scenario, const char* key, const ContactPair& pair);

/// The CF of option `option` (`text`; every text, blank included, is parsed: "" and "  " are the
/// empty CF, no contact), with indices checked against the pair's parts.
/// @throws InputError naming the option.
ContactFormation CfOption(const std::string& text, const char* option, const ContactPair& pair);

/// A pose as a command uses it after snapping (`--snap D`, else the scenario's `snap:` key).
struct SnappedPose {
  /// The pose given (option or scenario).
  Eigen::Isometry3d X_given = Eigen::Isometry3d::Identity();
  /// The pose used: the snapped one when snapping succeeded, else X_given.
  Eigen::Isometry3d X_BA = Eigen::Isometry3d::Identity();
  /// Snap distance [model units]; 0: no snapping asked for.
  double distance = 0.0;
  /// The snap, when one was asked for and succeeded.
  std::optional<SnapResult> snapped;
  /// Why it did not (no contact within the distance, penetration), when it did not.
  std::string failure;
};

/// The snap distance of a command: `--snap`'s value when given, else the scenario's `snap`
/// (0: none).
double SnapDistance(const CLI::Option* option, double value, const Scenario& scenario);

/// X_given snapped onto the CF it almost has (SnapToContact) when `distance` > 0; `what` names
/// the pose in messages. A pose that does not snap is used as given (`failure` says why).
/// @throws InputError naming `--snap` (or the scenario's snap key) for a distance out of range.
SnappedPose SnapPose(const ContactPair& pair, const Eigen::Isometry3d& X_given, double distance,
                     const CLI::Option* option, const Scenario& scenario);

/// `{distance, from, snapped, moved, cf}` or `{distance, from, snapped: false, reason}`.
nlohmann::json SnapJson(const SnappedPose& pose);

/// "snapped onto CF '...': moved by ..." or "not snapped: ...", a line, prefixed by `label`.
std::string SnapText(const SnappedPose& pose, const std::string& label);

/// Why X_BA is not a valid configuration of `cf` ("" when it is): the CF identified there
/// instead, degenerate contacts, local penetration, overlap (when `check_global`).
std::string InvalidConfigurationReason(const ContactPair& pair, const ContactFormation& cf,
                                       const Eigen::Isometry3d& X_BA, bool check_global);

/// Degrees of freedom of `cf` at X_BA; the free dofs {6,3,3} for the empty CF.
DegreesOfFreedom DofOf(const ContactPair& pair, const ContactFormation& cf,
                       const Eigen::Isometry3d& X_BA);

}  // namespace cfplan::app
