// `cfplan plan SCENARIO [--start-pose P] [--goal-pose P] [--seed S] [--max-nodes N]
//  [--roadmap-samples M] [--resolution R] [--local] --out plan.json [--vrml plan.wrl]`: a contact
// motion from the start to the goal configuration (DESIGN.md, "Planning"): the contact-state
// graph grown from the goal and start CFs, then the two-level planner.

#include <chrono>
#include <cstdio>
#include <limits>
#include <sstream>
#include <vector>

#include "cfplan/core/error.h"
#include "cfplan/core/identification.h"
#include "cfplan/core/number_text.h"
#include "cfplan/core/pose.h"
#include "cfplan/core/scenario.h"
#include "cfplan/planning/contact_planner.h"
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
          {"edges_removed", s.edges_removed},
          {"segments_planned", s.segments_planned},
          {"segments_failed", s.segments_failed},
          {"transitions_tried", s.transitions_tried},
          {"roadmaps", s.roadmaps},
          {"roadmap_nodes", s.roadmap_nodes},
          {"local_paths_checked", s.local_paths_checked},
          {"configurations_checked", s.configurations_checked}};
}

// The plan file's document (see apps/README.md).
nlohmann::json PlanJson(const Scenario& scenario, std::uint64_t seed, const GrowingGraphPlan& grown,
                        const Eigen::Isometry3d& X_start, const Eigen::Isometry3d& X_goal,
                        const PathResolution& resolution, bool global) {
  const PlanResult& plan = grown.plan;
  nlohmann::json cf_sequence = nlohmann::json::array();
  for (const ContactFormation& cf : plan.cf_sequence) cf_sequence.push_back(cf.ToString());
  nlohmann::json waypoints = nlohmann::json::array();
  for (const PlanWaypoint& w : plan.waypoints) {
    waypoints.push_back({{"cf", w.cf.ToString()}, {"pose", PoseJson(w.X_BA)}});
  }
  return {{"scenario", scenario.path},
          {"seed", seed},
          {"status", PlanStatusName(plan.status)},
          {"start", {{"cf", plan.waypoints.front().cf.ToString()}, {"pose", PoseJson(X_start)}}},
          {"goal", {{"cf", plan.waypoints.back().cf.ToString()}, {"pose", PoseJson(X_goal)}}},
          {"resolution",
           {{"max_translation_step", resolution.max_translation_step},
            {"max_rotation_step", resolution.max_rotation_step}}},
          {"global", global},
          {"cf_sequence", cf_sequence},
          {"waypoints", waypoints},
          {"stats", StatsJson(plan.stats, grown.graph, grown.graphs)}};
}

// The summary printed on stdout.
std::string PlanText(const GrowingGraphPlan& grown, const Eigen::Isometry3d& X_start,
                     const Eigen::Isometry3d& X_goal, double seconds) {
  const GraphResult& graph = grown.graph;
  const PlanResult& plan = grown.plan;
  std::ostringstream text;
  const std::string goal_cf = plan.waypoints.back().cf.ToString();
  const std::string start_cf = plan.waypoints.front().cf.ToString();
  text << "start: " << (start_cf.empty() ? "(no contact)" : start_cf) << " at "
       << PoseText(X_start) << "\n"
       << "goal: " << (goal_cf.empty() ? "(no contact)" : goal_cf) << " at " << PoseText(X_goal)
       << "\n"
       << "graph: " << graph.graph.num_nodes() << " CFs, " << graph.graph.num_edges()
       << " edges (graph " << grown.graphs << " of growing size)\n"
       << "plan: " << plan.cf_sequence.size() << " CFs, " << plan.waypoints.size()
       << " waypoints in " << seconds << " s including the graphs (" << plan.stats.attempts
       << " CF sequences searched in the graph, " << plan.stats.roadmap_nodes << " roadmap nodes, "
       << plan.stats.local_paths_checked << " local paths checked)\n";
  for (const ContactFormation& cf : plan.cf_sequence) {
    text << "  " << (cf.empty() ? "free" : cf.TypeSummary()) << "  " << cf.ToString() << "\n";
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
    AddIntegerOption(app, "--max-nodes", &max_nodes_,
                     "Largest contact-state graph (CFs); graphs of 16, 64, ... CFs are tried first",
                     1);
    AddIntegerOption(app, "--roadmap-samples", &roadmap_samples_,
                     "Largest number of samples per CF roadmap", 1);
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
    AddIntegerOption(app, "--vrml-max", &vrml_max_, "Largest number of A instances in the VRML file",
                     1);
  }

  int Run(const CommonOptions& common) override {
    OutputTransaction outputs;
    StagedFile* out = StageOutput(outputs, out_path_, "--out");
    StagedFile* vrml = StageOutput(outputs, vrml_path_, "--vrml");
    const Scenario scenario = LoadScenarioFile(scenario_path_, common);
    const ContactPair pair = ScenarioContactPair(scenario);
    const Eigen::Isometry3d X_start =
        PoseOption(start_, "--start-pose", scenario.start.X_BA, scenario, "start.pose", pair);
    const Eigen::Isometry3d X_goal =
        PoseOption(goal_, "--goal-pose", scenario.goal.X_BA, scenario, "goal.pose", pair);
    CheckStatedCfs(scenario, pair, X_start, X_goal);

    PlannerOptions options;
    options.max_attempts = max_attempts_;
    options.time_budget_seconds = time_budget_;
    options.roadmap.max_samples = roadmap_samples_;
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
    const GrowingGraphPlan grown = PlanWithGrowingGraph(pair, X_start, X_goal, rng, graph_options,
                                                        options);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const PlanResult& plan = grown.plan;

    if (!plan.ok()) {
      std::fprintf(stderr, "cfplan: no plan (%s): %s\n", PlanStatusName(plan.status),
                   plan.message.c_str());
      return kExitNoSolution;
    }
    const PathResolution& resolution = options.roadmap.path.resolution;
    const nlohmann::json document =
        PlanJson(scenario, common.seed, grown, X_start, X_goal, resolution, !local_);
    std::vector<Eigen::Isometry3d> poses;
    for (const PlanWaypoint& w : plan.waypoints) poses.push_back(w.X_BA);
    out->Write(JsonText(document));
    if (vrml != nullptr) {
      std::vector<Eigen::Isometry3d> instances;
      for (std::size_t i : VrmlInstanceIndices(poses.size(), vrml_max_)) instances.push_back(poses[i]);
      vrml->Write(SamplesVrml(pair, instances, poses.size()));
    }
    outputs.Commit();

    const std::string text = PlanText(grown, X_start, X_goal, seconds) + "wrote " + out_path_ +
                             (vrml_path_.empty() ? "" : " and " + vrml_path_) + "\n";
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
                          "' is not a valid configuration at ", s.key, ".pose (", PoseText(s.X),
                          "): ", reason);
    }
  }

  std::string scenario_path_;
  TextOption start_;
  TextOption goal_;
  int max_nodes_ = 1000;
  int roadmap_samples_ = RoadmapOptions{}.max_samples;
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

CFPLAN_REGISTER_COMMAND(cfplan::app::PlanCommand, "plan",
                        "Contact motion from the start to the goal configuration (two-level planner)")
