// `cfplan plan SCENARIO [--start-pose P] [--goal-pose P] [--seed S] [--compliant] [--max-nodes N]
//  [--roadmap-samples M] [--resolution R] [--local] --out plan.json [--vrml plan.wrl]`: a contact
// motion from the start to the goal configuration (DESIGN.md, "Planning"): the contact-state
// graph grown from the goal and start CFs, then the two-level planner. plan.json's fields are
// described in apps/README.md.

#include <chrono>
#include <cstdio>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "cfplan/core/atomic_file.h"
#include "cfplan/core/error.h"
#include "cfplan/core/identification.h"
#include "cfplan/core/number_text.h"
#include "cfplan/core/pose.h"
#include "cfplan/core/scenario.h"
#include "cfplan/planning/contact_planner.h"
#include "cfplan/sampling/contact_sampler.h"
#include "cli_common.h"
#include "command_registry.h"
#include "sample_output.h"

namespace cfplan::app {
namespace {

// Finest --resolution accepted, in units of A's bounding-box diagonal (the default is 0.02): finer
// steps only multiply the configurations checked (1e-300 would ask for ~1e301 steps).
constexpr double kMinResolutionInDiagonals = 1e-4;
// Largest --time-budget [s] (beyond it the budget overflows the clock's nanoseconds).
constexpr double kMaxTimeBudgetSeconds = 1e8;

nlohmann::json StatsJson(const PlanStats& s, const GraphResult& graph, int graphs) {
  return {{"graphs", graphs},
          {"graph_nodes", graph.graph.num_nodes()},
          {"graph_edges", graph.graph.num_edges()},
          {"graph_truncated", graph.truncated},
          {"attempts", s.attempts},
          {"edges_penalised", s.edges_penalised},
          {"segments_planned", s.segments_planned},
          {"segments_failed", s.segments_failed},
          {"transitions_tried", s.transitions_tried},
          {"roadmaps", s.roadmaps},
          {"roadmap_nodes", s.roadmap_nodes},
          {"local_paths_checked", s.local_paths_checked},
          {"configurations_checked", s.configurations_checked}};
}

// Rows of a matrix as lists of 6 numbers.
nlohmann::json RowsJson(const Eigen::Matrix<double, Eigen::Dynamic, 6>& rows) {
  nlohmann::json list = nlohmann::json::array();
  for (Eigen::Index i = 0; i < rows.rows(); ++i) {
    nlohmann::json row = nlohmann::json::array();
    for (int j = 0; j < 6; ++j) row.push_back(rows(i, j));
    list.push_back(row);
  }
  return list;
}

nlohmann::json SegmentJson(const PlanSegment& segment) {
  nlohmann::json json = {{"kind", SegmentKindName(segment.kind)},
                         {"cf", segment.cf.ToString()},
                         {"first", segment.first},
                         {"last", segment.last}};
  if (segment.kind == SegmentKind::kCompliant) {
    const HybridControlDirections& d = segment.directions;
    json["dof"] = DofJson(d.dof);
    json["reference_point"] = {d.o_B.x(), d.o_B.y(), d.o_B.z()};
    json["constrained"] = RowsJson(d.constrained);
    json["constrained_rank"] = d.rank;
    json["free"] = RowsJson(d.free);
  }
  return json;
}

// The plan's part of plan.json: sequence, waypoints, segments, motions without contact, path.
void AddPlanJson(const PlanResult& plan, nlohmann::json* document) {
  nlohmann::json cf_sequence = nlohmann::json::array();
  for (const ContactFormation& cf : plan.cf_sequence) cf_sequence.push_back(cf.ToString());
  nlohmann::json waypoints = nlohmann::json::array();
  for (std::size_t i = 0; i < plan.waypoints.size(); ++i) {
    waypoints.push_back({{"cf", plan.waypoints[i].cf.ToString()},
                         {"pose", PoseJson(plan.waypoints[i].X_BA)},
                         {"path_index", plan.waypoint_indices[i]}});
  }
  nlohmann::json segments = nlohmann::json::array();
  nlohmann::json without_contact = nlohmann::json::array();
  for (std::size_t i = 0; i < plan.segments.size(); ++i) {
    const PlanSegment& segment = plan.segments[i];
    segments.push_back(SegmentJson(segment));
    if (segment.kind != SegmentKind::kCompliant) {
      without_contact.push_back({{"kind", SegmentKindName(segment.kind)},
                                 {"segment", i},
                                 {"first", segment.first},
                                 {"last", segment.last}});
    }
  }
  nlohmann::json path = nlohmann::json::array();
  for (const PlanWaypoint& w : plan.path) {
    path.push_back({{"cf", w.cf.ToString()}, {"pose", PoseJson(w.X_BA)}});
  }
  (*document)["cf_sequence"] = cf_sequence;
  (*document)["waypoints"] = waypoints;
  (*document)["segments"] = segments;
  (*document)["motions_without_contact"] = without_contact;
  (*document)["path"] = path;
}

// The plan file's document (see apps/README.md, plan.json).
nlohmann::json PlanJson(const Scenario& scenario, std::uint64_t seed, const GrowingGraphPlan& grown,
                        const Eigen::Isometry3d& X_start, const Eigen::Isometry3d& X_goal,
                        const PathResolution& resolution, bool compliant, bool global) {
  const PlanResult& plan = grown.plan;
  nlohmann::json document = {
      {"scenario", scenario.path},
      {"seed", seed},
      {"status", PlanStatusName(plan.status)},
      {"compliant", compliant},
      {"start", {{"cf", plan.path.front().cf.ToString()}, {"pose", PoseJson(X_start)}}},
      {"goal", {{"cf", plan.path.back().cf.ToString()}, {"pose", PoseJson(X_goal)}}},
      {"resolution",
       {{"max_translation_step", resolution.max_translation_step},
        {"max_rotation_step", resolution.max_rotation_step}}},
      {"global", global},
      {"stats", StatsJson(plan.stats, grown.graph, grown.graphs)}};
  AddPlanJson(plan, &document);
  return document;
}

// The summary printed on stdout.
std::string PlanText(const GrowingGraphPlan& grown, const Eigen::Isometry3d& X_start,
                     const Eigen::Isometry3d& X_goal, bool compliant, double seconds) {
  const GraphResult& graph = grown.graph;
  const PlanResult& plan = grown.plan;
  std::ostringstream text;
  const std::string goal_cf = plan.path.back().cf.ToString();
  const std::string start_cf = plan.path.front().cf.ToString();
  text << "start: " << (start_cf.empty() ? "(no contact)" : start_cf) << " at "
       << PoseToText(X_start) << "\n"
       << "goal: " << (goal_cf.empty() ? "(no contact)" : goal_cf) << " at " << PoseToText(X_goal)
       << "\n"
       << "graph: " << graph.graph.num_nodes() << " CFs, " << graph.graph.num_edges()
       << " edges (graph " << grown.graphs << " of growing size)\n"
       << "plan" << (compliant ? " (compliant)" : "") << ": " << plan.cf_sequence.size() << " CFs, "
       << plan.waypoints.size() << " waypoints, " << plan.path.size() << " poses in " << seconds
       << " s including the graphs (" << plan.stats.attempts
       << " CF sequences searched in the graph, " << plan.stats.roadmap_nodes << " roadmap nodes, "
       << plan.stats.local_paths_checked << " local paths checked)\n";
  for (const PlanSegment& segment : plan.segments) {
    text << "  " << (segment.cf.empty() ? SegmentKindName(segment.kind) : segment.cf.TypeSummary())
         << "  " << segment.cf.ToString() << " (poses " << segment.first << "-" << segment.last
         << ")\n";
  }
  return text.str();
}

class PlanCommand final : public Command {
 public:
  void Configure(CLI::App& app) override {
    app.add_option("SCENARIO", scenario_path_, "Scenario file (YAML)")->required();
    AddTextOption(app, "--start-pose", &start_,
                  "Start configuration x,y,z,qw,qx,qy,qz, in contact or free (left by a free "
                  "motion) (default: the scenario's start.pose)");
    AddTextOption(app, "--goal-pose", &goal_,
                  "Goal configuration x,y,z,qw,qx,qy,qz, in contact or free (reached by a "
                  "free motion) (default: the scenario's goal.pose)");
    app.add_flag("--compliant", compliant_,
                 "Stay in contact: no free motion but one guarded approach from a start without "
                 "contact and one guarded move to a goal without contact (default: the "
                 "scenario's 'compliant' key, else off)");
    AddRealOption(app, "--pc-change-cost", &pc_change_cost_,
                  "CF-sequence cost of one PC change, x A's bounding radius", {0.0, 1e6});
    AddRealOption(app, "--failure-penalty", &failure_penalty_,
                  "CF-sequence penalty of an edge per failed segment, x A's bounding radius",
                  {0.0, 1e6});
    AddIntegerOption(app, "--max-nodes", &max_nodes_,
                     "Largest contact-state graph (CFs); graphs of 16, 64, ... CFs are tried first",
                     1);
    AddIntegerOption(app, "--roadmap-samples", &roadmap_samples_,
                     "Largest number of samples per CF roadmap", 1);
    app.add_option("--measure", measure_text_,
                   "Sampling measure of the roadmaps: configuration (uniform over each CF's "
                   "translations: reaches faces overhanging a rim) or contact-point (the paper's)")
        ->capture_default_str()
        ->check(CLI::IsMember({"contact-point", "configuration"}));
    AddRealOption(app, "--resolution", &resolution_,
                  "Largest translation step between waypoints [model units] (the rotation step "
                  "is R / A's bounding radius; at least 1e-4 x A's bounding-box diagonal); "
                  "default 0.02 x A's bounding-box diagonal",
                  {0.0, std::numeric_limits<double>::max(), true, false})
        ->default_str("0.02 x diagonal");
    AddIntegerOption(app, "--max-attempts", &max_attempts_, "CF sequences tried before giving up",
                     1);
    AddRealOption(app, "--time-budget", &time_budget_,
                  "Wall-clock budget of the planner [s], 0: none", {0.0, kMaxTimeBudgetSeconds});
    app.add_flag("--local", local_,
                 "Check local validity only (default: no overlap anywhere along the plan)");
    app.add_option("--out", out_path_, "JSON output file (written atomically, only for a plan)")
        ->required();
    app.add_option("--vrml", vrml_path_, "VRML 2.0 output file: B once and A along the plan");
    AddIntegerOption(app, "--vrml-max", &vrml_max_,
                     "Largest number of A instances in the VRML file", 1);
    snap_option_ = AddRealOption(app, "--snap", &snap_,
                                 "Snap the start and goal poses onto the CFs that hold within this "
                                 "distance [model units] first (default: the scenario's snap key, "
                                 "else none)",
                                 {0.0, std::numeric_limits<double>::max(), true, false});
  }

  int Run(const CommonOptions& common) override {
    OutputTransaction outputs;
    StagedFile* out = StageOutput(outputs, out_path_, "--out");
    StagedFile* vrml = StageOutput(outputs, vrml_path_, "--vrml");
    const Scenario scenario = LoadScenarioFile(scenario_path_, common);
    const ContactPair pair = ScenarioContactPair(scenario);
    const double snap = SnapDistance(snap_option_, snap_, scenario);
    const SnappedPose start = SnapPose(
        pair, PoseOption(start_, "--start-pose", scenario.start.X_BA, scenario, "start.pose", pair),
        snap, snap_option_, scenario);
    const SnappedPose goal = SnapPose(
        pair, PoseOption(goal_, "--goal-pose", scenario.goal.X_BA, scenario, "goal.pose", pair),
        snap, snap_option_, scenario);
    const Eigen::Isometry3d& X_start = start.X_BA;
    const Eigen::Isometry3d& X_goal = goal.X_BA;
    CheckStatedCfs(scenario, pair, X_start, X_goal);

    PlannerOptions options;
    options.compliant = compliant_ || scenario.compliant;
    options.cost.pc_change_cost = pc_change_cost_;
    options.cost.failure_penalty = failure_penalty_;
    options.max_attempts = max_attempts_;
    options.time_budget_seconds = time_budget_;
    options.roadmap.max_samples = roadmap_samples_;
    options.roadmap.measure = ParseSampleMeasure(measure_text_);
    options.roadmap.path.check_global = !local_;
    options.roadmap.path.resolution = DefaultPathResolution(pair);
    if (resolution_ > 0.0) {
      const double finest = kMinResolutionInDiagonals * pair.moving().diagonal();
      CFPLAN_THROW_UNLESS(resolution_ >= finest, "--resolution: ", CompactNumber(resolution_),
                          " is finer than ", CompactNumber(kMinResolutionInDiagonals),
                          " x A's bounding-box diagonal (", CompactNumber(finest), ")");
      options.roadmap.path.resolution.max_translation_step = resolution_;
      options.roadmap.path.resolution.max_rotation_step =
          resolution_ / PoseMetric(pair).bounding_radius();
    }
    GrowingGraphOptions graph_options;
    graph_options.graph.max_nodes = max_nodes_;

    RandomGenerator rng(common.seed);
    const auto t0 = std::chrono::steady_clock::now();
    if (!common.quiet) std::fputs("plan: planning over growing contact-state graphs...\n", stderr);
    const GrowingGraphPlan grown =
        PlanWithGrowingGraph(pair, X_start, X_goal, rng, graph_options, options);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const PlanResult& plan = grown.plan;

    if (!plan.ok()) {
      std::fprintf(stderr, "cfplan: no plan (%s): %s\n", PlanStatusName(plan.status),
                   plan.message.c_str());
      return kExitNoSolution;
    }
    const PathResolution& resolution = options.roadmap.path.resolution;
    nlohmann::json document = PlanJson(scenario, common.seed, grown, X_start, X_goal, resolution,
                                       options.compliant, !local_);
    if (snap > 0.0) document["snap"] = {{"start", SnapJson(start)}, {"goal", SnapJson(goal)}};
    out->Write(JsonText(document));
    if (vrml != nullptr) {
      std::vector<Eigen::Isometry3d> instances;
      for (std::size_t i : VrmlInstanceIndices(plan.path.size(), vrml_max_)) {
        instances.push_back(plan.path[i].X_BA);
      }
      vrml->Write(SamplesVrml(pair, instances, plan.path.size()));
    }
    outputs.Commit();

    const std::string snapped =
        snap > 0.0 ? SnapText(start, "start pose: ") + SnapText(goal, "goal pose: ") : "";
    const std::string text =
        snapped + PlanText(grown, X_start, X_goal, options.compliant, seconds) + "wrote " +
        out_path_ + (vrml_path_.empty() ? "" : " and " + vrml_path_) + "\n";
    if (!common.quiet) PrintToStdout(text);
    return kExitSuccess;
  }

 private:
  // A CF the scenario names for its start or goal must hold, validly, at the pose used.
  void CheckStatedCfs(const Scenario& scenario, const ContactPair& pair,
                      const Eigen::Isometry3d& X_start, const Eigen::Isometry3d& X_goal) const {
    const struct {
      const char* key;
      const ScenarioState& state;
      const Eigen::Isometry3d& X;
      bool pose_given;
    } states[] = {{"start", scenario.start, X_start, start_.given()},
                  {"goal", scenario.goal, X_goal, goal_.given()}};
    for (const auto& s : states) {
      if (!s.state.cf || s.pose_given) continue;
      const std::string reason = InvalidConfigurationReason(pair, *s.state.cf, s.X, !local_);
      CFPLAN_THROW_UNLESS(reason.empty(), s.state.cf_where, ": '", s.state.cf->ToString(),
                          "' is not a valid configuration at ", s.key, ".pose (", PoseToText(s.X),
                          "): ", reason);
    }
  }

  std::string scenario_path_;
  double snap_ = 0.0;
  CLI::Option* snap_option_ = nullptr;
  TextOption start_;
  TextOption goal_;
  bool compliant_ = false;
  double pc_change_cost_ = CfSequenceCost{}.pc_change_cost;
  double failure_penalty_ = CfSequenceCost{}.failure_penalty;
  int max_nodes_ = 1000;
  int roadmap_samples_ = RoadmapOptions{}.max_samples;
  std::string measure_text_ = SampleMeasureName(RoadmapOptions{}.measure);
  double resolution_ = 0.0;
  int max_attempts_ = PlannerOptions{}.max_attempts;
  double time_budget_ = PlannerOptions{}.time_budget_seconds;
  bool local_ = false;
  std::string out_path_;
  std::string vrml_path_;
  int vrml_max_ = 100;
};

}  // namespace
}  // namespace cfplan::app

CFPLAN_REGISTER_COMMAND(
    cfplan::app::PlanCommand, "plan",
    "Contact motion from the start to the goal configuration (two-level planner)")
