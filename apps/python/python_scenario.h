#pragma once
// The Python bindings' Scenario: a loaded scenario file and its two parts, with the operations
// the CLI commands offer (identify, dof, sample, graph, plan) calling the same library functions.
// Results are Python values (dicts, lists, numpy arrays); errors are InputError (bad input, the
// CLI's exit code 2) and NoSolutionError (exit code 3) with the CLI's messages.

#include <optional>
#include <stdexcept>
#include <string>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include "cfplan/core/contact_pair.h"
#include "cfplan/core/scenario.h"

namespace cfplan::python {

/// Raised (as cfplan.NoSolutionError) when the input is fine but nothing was found.
class NoSolutionError : public std::runtime_error {
 public:
  explicit NoSolutionError(const std::string& message) : std::runtime_error(message) {}
};

/// Options of Scenario.sample, as `cfplan sample` takes them.
struct SampleArguments {
  int n = 100;
  std::uint64_t seed = 0;
  pybind11::object seed_pose = pybind11::none();
  std::optional<std::string> cf;
  std::string strategy = "direct";
  double k = 0.5;
  int max_tries = 1000;
  bool projection = false;
  bool globally_valid = false;
  bool unchecked = false;
  std::string measure = "contact-point";  // or "configuration" (SampleMeasure)
  int chain_length = 64;                  // SampleOptions::chain_length
  int threads = 1;                        // SampleOptions::threads
};

/// Options of Scenario.graph, as `cfplan graph` takes them.
struct GraphArguments {
  pybind11::object goal_pose = pybind11::none();
  std::optional<std::string> goal_cf;
  int max_nodes = 1000;
  int lmc_walks = -1;
  std::uint64_t seed = 0;
};

/// Options of Scenario.plan, as `cfplan plan` takes them.
struct PlanArguments {
  pybind11::object start_pose = pybind11::none();
  pybind11::object goal_pose = pybind11::none();
  std::uint64_t seed = 0;
  int max_nodes = 1000;
  int roadmap_samples = -1;  // -1: the library's default
  double resolution = 0.0;   // 0: the library's default
  int max_attempts = -1;
  double time_budget = -1.0;
  bool local = false;
  std::optional<bool> compliant;  // none: the scenario's `compliant` key
};

/// A scenario file with its parts imported (what every CLI command starts from).
class PyScenario {
 public:
  /// LoadScenario + ScenarioContactPair. @throws InputError naming the file, line and key.
  static std::shared_ptr<PyScenario> Load(const std::string& path);

  const Scenario& scenario() const { return scenario_; }
  const ContactPair& pair() const { return pair_; }

  /// `cfplan identify --json`'s document as a dict: cf, pcs, dof, degenerate, locally_valid,
  /// globally_valid, pose.
  pybind11::dict Identify(const pybind11::object& pose) const;
  /// `{total, t, r}` of `cf` at `pose`.
  pybind11::dict Dof(const std::string& cf, const pybind11::object& pose) const;
  /// Samples as a numpy array of shape (n, 7).
  pybind11::array_t<double> Sample(const SampleArguments& arguments) const;
  /// The contact-state graph: {nodes, edges, goals, candidates, unseeded, truncated}.
  pybind11::dict Graph(const GraphArguments& arguments) const;
  /// A plan: {status, cf_sequence, cfs, poses (m, 7), stats}.
  pybind11::dict Plan(const PlanArguments& arguments) const;

 private:
  PyScenario(Scenario scenario, ContactPair pair);
  Scenario scenario_;
  ContactPair pair_;
};

/// A pose from 7 numbers (a list, tuple or numpy array). @throws InputError naming `what`.
Eigen::Isometry3d PoseArgument(const pybind11::handle& value, const std::string& what);
/// [x, y, z, qw, qx, qy, qz] as a numpy array.
pybind11::array_t<double> PoseValue(const Eigen::Isometry3d& X);

}  // namespace cfplan::python
