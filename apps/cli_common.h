#pragma once
// Helpers shared by the commands of the `cfplan` tool: common options, output (stdout, --json,
// --out FILE written atomically) and JSON forms of cfplan values.

#include <string>

#include <CLI/CLI.hpp>
#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "cfplan/core/contact.h"
#include "cfplan/core/dof.h"
#include "cfplan/core/identification.h"
#include "cfplan/core/scenario.h"
#include "command_registry.h"

namespace cfplan::app {

/// Adds `--seed`, `-v/--verbose` and `--quiet` to `app`.
void AddCommonOptions(CLI::App& app, CommonOptions* options);

/// Sets the library logger's level from the common options and logs the seed.
void ApplyCommonOptions(const CommonOptions& options, const std::string& command);

/// Output options of commands that produce a JSON document.
struct OutputOptions {
  /// Print JSON instead of text on stdout.
  bool json = false;
  /// When not empty, also write the JSON document to this file (atomically).
  std::string out;
};

/// Adds `--json` and `--out FILE` to `app`.
void AddOutputOptions(CLI::App& app, OutputOptions* options);

/// Writes `document` to `options.out` (atomically) when given, then prints `document` (with
/// --json) or `text` on stdout. @throws InputError when the file cannot be written.
void Emit(const OutputOptions& options, const nlohmann::json& document, const std::string& text);

/// `[x, y, z, qw, qx, qy, qz]`.
nlohmann::json PoseJson(const Eigen::Isometry3d& X);
/// "x,y,z,qw,qx,qy,qz" with 17 significant digits (round-trips through --pose).
std::string PoseText(const Eigen::Isometry3d& X);
/// `{type, a, b}` of a contact, e.g. `{"type": "f-f", "a": "f3", "b": "f1"}`.
nlohmann::json ContactJson(ContactType type, const ElementRef& a, const ElementRef& b);
/// `{total, t, r}`.
nlohmann::json DofJson(const DegreesOfFreedom& dof);
/// `{3,2,1}` style text: "total 3 (translational 2, rotational 1)".
std::string DofText(const DegreesOfFreedom& dof);

/// The pose given by `--pose` text, or else the scenario's start pose.
/// @throws InputError when neither is given or the text is not a pose.
Eigen::Isometry3d PoseOrStart(const std::string& pose_text, const Scenario& scenario);

/// Degrees of freedom of `cf` at X_BA; the free dofs {6,3,3} for the empty CF.
DegreesOfFreedom DofOf(const ContactPair& pair, const ContactFormation& cf,
                       const Eigen::Isometry3d& X_BA);

}  // namespace cfplan::app
