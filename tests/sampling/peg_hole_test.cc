// Validity of the sampler on the real peg/hole meshes of data/ (AGH square peg, Isaac Gym
// Factory 8 mm peg), through the bundled scenarios: every sample judged by CheckConfiguration.

#include <gtest/gtest.h>

#include "cfplan/core/identification.h"
#include "cfplan/core/scenario.h"
#include "cfplan/core/validity.h"
#include "cfplan/sampling/contact_sampler.h"
#include "test_utilities/sampling_fixtures.h"

namespace cfplan {
namespace {

void ExpectScenarioSamplesValid(const std::string& name, const Eigen::Vector3d& shift,
                                int expected_pcs) {
  const Scenario scenario = LoadScenario(std::string(CFPLAN_DATA_DIR) + "/scenarios/" + name);
  const ContactPair pair = ScenarioContactPair(scenario);
  ASSERT_TRUE(scenario.start.X_BA.has_value());
  Eigen::Isometry3d seed = *scenario.start.X_BA;
  seed.translation() += shift;
  const ContactFormation cf = Identify(pair, seed).cf;
  ASSERT_EQ(cf.size(), expected_pcs) << name << ": " << cf.ToString();
  ASSERT_TRUE(CheckConfiguration(pair, cf, seed).valid) << name << ": " << cf.ToString();
  SampleOptions request;
  request.cf = cf;
  request.seed_X_BA = seed;
  request.count = sampling_testing::SamplingTestCount();
  RandomGenerator rng(11);
  const SampleResult result = SampleContacts(pair, request, rng);
  ASSERT_EQ(result.status, SampleStatus::kOk) << result.message;
  const sampling_testing::BatchVerdict verdict =
      sampling_testing::CheckBatch(pair, cf, result.samples);
  EXPECT_EQ(verdict.invalid, 0) << name << " " << cf.ToString() << ": " << verdict.first_failure;
  std::printf("[ stats    ] %s %s: tries %lld rejections %lld\n", name.c_str(),
              cf.ToString().c_str(), static_cast<long long>(result.stats.tries),
              static_cast<long long>(result.stats.rejections));
}

TEST(SampleContactsPegHole, AghSquarePegOnHoleWall) {
  ExpectScenarioSamplesValid("agh_4gon.yaml", Eigen::Vector3d::Zero(), 1);
}

TEST(SampleContactsPegHole, AghSquarePegInHoleCorner) {
  // Shifted by the clearance along y as well: against two walls ({f-f, f-f}, 1 dof). The
  // clearance is 14.4957 - 14.1421 = 0.3536 as printed in the STL files (the start pose's x).
  ExpectScenarioSamplesValid("agh_4gon.yaml", Eigen::Vector3d(0, 0.3536, 0), 2);
}

TEST(SampleContactsPegHole, FactoryPegOnHoleWall) {
  ExpectScenarioSamplesValid("factory_8mm.yaml", Eigen::Vector3d::Zero(), 1);
}

}  // namespace
}  // namespace cfplan
