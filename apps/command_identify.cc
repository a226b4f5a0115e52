// `cfplan identify SCENARIO [--pose P]`: the CF at a pose, its PCs, dofs, degenerate contacts and
// whether the pose is locally and globally valid.

#include <sstream>

#include "cfplan/core/identification.h"
#include "cfplan/core/scenario.h"
#include "cfplan/core/validity.h"
#include "cli_common.h"
#include "command_registry.h"

namespace cfplan::app {
namespace {

class IdentifyCommand final : public Command {
 public:
  void Configure(CLI::App& app) override {
    app.add_option("SCENARIO", scenario_path_, "Scenario file (YAML)")->required();
    AddTextOption(app, "--pose", &pose_,
                   "Pose of A in B as x,y,z,qw,qx,qy,qz (default: the scenario's start.pose)");
    AddOutputOptions(app, &output_);
  }

  int Run(const CommonOptions& common) override {
    OutputTransaction outputs;
    StagedFile* out = StageOutput(outputs, output_.out, "--out");
    const Scenario scenario = LoadScenarioFile(scenario_path_, common);
    const ContactPair pair = ScenarioContactPair(scenario);
    const Eigen::Isometry3d X_BA =
        PoseOption(pose_, "--pose", scenario.start.X_BA, scenario, "start.pose", pair);
    const Identification identified = Identify(pair, X_BA);
    const ValidityReport report = CheckConfiguration(pair, identified.cf, X_BA, true);
    const DegreesOfFreedom dof = DofOf(pair, identified.cf, X_BA);

    nlohmann::json document;
    document["scenario"] = scenario.path;
    document["pose"] = PoseJson(X_BA);
    document["cf"] = identified.cf.ToString();
    nlohmann::json pcs = nlohmann::json::array();
    for (const PrincipalContact& pc : identified.cf.pcs()) {
      pcs.push_back(ContactJson(pc.type(), pc.a, pc.b));
    }
    document["pcs"] = pcs;
    document["dof"] = DofJson(dof);
    nlohmann::json degenerate = nlohmann::json::array();
    for (const Contact& c : identified.degenerate) degenerate.push_back(ContactJson(c.type, c.a, c.b));
    document["degenerate"] = degenerate;
    document["locally_valid"] = report.locally_valid;
    document["globally_valid"] = report.globally_valid;

    std::ostringstream text;
    text << "pose: " << PoseText(X_BA) << "\n"
         << "cf: " << (identified.cf.empty() ? "(none: no contact)" : identified.cf.ToString())
         << "\n";
    for (const PrincipalContact& pc : identified.cf.pcs()) {
      text << "  " << ContactTypeName(pc.type()) << "  " << pc.ToString() << "\n";
    }
    text << "dof: " << DofText(dof) << "\n"
         << "degenerate contacts: " << identified.degenerate.size() << "\n";
    for (const Contact& c : identified.degenerate) {
      text << "  " << ContactTypeName(c.type) << "  " << c.ToString() << "\n";
    }
    text << "locally valid: " << (report.locally_valid ? "yes" : "no") << "\n"
         << "globally valid: " << (report.globally_valid ? "yes" : "no") << "\n";
    Emit(output_, outputs, out, document, text.str());
    return kExitSuccess;
  }

 private:
  std::string scenario_path_;
  TextOption pose_;
  OutputOptions output_;
};

}  // namespace
}  // namespace cfplan::app

CFPLAN_REGISTER_COMMAND(cfplan::app::IdentifyCommand, "identify",
                        "Identify the contact formation (CF) at a pose of a scenario")
