// Uses the installed component sampling_ompl: the contact ValidStateSampler draws samples of the
// cube-on-L start CF into OMPL SE3 states; each is judged by CheckConfiguration. Exits 0 when all
// are valid.
#include <iostream>
#include <memory>
#include <string>

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/ValidStateSampler.h>
#include <ompl/base/spaces/SE3StateSpace.h>

#include "cfplan/core/identification.h"
#include "cfplan/core/scenario.h"
#include "cfplan/core/validity.h"
#include "cfplan/sampling/ompl_sampling.h"

namespace ob = ompl::base;

int main() {
  const cfplan::Scenario scenario =
      cfplan::LoadScenario(std::string(CONSUMER_DATA_DIR) + "/scenarios/cube_on_l.yaml");
  const cfplan::ContactPair pair = cfplan::ScenarioContactPair(scenario);
  cfplan::SampleOptions request;
  request.seed_X_BA = *scenario.start.X_BA;
  request.cf = cfplan::Identify(pair, request.seed_X_BA).cf;

  auto space = std::make_shared<ob::SE3StateSpace>();
  ob::RealVectorBounds bounds(3);
  bounds.setLow(-200);
  bounds.setHigh(200);
  space->setBounds(bounds);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker([](const ob::State*) { return true; });
  si->setup();
  const auto sampler = cfplan::MakeContactValidStateSampler(si.get(), pair, request, 1);
  ob::State* state = space->allocState();
  int valid = 0;
  for (int i = 0; i < 20; ++i) {
    if (!sampler->sample(state)) continue;
    const auto* s = state->as<ob::SE3StateSpace::StateType>();
    Eigen::Isometry3d X_BA = Eigen::Isometry3d::Identity();
    X_BA.translation() = Eigen::Vector3d(s->getX(), s->getY(), s->getZ());
    const auto& r = s->rotation();
    X_BA.linear() = Eigen::Quaterniond(r.w, r.x, r.y, r.z).toRotationMatrix();
    if (cfplan::CheckConfiguration(pair, request.cf, X_BA).valid) ++valid;
  }
  space->freeState(state);
  std::cout << "consumer (sampling_ompl): " << valid << " of 20 OMPL samples of "
            << request.cf.ToString() << " valid\n";
  return valid == 20 ? 0 : 1;
}
