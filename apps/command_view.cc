// `cfplan view SCENARIO [--plan p.json] [--graph g.json] [--samples s.json] --out view.html
//  [--gltf scene.glb]`: one self-contained HTML page (three.js, no server, no network) showing
// the two parts with their element names, a plan as an animation with its CFs, samples as ghosts
// of A and a contact-state graph; and a glTF 2.0 binary of B and A along the plan.

#include <cstdio>
#include <filesystem>
#include <sstream>

#include "cfplan/core/atomic_file.h"
#include "cfplan/core/error.h"
#include "cfplan/core/scenario.h"
#include "cli_common.h"
#include "command_registry.h"
#include "gltf_writer.h"
#include "view_inputs.h"
#include "view_page.h"

namespace cfplan::app {
namespace {

std::string Megabytes(std::size_t bytes) {
  std::ostringstream out;
  out.precision(2);
  out << std::fixed << bytes / 1.0e6 << " MB";
  return out.str();
}

class ViewCommand final : public Command {
 public:
  void Configure(CLI::App& app) override {
    app.add_option("SCENARIO", scenario_path_, "Scenario file (YAML)")->required();
    app.add_option("--plan", plan_path_, "Plan JSON (cfplan plan --out): played as an animation");
    app.add_option("--graph", graph_path_,
                   "Contact-state graph JSON (cfplan graph --out): a 2-D layout, click a CF to "
                   "see A at its seed");
    app.add_option("--samples", samples_path_,
                   "Samples JSON (cfplan sample --out): ghosts of A at the samples");
    app.add_option("--out", out_path_, "HTML output file (self-contained, written atomically)");
    app.add_option("--gltf", gltf_path_,
                   "glTF 2.0 binary output file (.glb): B, and A along the plan as an animation");
    app.add_option("--fps", fps_, "Frames per second of the glTF animation")
        ->capture_default_str()
        ->check(CLI::PositiveNumber);
  }

  int Run(const CommonOptions& common) override {
    CFPLAN_THROW_UNLESS(!out_path_.empty() || !gltf_path_.empty(),
                        "--out: give an HTML output file (--out view.html) and/or --gltf FILE");
    const Scenario scenario = LoadScenario(scenario_path_);
    const ContactPair pair = ScenarioContactPair(scenario);
    // Every input is read and checked before anything is written.
    ViewContent content;
    content.X_BA = scenario.start.X_BA  ? *scenario.start.X_BA
                   : scenario.goal.X_BA ? *scenario.goal.X_BA
                                        : Eigen::Isometry3d::Identity();
    if (!plan_path_.empty()) content.plan = ReadViewPlan(plan_path_, pair);
    if (!graph_path_.empty()) content.graph = ReadViewGraph(graph_path_, pair);
    if (!samples_path_.empty()) content.samples = ReadViewSamples(samples_path_, pair);

    std::string html;
    if (!out_path_.empty()) {
      html = ViewerHtml(ViewerSceneJson(scenario, pair, content), "cfplan view: " + scenario.name);
    }
    std::string glb;
    if (!gltf_path_.empty()) {
      GltfOptions options;
      options.seconds_per_frame = 1.0 / fps_;
      options.units = scenario.units;
      options.name = scenario.name;
      glb = SceneGlb(
          pair, content.plan ? content.plan->frames : std::vector<ViewFrame>{{"", content.X_BA}},
          options);
    }
    WriteOutputs(html, glb);

    std::ostringstream text;
    text << "A: " << pair.moving().num_faces() << " faces, B: " << pair.fixed().num_faces()
         << " faces";
    if (content.plan) text << "; plan: " << content.plan->frames.size() << " frames";
    if (content.graph) text << "; graph: " << content.graph->nodes.size() << " CFs";
    if (content.samples) text << "; samples: " << content.samples->poses.size();
    text << "\n";
    if (!out_path_.empty())
      text << "wrote " << out_path_ << " (" << Megabytes(html.size()) << ")\n";
    if (!gltf_path_.empty())
      text << "wrote " << gltf_path_ << " (" << Megabytes(glb.size()) << ")\n";
    if (!common.quiet) std::fputs(text.str().c_str(), stdout);
    return kExitSuccess;
  }

 private:
  // Writes the HTML and the glTF file (each atomically); when the second fails, a first file
  // that did not exist before is removed again, so that a failed run leaves no new output.
  void WriteOutputs(const std::string& html, const std::string& glb) const {
    const bool html_existed = !out_path_.empty() && std::filesystem::exists(out_path_);
    if (!out_path_.empty()) WriteFileAtomically(out_path_, html);
    try {
      if (!gltf_path_.empty()) WriteFileAtomically(gltf_path_, glb);
    } catch (const InputError&) {
      std::error_code ignored;
      if (!out_path_.empty() && !html_existed) std::filesystem::remove(out_path_, ignored);
      throw;
    }
  }

  std::string scenario_path_;
  std::string plan_path_;
  std::string graph_path_;
  std::string samples_path_;
  std::string out_path_;
  std::string gltf_path_;
  double fps_ = 30.0;
};

}  // namespace
}  // namespace cfplan::app

CFPLAN_REGISTER_COMMAND(
    cfplan::app::ViewCommand, "view",
    "Self-contained HTML viewer of the parts, a plan, a graph, samples; glTF export")
