#include "python_scenario.h"

#include <vector>

#include <pybind11/stl.h>

#include "cfplan/core/dof.h"
#include "cfplan/core/error.h"
#include "cfplan/core/identification.h"
#include "cfplan/core/pose.h"
#include "cfplan/core/random.h"
#include "cfplan/core/validity.h"
#include "cfplan/graph/contact_state_graph.h"
#include "cfplan/graph/task_graph.h"
#include "cfplan/planning/contact_planner.h"
#include "cfplan/planning/scenario_plan_pose.h"
#include "cfplan/sampling/contact_sampler.h"

namespace cfplan::python {
namespace py = pybind11;
namespace {

py::dict DofDict(const DegreesOfFreedom& dof) {
  py::dict d;
  d["total"] = dof.total;
  d["t"] = dof.translational;
  d["r"] = dof.rotational;
  return d;
}

py::dict ContactDict(ContactType type, const ElementRef& a, const ElementRef& b) {
  py::dict d;
  d["type"] = std::string(ContactTypeName(type));
  d["a"] = a.ToString();
  d["b"] = b.ToString();
  return d;
}

py::array_t<double> PosesValue(const std::vector<Eigen::Isometry3d>& poses) {
  py::array_t<double> out({static_cast<py::ssize_t>(poses.size()), py::ssize_t{7}});
  auto view = out.mutable_unchecked<2>();
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const PoseArray values = PoseToArray(poses[i]);
    for (int k = 0; k < 7; ++k) view(i, k) = values[k];
  }
  return out;
}

// A CF text parsed against the parts; `what` prefixes the library's message.
ContactFormation CfArgument(const std::string& text, const ContactPair& pair,
                            const std::string& what) {
  try {
    return ContactFormation::Parse(text, &pair.moving(), &pair.fixed());
  } catch (const InputError& e) {
    throw InputError(what + ": " + e.what());
  }
}

// `value` as a pose, else the scenario state's pose; `option` names the argument.
Eigen::Isometry3d PoseOrState(const py::object& value, const Scenario& scenario,
                              const ScenarioState& state, const char* key, const char* option) {
  if (!value.is_none()) return PoseArgument(value, option);
  CFPLAN_THROW_UNLESS(state.X_BA.has_value(), scenario.path, ": no ", option,
                      " given and the scenario has no ", key, ".pose");
  return *state.X_BA;
}

}  // namespace

Eigen::Isometry3d PoseArgument(const py::handle& value, const std::string& what) {
  std::vector<double> numbers;
  try {
    numbers = py::cast<std::vector<double>>(value);
  } catch (const py::cast_error&) {
    throw InputError(what + ": expected 7 numbers [x, y, z, qw, qx, qy, qz], got " +
                     std::string(py::str(value)));
  }
  CFPLAN_THROW_UNLESS(numbers.size() == 7, what,
                      ": expected 7 numbers [x, y, z, qw, qx, qy, qz], got ", numbers.size());
  PoseArray values{};
  std::copy(numbers.begin(), numbers.end(), values.begin());
  return PoseFromArray(values, what);
}

py::array_t<double> PoseValue(const Eigen::Isometry3d& X) {
  const PoseArray values = PoseToArray(X);
  return py::array_t<double>(7, values.data());
}

PyScenario::PyScenario(Scenario scenario, ContactPair pair)
    : scenario_(std::move(scenario)), pair_(std::move(pair)) {}

std::shared_ptr<PyScenario> PyScenario::Load(const std::string& path) {
  Scenario scenario = LoadScenario(path);
  ContactPair pair = ScenarioContactPair(scenario);
  return std::shared_ptr<PyScenario>(new PyScenario(std::move(scenario), std::move(pair)));
}

py::dict PyScenario::Identify(const py::object& pose) const {
  const Eigen::Isometry3d X_BA = PoseOrState(pose, scenario_, scenario_.start, "start", "pose");
  const Identification identified = cfplan::Identify(pair_, X_BA);
  const ValidityReport report = CheckConfiguration(pair_, identified.cf, X_BA, true);
  py::list pcs, degenerate;
  for (const PrincipalContact& pc : identified.cf.pcs())
    pcs.append(ContactDict(pc.type(), pc.a, pc.b));
  for (const Contact& c : identified.degenerate) degenerate.append(ContactDict(c.type, c.a, c.b));
  py::dict d;
  d["pose"] = PoseValue(X_BA);
  d["cf"] = identified.cf.ToString();
  d["pcs"] = pcs;
  d["dof"] = DofDict(ComputeDof(pair_, identified.cf, X_BA));
  d["degenerate"] = degenerate;
  d["locally_valid"] = report.locally_valid;
  d["globally_valid"] = report.globally_valid;
  return d;
}

py::dict PyScenario::Dof(const std::string& cf, const py::object& pose) const {
  const Eigen::Isometry3d X_BA = PoseArgument(pose, "pose");
  return DofDict(ComputeDof(pair_, CfArgument(cf, pair_, "cf"), X_BA));
}

py::array_t<double> PyScenario::Sample(const SampleArguments& a) const {
  SampleOptions request;
  request.seed_X_BA = PoseOrState(a.seed_pose, scenario_, scenario_.start, "start", "seed_pose");
  if (a.cf) {
    request.cf = CfArgument(*a.cf, pair_, "cf");
  } else {
    request.cf = cfplan::Identify(pair_, request.seed_X_BA).cf;
    CFPLAN_THROW_UNLESS(!request.cf.empty(), "seed_pose: A does not touch B at ",
                        PoseToText(request.seed_X_BA), "; give a seed pose in contact or cf");
  }
  CFPLAN_THROW_UNLESS(a.k > 0.0 && a.k < 1.0, "k: ", a.k, " is not in (0, 1)");
  request.count = a.n;
  request.strategy = ParseSampleStrategy(a.strategy);
  request.measure = ParseSampleMeasure(a.measure);
  request.k = a.k;
  request.max_tries_per_sample = a.max_tries;
  request.globally_valid = a.globally_valid;
  request.verify_direct = !a.unchecked;
  request.method = a.projection ? SampleMethod::kProjection : SampleMethod::kAuto;
  request.chain_length = a.chain_length;
  request.threads = a.threads;
  SampleResult result;
  {
    py::gil_scoped_release release;
    RandomGenerator rng(a.seed);
    result = SampleContacts(pair_, request, rng);
  }
  if (result.status == SampleStatus::kSeedInvalid) throw InputError(result.message);
  if (result.status != SampleStatus::kOk) {
    throw NoSolutionError(std::string("no samples (") + SampleStatusName(result.status) +
                          "): " + result.message);
  }
  return PosesValue(result.samples);
}

py::dict PyScenario::Graph(const GraphArguments& a) const {
  // The task of `cfplan graph`: the scenario's goal (or the one given), start and roots.
  GraphTask task = ScenarioGraphTask(scenario_);
  if (!a.goal_pose.is_none() || !task.goal) {
    task.goal = TaskPose{PoseOrState(a.goal_pose, scenario_, scenario_.goal, "goal", "goal_pose"),
                         std::nullopt};
  }
  if (a.goal_cf) task.goal->cf = CfArgument(*a.goal_cf, pair_, "goal_cf");
  TaskGraphOptions options;
  options.walks = a.lmc_walks;
  options.graph.max_nodes = a.max_nodes;
  TaskGraph built;
  {
    py::gil_scoped_release release;
    RandomGenerator rng(a.seed);
    built = BuildTaskGraph(pair_, task, rng, options);
  }
  const GraphResult& result = built.result;
  py::list nodes, edges, goal_list;
  for (int i = 0; i < result.graph.num_nodes(); ++i) {
    const CfNode& n = result.graph.nodes()[i];
    py::dict node;
    node["id"] = i;
    node["cf"] = n.cf.ToString();
    node["types"] = n.cf.TypeSummary();
    node["dof"] = DofDict(n.dof);
    node["seed"] = PoseValue(n.seed_X_BA);
    node["goal"] = n.goal;
    node["depth"] = n.depth;
    node["margin"] = n.margin;
    nodes.append(node);
  }
  for (const CfEdge& e : result.graph.edges()) {
    py::dict edge;
    edge["parent"] = e.parent.value();
    edge["child"] = e.child.value();
    edge["kind"] = StepKindName(e.kind);
    edge["from"] = e.kind == StepKind::kAdd ? "" : e.from.ToString();
    edge["to"] = e.kind == StepKind::kDrop ? "" : e.to.ToString();
    edges.append(edge);
  }
  for (const GraphRoot& r : built.roots) {
    if (r.roles & kGoalRoot) goal_list.append(r.cf.ToString());
  }
  py::dict d;
  d["nodes"] = nodes;
  d["edges"] = edges;
  d["goals"] = goal_list;
  d["candidates"] = result.candidates;
  d["unseeded"] = result.unseeded;
  d["truncated"] = result.truncated;
  return d;
}

py::dict PyScenario::Plan(const PlanArguments& a) const {
  const auto given = [](const py::object& value, const char* option) {
    return value.is_none() ? std::nullopt
                           : std::optional<Eigen::Isometry3d>(PoseArgument(value, option));
  };
  const Eigen::Isometry3d X_start =
      ScenarioPlanPose(scenario_, pair_, "start", given(a.start_pose, "start_pose"), "start_pose");
  const Eigen::Isometry3d X_goal =
      ScenarioPlanPose(scenario_, pair_, "goal", given(a.goal_pose, "goal_pose"), "goal_pose");
  PlannerOptions options;
  options.compliant = a.compliant.value_or(scenario_.compliant);
  if (a.max_attempts > 0) options.max_attempts = a.max_attempts;
  if (a.time_budget >= 0.0) options.time_budget_seconds = a.time_budget;
  if (a.roadmap_samples > 0) options.roadmap.max_samples = a.roadmap_samples;
  options.roadmap.path.check_global = !a.local;
  options.roadmap.path.resolution = DefaultPathResolution(pair_);
  if (a.resolution > 0.0) {
    options.roadmap.path.resolution.max_translation_step = a.resolution;
    options.roadmap.path.resolution.max_rotation_step =
        a.resolution / PoseMetric(pair_).bounding_radius();
  }
  GrowingGraphOptions graph_options;
  graph_options.graph.max_nodes = a.max_nodes;
  GrowingGraphPlan grown;
  {
    py::gil_scoped_release release;
    RandomGenerator rng(a.seed);
    grown = PlanWithGrowingGraph(pair_, X_start, X_goal, rng, graph_options, options);
  }
  const PlanResult& plan = grown.plan;
  if (!plan.ok()) {
    throw NoSolutionError(std::string("no plan (") + PlanStatusName(plan.status) +
                          "): " + plan.message);
  }
  py::list sequence, cfs;
  std::vector<Eigen::Isometry3d> poses;
  for (const ContactFormation& cf : plan.cf_sequence) sequence.append(cf.ToString());
  for (const PlanWaypoint& w : plan.waypoints) {
    cfs.append(w.cf.ToString());
    poses.push_back(w.X_BA);
  }
  py::dict stats;
  stats["graphs"] = grown.graphs;
  stats["graph_nodes"] = grown.graph.graph.num_nodes();
  stats["graph_edges"] = grown.graph.graph.num_edges();
  stats["attempts"] = plan.stats.attempts;
  stats["roadmap_nodes"] = plan.stats.roadmap_nodes;
  stats["local_paths_checked"] = plan.stats.local_paths_checked;
  py::list path_cfs, segments;
  std::vector<Eigen::Isometry3d> path;
  for (const PlanWaypoint& w : plan.path) {
    path_cfs.append(w.cf.ToString());
    path.push_back(w.X_BA);
  }
  for (const PlanSegment& segment : plan.segments) {
    py::dict piece;
    piece["kind"] = SegmentKindName(segment.kind);
    piece["cf"] = segment.cf.ToString();
    piece["first"] = segment.first;
    piece["last"] = segment.last;
    segments.append(piece);
  }
  py::dict d;
  d["status"] = PlanStatusName(plan.status);
  d["compliant"] = options.compliant;
  d["path_cfs"] = path_cfs;
  d["path"] = PosesValue(path);
  d["segments"] = segments;
  d["cf_sequence"] = sequence;
  d["cfs"] = cfs;
  d["poses"] = PosesValue(poses);
  d["stats"] = stats;
  return d;
}

}  // namespace cfplan::python
