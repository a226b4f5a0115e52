// `cfplan dof SCENARIO [--cf CF] [--pose P]`: the degrees of freedom of a CF at a pose.

#include <sstream>

#include "cfplan/core/dof.h"
#include "cfplan/core/error.h"
#include "cfplan/core/identification.h"
#include "cfplan/core/pose.h"
#include "cfplan/core/scenario.h"
#include "cfplan/core/validity.h"
#include "cli_common.h"
#include "command_registry.h"

namespace cfplan::app {
namespace {

class DofCommand final : public Command {
 public:
  void Configure(CLI::App& app) override {
    app.add_option("SCENARIO", scenario_path_, "Scenario file (YAML)")->required();
    AddTextOption(app, "--cf", &cf_,
                  "CF such as A.f0-B.f1+A.e3-B.f2; '' is the empty CF, no contact (default: the "
                  "scenario's start.cf, else the CF identified at the pose)");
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
    ContactFormation cf;
    std::string cf_source;
    if (cf_.given()) {
      cf = CfOption(cf_.text, "--cf", pair);
      cf_source = "--cf";
    } else if (scenario.start.cf) {
      cf = *scenario.start.cf;
      cf_source = "start.cf";
    } else {
      cf = Identify(pair, X_BA).cf;
      cf_source = "identified";
    }
    const DegreesOfFreedom dof = DofOf(pair, cf, X_BA);
    const ValidityReport report = CheckConfiguration(pair, cf, X_BA, false);

    nlohmann::json document;
    document["scenario"] = scenario.path;
    document["pose"] = PoseJson(X_BA);
    document["cf"] = cf.ToString();
    document["cf_source"] = cf_source;
    document["dof"] = DofJson(dof);
    document["identified_cf"] = report.identified.cf.ToString();
    document["cf_matches"] = report.cf_matches;
    document["locally_valid"] = report.locally_valid;

    std::ostringstream text;
    text << "pose: " << PoseToText(X_BA) << "\n"
         << "cf: " << (cf.empty() ? "(none)" : cf.ToString()) << " (" << cf_source << ")\n"
         << "dof: " << DofText(dof) << "\n";
    if (!report.cf_matches) {
      text << "note: the CF identified at this pose is "
           << (report.identified.cf.empty() ? "(none)" : report.identified.cf.ToString()) << "\n";
    }
    Emit(output_, outputs, out, document, text.str());
    return kExitSuccess;
  }

 private:
  std::string scenario_path_;
  TextOption cf_;
  TextOption pose_;
  OutputOptions output_;
};

}  // namespace
}  // namespace cfplan::app

CFPLAN_REGISTER_COMMAND(cfplan::app::DofCommand, "dof",
                        "Degrees of freedom (total, translational, rotational) of a CF at a pose")
