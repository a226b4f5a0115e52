// `import cfplan`: Python bindings of the cfplan library (pybind11). Thin: each method calls the
// library functions the matching CLI command calls (apps/python/python_scenario.h).

#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "cfplan/core/error.h"
#include "python_scenario.h"

namespace py = pybind11;
using cfplan::python::GraphArguments;
using cfplan::python::PlanArguments;
using cfplan::python::PyScenario;
using cfplan::python::SampleArguments;

namespace {

py::object OptionalPose(const std::optional<Eigen::Isometry3d>& X) {
  return X ? py::object(cfplan::python::PoseValue(*X)) : py::object(py::none());
}

py::dict PartSummary(const cfplan::Polyhedron& P) {
  py::dict d;
  d["name"] = P.name();
  d["vertices"] = P.num_vertices();
  d["edges"] = P.num_edges();
  d["faces"] = P.num_faces();
  return d;
}

void BindScenario(py::module_& m) {
  py::class_<PyScenario, std::shared_ptr<PyScenario>> scenario(
      m, "Scenario",
      "A scenario file with its two parts imported (what every cfplan command reads).");
  scenario
      .def_static("load", &PyScenario::Load, py::arg("path"),
                  "Loads a scenario file (YAML) and imports its meshes; raises InputError naming "
                  "the file, line and key.")
      .def_property_readonly("name", [](const PyScenario& s) { return s.scenario().name; })
      .def_property_readonly("path", [](const PyScenario& s) { return s.scenario().path; })
      .def_property_readonly("units", [](const PyScenario& s) { return s.scenario().units; })
      .def_property_readonly(
          "start_pose", [](const PyScenario& s) { return OptionalPose(s.scenario().start.X_BA); })
      .def_property_readonly(
          "goal_pose", [](const PyScenario& s) { return OptionalPose(s.scenario().goal.X_BA); })
      .def_property_readonly("moving",
                             [](const PyScenario& s) { return PartSummary(s.pair().moving()); })
      .def_property_readonly("fixed",
                             [](const PyScenario& s) { return PartSummary(s.pair().fixed()); })
      .def("identify", &PyScenario::Identify, py::arg("pose") = py::none(),
           "The CF at a pose (default: the scenario's start pose), as `cfplan identify --json`: "
           "dict with cf, pcs, dof, degenerate, locally_valid, globally_valid, pose.")
      .def("dof", &PyScenario::Dof, py::arg("cf"), py::arg("pose"),
           "Degrees of freedom {total, t, r} of the CF (text) at the pose.")
      .def(
          "sample",
          [](const PyScenario& s, int n, std::uint64_t seed, py::object seed_pose,
             std::optional<std::string> cf, std::string strategy, double k, int max_tries,
             bool projection, bool globally_valid, bool unchecked, std::string measure,
             int chain_length, int threads) {
            SampleArguments a;
            a.n = n;
            a.seed = seed;
            a.seed_pose = std::move(seed_pose);
            a.cf = std::move(cf);
            a.strategy = std::move(strategy);
            a.k = k;
            a.max_tries = max_tries;
            a.projection = projection;
            a.globally_valid = globally_valid;
            a.unchecked = unchecked;
            a.measure = std::move(measure);
            a.chain_length = chain_length;
            a.threads = threads;
            return s.Sample(a);
          },
          py::kw_only(), py::arg("n"), py::arg("seed") = 0, py::arg("seed_pose") = py::none(),
          py::arg("cf") = py::none(), py::arg("strategy") = "direct", py::arg("k") = 0.5,
          py::arg("max_tries") = 1000, py::arg("projection") = false,
          py::arg("globally_valid") = false, py::arg("unchecked") = false,
          py::arg("measure") = "contact-point", py::arg("chain_length") = 64,
          py::arg("threads") = 1,
          "n random configurations of a CF (Ji & Xiao 2000) as a numpy array of shape (n, 7), "
          "as `cfplan sample`: cf defaults to the CF at seed_pose (default: the start pose); "
          "chains of chain_length samples (0: one chain) drawn on `threads` threads (0: every "
          "core), the same samples for every thread count.")
      .def(
          "graph",
          [](const PyScenario& s, py::object goal_pose, std::optional<std::string> goal_cf,
             int max_nodes, std::optional<int> lmc_walks, std::uint64_t seed) {
            GraphArguments a;
            a.goal_pose = std::move(goal_pose);
            a.goal_cf = std::move(goal_cf);
            a.max_nodes = max_nodes;
            a.lmc_walks = lmc_walks.value_or(-1);
            a.seed = seed;
            return s.Graph(a);
          },
          py::kw_only(), py::arg("goal_pose") = py::none(), py::arg("goal_cf") = py::none(),
          py::arg("max_nodes") = 1000, py::arg("lmc_walks") = py::none(), py::arg("seed") = 0,
          "The contact-state graph grown from the goal CF, as `cfplan graph`: dict with nodes "
          "({id, cf, types, dof, seed, goal}), edges ({parent, child, kind, from, to}), goals, "
          "candidates, unseeded, truncated.")
      .def(
          "plan",
          [](const PyScenario& s, py::object start_pose, py::object goal_pose, std::uint64_t seed,
             int max_nodes, std::optional<int> roadmap_samples, std::optional<double> resolution,
             std::optional<int> max_attempts, std::optional<double> time_budget, bool local,
             std::optional<bool> compliant) {
            PlanArguments a;
            a.start_pose = std::move(start_pose);
            a.goal_pose = std::move(goal_pose);
            a.seed = seed;
            a.max_nodes = max_nodes;
            a.roadmap_samples = roadmap_samples.value_or(-1);
            a.resolution = resolution.value_or(0.0);
            a.max_attempts = max_attempts.value_or(-1);
            a.time_budget = time_budget.value_or(-1.0);
            a.local = local;
            a.compliant = compliant;
            return s.Plan(a);
          },
          py::kw_only(), py::arg("start_pose") = py::none(), py::arg("goal_pose") = py::none(),
          py::arg("seed") = 0, py::arg("max_nodes") = 1000, py::arg("roadmap_samples") = py::none(),
          py::arg("resolution") = py::none(), py::arg("max_attempts") = py::none(),
          py::arg("time_budget") = py::none(), py::arg("local") = false,
          py::arg("compliant") = py::none(),
          "A contact motion from the start to the goal pose, as `cfplan plan` (compliant: stay in "
          "contact; None: the scenario's 'compliant' key): dict with status, compliant, "
          "cf_sequence, cfs and poses (numpy (m, 7)) of the waypoints, path_cfs and path (numpy "
          "(k, 7)) of the dense path, segments ({kind, cf, first, last} into the path), stats; "
          "raises NoSolutionError when no plan is found.");
}

}  // namespace

PYBIND11_MODULE(cfplan, m) {
  m.doc() =
      "cfplan: contact-motion planning between two rigid polyhedra (Ji & Xiao 2000). "
      "Poses are [x, y, z, qw, qx, qy, qz], CFs the canonical text 'A.v3-B.f1+A.e7-B.f1'.";
  static py::exception<cfplan::InputError> input_error(m, "InputError", PyExc_ValueError);
  static py::exception<cfplan::python::NoSolutionError> no_solution(m, "NoSolutionError",
                                                                    PyExc_RuntimeError);
  // (By value: pybind11 takes a plain function pointer of this signature.)
  // NOLINTNEXTLINE(performance-unnecessary-value-param)
  py::register_exception_translator([](std::exception_ptr error) {
    try {
      if (error) std::rethrow_exception(error);
    } catch (const cfplan::InputError& e) {
      input_error(e.what());
    } catch (const cfplan::python::NoSolutionError& e) {
      no_solution(e.what());
    }
  });
  BindScenario(m);
}
