// Uses the installed library through the public headers of core, sampling, graph and planning:
// parses a CF, loads a bundled scenario, identifies its start, samples its CF, plans from start
// to goal; every result is judged by contact identification. Exits 0 when all of it holds.
#include <iostream>
#include <string>

#include "cfplan/core/contact.h"
#include "cfplan/core/identification.h"
#include "cfplan/core/pose.h"
#include "cfplan/core/random.h"
#include "cfplan/core/scenario.h"
#include "cfplan/core/validity.h"
#include "cfplan/core/version.h"
#include "cfplan/graph/contact_state_graph.h"
#include "cfplan/planning/contact_planner.h"
#include "cfplan/sampling/contact_sampler.h"

namespace {

bool Check(bool ok, const std::string& what) {
  std::cout << "consumer: " << what << (ok ? " ok" : " FAILED") << "\n";
  return ok;
}

}  // namespace

int main() {
  bool ok = true;
  const cfplan::ContactFormation parsed = cfplan::ContactFormation::Parse("A.e7-B.f1+A.v3-B.f1");
  const Eigen::Isometry3d X = cfplan::ParsePose("1,2,3,1,0,0,0");
  ok &= Check(parsed.ToString() == "A.v3-B.f1+A.e7-B.f1" && X.translation().y() == 2.0,
              "CF text " + parsed.ToString());
  ok &= Check(std::string(CFPLAN_VERSION) == CONSUMER_PACKAGE_VERSION,
              std::string("version ") + CFPLAN_VERSION);

  // The cube on the L-shape's floor (one f-f contact); the goal is the cube in the corner.
  const cfplan::Scenario scenario =
      cfplan::LoadScenario(std::string(CONSUMER_DATA_DIR) + "/scenarios/cube_on_l.yaml");
  const cfplan::ContactPair pair = cfplan::ScenarioContactPair(scenario);
  const Eigen::Isometry3d X_start = *scenario.start.X_BA;
  const Eigen::Isometry3d X_goal = *scenario.goal.X_BA;
  const cfplan::ContactFormation cf = cfplan::Identify(pair, X_start).cf;
  ok &= Check(cf.size() == 1, "start CF " + cf.ToString());

  cfplan::SampleOptions request;
  request.cf = cf;
  request.seed_X_BA = X_start;
  request.count = 20;
  cfplan::RandomGenerator rng(1);
  const cfplan::SampleResult sampled = cfplan::SampleContacts(pair, request, rng);
  bool samples_valid = sampled.samples.size() == 20;
  for (const Eigen::Isometry3d& X_BA : sampled.samples) {
    samples_valid &= cfplan::CheckConfiguration(pair, cf, X_BA).valid;
  }
  ok &= Check(samples_valid, std::to_string(sampled.samples.size()) + " samples");

  const cfplan::GrowingGraphPlan grown = cfplan::PlanWithGrowingGraph(pair, X_start, X_goal, rng);
  const cfplan::PlanResult& plan = grown.plan;
  // Every waypoint identifies as the CF the plan claims there; the last one is the goal.
  bool plan_valid = plan.ok() && !plan.waypoints.empty() && grown.graph.graph.num_nodes() > 0;
  for (const cfplan::PlanWaypoint& w : plan.waypoints) {
    plan_valid &= cfplan::Identify(pair, w.X_BA).cf == w.cf;
  }
  plan_valid = plan_valid && plan.waypoints.back().X_BA.isApprox(X_goal);
  ok &= Check(plan_valid, "plan of " + std::to_string(plan.waypoints.size()) + " waypoints over " +
                              std::to_string(grown.graph.graph.num_nodes()) + " CFs");
  return ok ? 0 : 1;
}
