// The OMPL integration: the ValidStateSampler adapter draws valid contact samples into SE3 states,
// and the ProjectedStateSpace baseline reports counters consistent with identification.

#include <gtest/gtest.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/ValidStateSampler.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE3StateSpace.h>

#include "cfplan/bench/ompl_projected_sampling.h"
#include "cfplan/bench/paper_examples.h"
#include "cfplan/core/validity.h"
#include "cfplan/sampling/ompl_sampling.h"
#include "test_utilities/expect.h"

namespace cfplan {
namespace {

namespace ob = ompl::base;

Eigen::Isometry3d PoseOfState(const ob::State* state) {
  const auto* s = state->as<ob::SE3StateSpace::StateType>();
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(s->getX(), s->getY(), s->getZ());
  const auto& r = s->rotation();
  X.linear() = Eigen::Quaterniond(r.w, r.x, r.y, r.z).toRotationMatrix();
  return X;
}

TEST(MakeContactValidStateSampler, DrawsValidContactSamplesIntoSe3States) {
  const std::vector<PaperExample> examples = PaperTable2Examples(CFPLAN_DATA_DIR);
  const PaperExample& e = examples[8];  // {v-f, e-f}
  ASSERT_EQ(e.name, "{v-f, e-f}");
  auto space = std::make_shared<ob::SE3StateSpace>();
  ob::RealVectorBounds bounds(3);
  bounds.setLow(-200);
  bounds.setHigh(200);
  space->setBounds(bounds);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker([](const ob::State*) { return true; });
  si->setup();
  SampleOptions request;
  request.cf = e.cf;
  request.seed_X_BA = e.seed_X_BA;
  auto sampler = MakeContactValidStateSampler(si.get(), *e.pair, request, 3);
  ob::State* state = space->allocState();
  ob::State* near = space->allocState();
  Eigen::Isometry3d previous = e.seed_X_BA;
  int moved = 0;
  for (int i = 0; i < 200; ++i) {
    ASSERT_TRUE(sampler->sample(state));
    const Eigen::Isometry3d X = PoseOfState(state);
    EXPECT_TRUE(CheckConfiguration(*e.pair, e.cf, X).valid) << "sample " << i;
    if ((X.translation() - previous.translation()).norm() > 1e-6) ++moved;
    previous = X;
  }
  EXPECT_GT(moved, 150);
  space->copyState(near, state);
  ASSERT_TRUE(sampler->sampleNear(state, near, 1.0));
  EXPECT_TRUE(CheckConfiguration(*e.pair, e.cf, PoseOfState(state)).valid);
  space->freeState(state);
  space->freeState(near);
}

TEST(MakeContactValidStateSampler, RejectsOtherStateSpaces) {
  auto space = std::make_shared<ob::RealVectorStateSpace>(3);
  space->setBounds(-1, 1);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  const std::vector<PaperExample> examples = PaperTable2Examples(CFPLAN_DATA_DIR);
  SampleOptions request;
  request.cf = examples[0].cf;
  CFPLAN_EXPECT_THROWS_MESSAGE(
      MakeContactValidStateSampler(si.get(), *examples[0].pair, request, 1), "SE3StateSpace");
}

TEST(SampleWithOmplProjectedStateSpace, CountersAreConsistent) {
  const std::vector<PaperExample> examples = PaperTable2Examples(CFPLAN_DATA_DIR);
  const PaperExample& e = examples[0];  // {f-f}
  const OmplProjectedSampling o =
      SampleWithOmplProjectedStateSpace(*e.pair, e.cf, e.seed_X_BA, 100, 1);
  EXPECT_EQ(o.samples, 100);
  EXPECT_LE(o.valid, o.projected);
  EXPECT_LE(o.projected, o.samples);
  EXPECT_GT(o.projected, 0);
  EXPECT_EQ(o.codimension, 4);  // three f-f equations and the unit quaternion
}

}  // namespace
}  // namespace cfplan
