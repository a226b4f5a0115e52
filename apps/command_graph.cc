// `cfplan graph SCENARIO [--goal-pose P] [--goal-cf CF] [--max-nodes N] [--seed S] [--json]
//  [--out graph.json] [--dot graph.dot] [--graphml graph.graphml]`: the contact-state graph
// grown from a goal CF by divide and merge (DESIGN.md), as JSON, GraphViz DOT and GraphML.

#include <algorithm>
#include <sstream>
#include <vector>

#include "cfplan/core/atomic_file.h"
#include "cfplan/core/error.h"
#include "cfplan/core/identification.h"
#include "cfplan/core/pose.h"
#include "cfplan/core/scenario.h"
#include "cfplan/graph/contact_state_graph.h"
#include "cfplan/graph/graph_goals.h"
#include "cfplan/graph/lmc_discovery.h"
#include "cli_common.h"
#include "command_registry.h"
#include "progress_bar.h"

namespace cfplan::app {
namespace {

nlohmann::json GraphJson(const GraphResult& result) {
  nlohmann::json nodes = nlohmann::json::array();
  for (int i = 0; i < result.graph.num_nodes(); ++i) {
    const CfNode& n = result.graph.nodes()[i];
    nodes.push_back({{"id", i},
                     {"cf", n.cf.ToString()},
                     {"types", n.cf.TypeSummary()},
                     {"dof", DofJson(n.dof)},
                     {"seed", PoseJson(n.seed_X_BA)},
                     {"goal", n.goal}});
  }
  nlohmann::json edges = nlohmann::json::array();
  for (const CfEdge& e : result.graph.edges()) {
    edges.push_back({{"parent", e.parent},
                     {"child", e.child},
                     {"kind", RelaxationKindName(e.kind)},
                     {"from", e.from.ToString()},
                     {"to", e.kind == RelaxationKind::kReplacePc ? e.to.ToString() : ""}});
  }
  return {{"nodes", nodes},
          {"edges", edges},
          {"candidates", result.candidates},
          {"unseeded", result.unseeded},
          {"truncated", result.truncated}};
}

class GraphCommand final : public Command {
 public:
  void Configure(CLI::App& app) override {
    app.add_option("SCENARIO", scenario_path_, "Scenario file (YAML)")->required();
    AddTextOption(app, "--goal-pose", &pose_,
                   "Goal configuration x,y,z,qw,qx,qy,qz in contact (default: the scenario's "
                   "goal.pose)");
    AddTextOption(
        app, "--goal-cf", &cf_,
        "Goal CF; '' is the empty CF, no contact (default: the scenario's goal.cf, else the CF "
        "identified at the goal pose)");
    AddIntegerOption(app, "--lmc-walks", &lmc_walks_,
                     "Guarded-motion walks from the goal pose whose CFs become further goals "
                     "(default: 16 when the goal pose has no contact, else 0)",
                     0)
        ->default_str("auto");
    AddIntegerOption(app, "--max-nodes", &max_nodes_, "Stop growing the graph at this many CFs", 1);
    app.add_option("--dot", dot_path_, "GraphViz DOT output file (written atomically)");
    app.add_option("--graphml", graphml_path_, "GraphML output file (written atomically)");
    AddOutputOptions(app, &output_);
  }

  int Run(const CommonOptions& common) override {
    OutputTransaction outputs;
    StagedFile* out = StageOutput(outputs, output_.out, "--out");
    StagedFile* dot = StageOutput(outputs, dot_path_, "--dot");
    StagedFile* graphml = StageOutput(outputs, graphml_path_, "--graphml");
    const Scenario scenario = LoadScenarioFile(scenario_path_, common);
    const ContactPair pair = ScenarioContactPair(scenario);
    const GoalCf goal = Goal(scenario, pair);
    RandomGenerator rng(common.seed);
    // Goals: the goal CF, and the CFs that guarded motions from the goal reach (always when the
    // goal pose has no contact, e.g. a peg seated in its hole with clearance).
    GraphGoalsOptions goal_options;
    goal_options.lmc_walks = lmc_walks_;
    const GraphGoals found = FindGraphGoals(pair, goal, rng, goal_options);
    const std::vector<GoalCf>& goals = found.goals;
    const int walks = found.walks;
    nlohmann::json lmc_json = nullptr;
    if (walks > 0) {
      lmc_json = {{"walks", walks}, {"motions", found.lmc.motions}, {"kept", found.lmc.kept},
                  {"cfs", nlohmann::json::array()}};
      for (const GoalCf& g : found.lmc.cfs) {
        lmc_json["cfs"].push_back({{"cf", g.cf.ToString()}, {"pose", PoseJson(g.seed_X_BA)}});
      }
    }
    GraphOptions options;
    options.max_nodes = max_nodes_;
    const GraphResult result = [&] {
      // The bar is cleared (destroyed) before any output is written.
      ProgressBar progress("graph: CFs examined", static_cast<int>(goals.size()), common.quiet);
      GraphOptions with_progress = options;
      with_progress.on_progress = [&](int examined, int known) { progress.Update(examined, known); };
      return GenerateContactStateGraph(pair, goals, rng, with_progress);
    }();

    nlohmann::json document = GraphJson(result);
    document["scenario"] = scenario.path;
    document["seed"] = common.seed;
    document["goal"] = {{"cf", goal.cf.ToString()}, {"pose", PoseJson(goal.seed_X_BA)}};
    document["lmc"] = lmc_json;
    if (dot != nullptr) dot->Write(ContactStateGraphToDot(result.graph));
    if (graphml != nullptr) graphml->Write(ContactStateGraphToGraphMl(result.graph));
    std::ostringstream text;
    text << "goal: " << (goal.cf.empty() ? "(no contact)" : goal.cf.ToString()) << " at "
         << PoseText(goal.seed_X_BA) << "\n";
    if (walks > 0) {
      text << "guarded motions from the goal: " << lmc_json["cfs"].size() << " CFs reached ("
           << lmc_json["kept"].get<int>() << " of " << lmc_json["motions"].get<int>()
           << " motions kept, " << walks << " walks)\n";
    }
    text
         << "graph: " << result.graph.num_nodes() << " CFs, " << result.graph.num_edges()
         << " edges (" << result.candidates << " neighbour candidates, " << result.unseeded
         << " without a seed" << (result.truncated ? ", cut at --max-nodes" : "") << ")\n";
    for (int i = 0; i < result.graph.num_nodes(); ++i) {
      const CfNode& n = result.graph.nodes()[i];
      text << "  " << i << "  " << n.cf.TypeSummary() << "  " << n.cf.ToString() << "  dof "
           << DofText(n.dof) << (n.goal ? "  (goal)" : "") << "\n";
    }
    Emit(output_, outputs, out, document, text.str());
    return kExitSuccess;
  }

 private:
  // The goal: --goal-pose or goal.pose, with --goal-cf, goal.cf (for goal.pose) or the CF
  // identified there; a CF in contact must be a valid configuration at the pose.
  GoalCf Goal(const Scenario& scenario, const ContactPair& pair) const {
    GoalCf goal;
    goal.seed_X_BA =
        PoseOption(pose_, "--goal-pose", scenario.goal.X_BA, scenario, "goal.pose", pair);
    std::string source = "its CF";
    if (cf_.given()) {
      goal.cf = CfOption(cf_.text, "--goal-cf", pair);
      source = "--goal-cf";
    } else if (!pose_.given() && scenario.goal.cf) {
      goal.cf = *scenario.goal.cf;
      source = scenario.goal.cf_where;
    } else {
      goal.cf = Identify(pair, goal.seed_X_BA).cf;
    }
    if (goal.cf.empty()) return goal;
    const std::string reason = InvalidConfigurationReason(pair, goal.cf, goal.seed_X_BA, false);
    CFPLAN_THROW_UNLESS(reason.empty(), source, ": the goal pose ", PoseText(goal.seed_X_BA),
                        " is not a valid configuration of '", goal.cf.ToString(), "': ", reason);
    return goal;
  }

  std::string scenario_path_;
  TextOption pose_;
  TextOption cf_;
  int max_nodes_ = 1000;
  int lmc_walks_ = -1;  // -1: automatic
  std::string dot_path_;
  std::string graphml_path_;
  OutputOptions output_;
};

}  // namespace
}  // namespace cfplan::app

CFPLAN_REGISTER_COMMAND(cfplan::app::GraphCommand, "graph",
                        "Contact-state graph from a goal CF (divide and merge), as JSON, DOT, GraphML")
