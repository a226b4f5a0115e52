// `cfplan graph SCENARIO [--goal-pose P] [--goal-cf CF] [--lmc-walks N] [--max-nodes N]
//  [--max-depth D] [--time-limit S] [--region-box B] [--region-distance D] [-j N] [--seed S]
//  [--stats] [--json] [--out graph.json] [--dot graph.dot] [--graphml graph.graphml]`, and
// `cfplan graph --load graph.json [--stats] [--json]`: the contact-state graph of the scenario's
// task, grown by divide and merge (DESIGN.md) from its goal, start and roots (BuildTaskGraph),
// as JSON, GraphViz DOT and GraphML; or the counts of a graph written before.

#include <cmath>
#include <limits>
#include <sstream>
#include <vector>

#include "cfplan/core/atomic_file.h"
#include "cfplan/core/error.h"
#include "cfplan/core/identification.h"
#include "cfplan/core/number_text.h"
#include "cfplan/core/pose.h"
#include "cfplan/core/scenario.h"
#include "cfplan/graph/graph_stats.h"
#include "cfplan/graph/task_graph.h"
#include "cli_common.h"
#include "command_registry.h"
#include "graph_document.h"
#include "progress_bar.h"

namespace cfplan::app {
namespace {

// "x0,y0,z0,x1,y1,z1" as a box (min corner, max corner), numbers in cfplan's one grammar.
Eigen::AlignedBox3d ParseBox(const std::string& text) {
  std::vector<double> values;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) values.push_back(ParseReal(item, "--region-box"));
  CFPLAN_THROW_UNLESS(values.size() == 6,
                      "--region-box: expected 6 numbers x0,y0,z0,x1,y1,z1, got ", values.size());
  const Eigen::Vector3d lo(values[0], values[1], values[2]), hi(values[3], values[4], values[5]);
  CFPLAN_THROW_UNLESS((lo.array() <= hi.array()).all(), "--region-box: the minimum corner ",
                      lo.transpose(), " exceeds the maximum corner ", hi.transpose());
  return Eigen::AlignedBox3d(lo, hi);
}

class GraphCommand final : public Command {
 public:
  void Configure(CLI::App& app) override {
    app.add_option("SCENARIO", scenario_path_, "Scenario file (YAML); not with --load");
    AddTextOption(app, "--goal-pose", &pose_,
                  "Goal configuration x,y,z,qw,qx,qy,qz, in contact or free (default: the "
                  "scenario's goal.pose)");
    AddTextOption(app, "--goal-cf", &cf_,
                  "Goal CF, which must hold at the goal pose; '' is the empty CF, no contact "
                  "(default: the scenario's goal.cf, else the CF identified there)");
    AddIntegerOption(app, "--lmc-walks", &lmc_walks_,
                     "Guarded-motion walks from each pose of the task (goal, start, roots), whose "
                     "CFs become roots (default: 16 from a pose without contact, 4 in contact)",
                     0)
        ->default_str("auto");
    AddIntegerOption(app, "--max-nodes", &max_nodes_, "Stop growing the graph at this many CFs", 1);
    AddIntegerOption(app, "--max-depth", &max_depth_,
                     "Expand CFs only up to this breadth-first depth (roots: 0)", 0)
        ->default_str("none");
    AddRealOption(app, "--time-limit", &time_limit_,
                  "Wall-clock budget [s] (a graph it cuts depends on the machine)",
                  {0.0, 1e6, true})
        ->default_str("none");
    app.add_option("--region-box", box_text_,
                   "Region of interest: A's origin in the box x0,y0,z0,x1,y1,z1 (B's frame)");
    AddRealOption(app, "--region-distance", &region_distance_,
                  "Region of interest: A's origin within this distance of its start or goal "
                  "position",
                  {0.0, std::numeric_limits<double>::max(), true})
        ->default_str("none");
    AddIntegerOption(
        app, "-j,--threads", &threads_,
        "Worker threads (default 0: every core); the graph is the same for every count", 0, 4096);
    app.add_flag("--stats", stats_,
                 "Print counts by dof and PC type, unseeded candidates by reason and the "
                 "smallest seed margin");
    app.add_option("--load", load_path_, "Read a graph written by --out instead of growing one");
    app.add_option("--dot", dot_path_, "GraphViz DOT output file (written atomically)");
    app.add_option("--graphml", graphml_path_, "GraphML output file (written atomically)");
    AddOutputOptions(app, &output_);
  }

  int Run(const CommonOptions& common) override {
    if (!load_path_.empty()) return RunLoad();
    CFPLAN_THROW_UNLESS(!scenario_path_.empty(), "graph: give a SCENARIO file (or --load)");
    OutputTransaction outputs;
    StagedFile* out = StageOutput(outputs, output_.out, "--out");
    StagedFile* dot = StageOutput(outputs, dot_path_, "--dot");
    StagedFile* graphml = StageOutput(outputs, graphml_path_, "--graphml");
    const Scenario scenario = LoadScenarioFile(scenario_path_, common);
    const ContactPair pair = ScenarioContactPair(scenario);
    const GraphTask task = Task(scenario, pair);
    TaskGraphOptions options;
    options.walks = lmc_walks_;
    options.graph.max_nodes = max_nodes_;
    options.graph.max_depth = max_depth_;
    options.graph.time_limit_seconds = time_limit_;
    options.graph.threads = threads_;
    if (!box_text_.empty()) options.graph.region.box = ParseBox(box_text_);
    options.graph.region.distance = region_distance_;
    RandomGenerator rng(common.seed);
    const TaskGraph built = [&] {
      // The bar is cleared (destroyed) before any output is written.
      ProgressBar progress("graph: CFs examined", 1, common.quiet);
      options.graph.on_progress = [&](int examined, int known) {
        progress.Update(examined, known);
      };
      return BuildTaskGraph(pair, task, rng, options);
    }();
    const GraphResult& result = built.result;

    nlohmann::json document = GraphResultJson(result);
    const nlohmann::json roots = TaskRootsJson(built);
    document["scenario"] = scenario.path;
    document["seed"] = common.seed;
    document["contact_tolerance"] = pair.tolerances().length;
    // Task() guarantees a goal: the first pose walked from.
    document["goal"] = {{"cf", built.walks.front().cf.ToString()},
                        {"pose", PoseJson(task.goal->X_BA)}};
    document["roots"] = roots["roots"];
    document["walks"] = roots["walks"];
    document["lmc"] = nullptr;  // the goal's walks, as earlier versions wrote them
    if (built.walks.front().walks > 0) {
      const nlohmann::json& w = roots["walks"][0];
      document["lmc"] = {
          {"walks", w["walks"]}, {"motions", w["motions"]}, {"kept", w["kept"]}, {"cfs", w["cfs"]}};
    }
    document["bounds"] = {
        {"max_nodes", max_nodes_},
        {"max_depth", max_depth_ >= 0 ? nlohmann::json(max_depth_) : nullptr},
        {"time_limit", time_limit_ > 0.0 ? nlohmann::json(time_limit_) : nullptr},
        {"region_box", box_text_.empty() ? nullptr : nlohmann::json(box_text_)},
        {"region_distance", region_distance_ > 0.0 ? nlohmann::json(region_distance_) : nullptr}};
    const GraphStats stats = SummariseGraph(result, 100.0 * pair.tolerances().length);
    document["stats"] = GraphStatsJson(stats, result);
    if (dot != nullptr) dot->Write(ContactStateGraphToDot(result.graph));
    if (graphml != nullptr) graphml->Write(ContactStateGraphToGraphMl(result.graph));
    Emit(output_, outputs, out, document, Summary(built, stats, pair.tolerances().length));
    return kExitSuccess;
  }

 private:
  // The scenario's task, with the goal given on the command line when it is.
  GraphTask Task(const Scenario& scenario, const ContactPair& pair) const {
    GraphTask task = ScenarioGraphTask(scenario);
    if (pose_.given()) {
      task.goal =
          TaskPose{PoseOption(pose_, "--goal-pose", std::nullopt, scenario, "goal.pose", pair),
                   std::nullopt};
    }
    CFPLAN_THROW_UNLESS(task.goal.has_value(), scenario.path,
                        ": no --goal-pose given and the scenario has no goal.pose");
    if (cf_.given()) {
      task.goal->cf = CfOption(cf_.text, "--goal-cf", pair);
    } else if (pose_.given()) {
      task.goal->cf.reset();
    }
    // A goal in contact must be a valid configuration of its CF (the message says why not).
    const ContactFormation goal_cf =
        task.goal->cf ? *task.goal->cf : Identify(pair, task.goal->X_BA).cf;
    if (!goal_cf.empty()) {
      const std::string reason = InvalidConfigurationReason(pair, goal_cf, task.goal->X_BA, false);
      const std::string where = cf_.given()     ? "--goal-cf"
                                : pose_.given() ? "--goal-pose"
                                : task.goal->cf ? scenario.goal.cf_where
                                                : scenario.path + ": goal.pose";
      CFPLAN_THROW_UNLESS(reason.empty(), where, ": the goal pose ", PoseToText(task.goal->X_BA),
                          " is not a valid configuration of '", goal_cf.ToString(), "': ", reason);
    }
    return task;
  }

  std::string Summary(const TaskGraph& built, const GraphStats& stats, double tol) const {
    const GraphResult& result = built.result;
    std::ostringstream text;
    for (const PoseWalks& w : built.walks) {
      text << w.label << ": " << (w.cf.empty() ? "(no contact)" : w.cf.ToString()) << " at "
           << PoseToText(w.X_BA);
      if (w.walks > 0) {
        text << "; guarded motions from it reached " << w.lmc.cfs.size() << " CFs (" << w.lmc.kept
             << " of " << w.lmc.motions << " motions kept, " << w.walks << " walks)";
      }
      text << "\n";
    }
    text << "graph: " << result.graph.num_nodes() << " CFs, " << result.graph.num_edges()
         << " edges from " << built.roots.size() << " roots (" << result.candidates
         << " relaxation candidates, " << result.unseeded << " without a seed; "
         << result.counters.tighten_steps << " tightenings from " << result.counters.guarded_motions
         << " guarded motions)"
         << (result.truncated ? std::string(", cut by ") + GraphBoundName(result.cut_by) : "")
         << "\n";
    if (stats_) text << GraphStatsText(stats, result, tol);
    for (int i = 0; i < result.graph.num_nodes(); ++i) {
      const CfNode& n = result.graph.nodes()[i];
      text << "  " << i << "  " << n.cf.TypeSummary() << "  " << n.cf.ToString() << "  dof "
           << DofText(n.dof) << (n.goal ? "  (goal)" : "") << "\n";
    }
    return text.str();
  }

  int RunLoad() {
    CFPLAN_THROW_UNLESS(scenario_path_.empty(), "graph: --load reads a graph; give no SCENARIO");
    const LoadedGraph loaded = LoadGraphDocument(load_path_);
    const GraphStats stats = SummariseGraph(loaded.result, 100.0 * loaded.contact_tolerance);
    nlohmann::json document = {{"graph", load_path_},
                               {"stats", GraphStatsJson(stats, loaded.result)}};
    Emit(output_, document,
         load_path_ + ":\n" + GraphStatsText(stats, loaded.result, loaded.contact_tolerance));
    return kExitSuccess;
  }

  std::string scenario_path_;
  TextOption pose_;
  TextOption cf_;
  int max_nodes_ = 1000;
  int max_depth_ = -1;
  double time_limit_ = 0.0;
  std::string box_text_;
  double region_distance_ = 0.0;
  int threads_ = 0;
  int lmc_walks_ = -1;  // -1: automatic
  bool stats_ = false;
  std::string load_path_;
  std::string dot_path_;
  std::string graphml_path_;
  OutputOptions output_;
};

}  // namespace
}  // namespace cfplan::app

CFPLAN_REGISTER_COMMAND(cfplan::app::GraphCommand, "graph",
                        "Contact-state graph of the scenario's task (relax and tighten), as JSON, "
                        "DOT, GraphML; --load --stats: counts of a written graph")
