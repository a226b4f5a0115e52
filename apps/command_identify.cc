// `cfplan identify SCENARIO [--pose P] [--snap D]`: the CF at a pose, its PCs, dofs, degenerate
// contacts, whether the pose is locally and globally valid, and the penetration when A and B
// overlap; with --snap, the pose first moved onto the CF it almost has.

#include <limits>
#include <optional>
#include <sstream>

#include "cfplan/core/error.h"
#include "cfplan/core/identification.h"
#include "cfplan/core/penetration.h"
#include "cfplan/core/pose.h"
#include "cfplan/core/scenario.h"
#include "cfplan/core/snap.h"
#include "cfplan/core/validity.h"
#include "cli_common.h"
#include "command_registry.h"

namespace cfplan::app {
namespace {

std::string ElementName(const char* part, ElementRef e) {
  return !e.is_valid() ? std::string(part) : std::string(part) + "." + e.ToString();
}

nlohmann::json PenetrationJson(const ContactPair& pair, const std::optional<Penetration>& p) {
  if (!p) return nullptr;
  return {{"depth", p->depth},
          {"depth_in_contact_tolerances", p->depth / pair.tolerances().length},
          {"a", ElementName("A", p->a)},
          {"b", ElementName("B", p->b)},
          {"point", {p->p_B.x(), p->p_B.y(), p->p_B.z()}}};
}

std::string PenetrationText(const ContactPair& pair, const std::optional<Penetration>& p) {
  if (!p) return "none";
  std::ostringstream out;
  out << ElementName("A", p->a) << " and " << ElementName("B", p->b) << " overlap by " << p->depth
      << " (" << p->depth / pair.tolerances().length << " contact tolerances) at (" << p->p_B.x()
      << ", " << p->p_B.y() << ", " << p->p_B.z() << ")";
  return out.str();
}

class IdentifyCommand final : public Command {
 public:
  void Configure(CLI::App& app) override {
    app.add_option("SCENARIO", scenario_path_, "Scenario file (YAML)")->required();
    AddTextOption(app, "--pose", &pose_,
                  "Pose of A in B as x,y,z,qw,qx,qy,qz (default: the scenario's start.pose)");
    snap_option_ = AddRealOption(app, "--snap", &snap_,
                                 "Move the pose onto the CF that holds within this distance "
                                 "[model units] first, and print how far it moved (default: "
                                 "the scenario's snap key, else none)",
                                 {0.0, std::numeric_limits<double>::max(), true, false});
    AddOutputOptions(app, &output_);
  }

  int Run(const CommonOptions& common) override {
    OutputTransaction outputs;
    StagedFile* out = StageOutput(outputs, output_.out, "--out");
    const Scenario scenario = LoadScenarioFile(scenario_path_, common);
    const ContactPair pair = ScenarioContactPair(scenario);
    const Eigen::Isometry3d X_given =
        PoseOption(pose_, "--pose", scenario.start.X_BA, scenario, "start.pose", pair);
    const SnappedPose pose = SnapPose(pair, X_given, SnapDistance(snap_option_, snap_, scenario),
                                      snap_option_, scenario);
    const Eigen::Isometry3d& X_BA = pose.X_BA;
    const Identification identified = Identify(pair, X_BA);
    const std::optional<Penetration> penetration = FindPenetration(pair, X_BA);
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
    for (const Contact& c : identified.degenerate)
      degenerate.push_back(ContactJson(c.type, c.a, c.b));
    document["degenerate"] = degenerate;
    document["locally_valid"] = report.locally_valid;
    document["globally_valid"] = report.globally_valid;
    document["penetration"] = PenetrationJson(pair, penetration);
    if (pose.distance > 0.0) document["snap"] = SnapJson(pose);

    std::ostringstream text;
    if (pose.distance > 0.0) text << SnapText(pose, "");
    text << "pose: " << PoseToText(X_BA) << "\n"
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
         << "globally valid: " << (report.globally_valid ? "yes" : "no") << "\n"
         << "penetration: " << PenetrationText(pair, penetration) << "\n";
    Emit(output_, outputs, out, document, text.str());
    return kExitSuccess;
  }

 private:
  std::string scenario_path_;
  TextOption pose_;
  double snap_ = 0.0;
  CLI::Option* snap_option_ = nullptr;
  OutputOptions output_;
};

}  // namespace
}  // namespace cfplan::app

CFPLAN_REGISTER_COMMAND(cfplan::app::IdentifyCommand, "identify",
                        "Identify the contact formation (CF) at a pose of a scenario")
