// Beyond the paper: CFs of three PCs and the projection method (Gauss-Newton onto the contact
// equations, then identification), and globally valid sampling; every sample judged by
// CheckConfiguration.

#include <cmath>

#include <gtest/gtest.h>

#include "cfplan/core/contact_constraints.h"
#include "cfplan/core/identification.h"
#include "cfplan/core/projection.h"
#include "cfplan/core/validity.h"
#include "cfplan/sampling/contact_sampler.h"
#include "test_utilities/model_fixtures.h"
#include "test_utilities/sampling_fixtures.h"

namespace cfplan {
namespace {

using Eigen::Vector3d;
using sampling_testing::MakePose;
using sampling_testing::Rot;

SampleResult SampleAndCheck(const ContactPair& pair, const Eigen::Isometry3d& seed,
                            SampleMethod method, int expected_pcs, bool global = false) {
  SampleOptions request;
  request.cf = Identify(pair, seed).cf;
  EXPECT_EQ(request.cf.size(), expected_pcs) << request.cf.ToString();
  EXPECT_TRUE(CheckConfiguration(pair, request.cf, seed, global).valid) << request.cf.ToString();
  request.seed_X_BA = seed;
  request.count = sampling_testing::SamplingTestCount(3000);
  request.method = method;
  request.globally_valid = global;
  RandomGenerator rng(13);
  SampleResult result = SampleContacts(pair, request, rng);
  EXPECT_EQ(result.status, SampleStatus::kOk) << result.message;
  const sampling_testing::BatchVerdict verdict =
      sampling_testing::CheckBatch(pair, request.cf, result.samples, global);
  EXPECT_EQ(verdict.invalid, 0) << request.cf.ToString() << ": " << verdict.first_failure;
  double spread = 0.0;
  for (const auto& X : result.samples)
    spread = std::max(spread, (X.translation() - seed.translation()).norm());
  EXPECT_GT(spread, 1.0) << request.cf.ToString();
  return result;
}

TEST(SampleContactsProjection, ThreePlanePcsInUChannel) {
  // The cube on the floor of the paper's U-channel, between both walls (gap = side): 3 f-f.
  ContactPair pair(testing::LoadModel("paper/cube.obj"), testing::LoadModel("paper/u_channel.obj"));
  const SampleResult r = SampleAndCheck(
      pair, MakePose(Eigen::Matrix3d::Identity(), Vector3d(30, 40, 30)), SampleMethod::kAuto, 3);
  EXPECT_EQ(r.stats.projection_samples, static_cast<std::int64_t>(r.samples.size()));
}

TEST(SampleContactsProjection, ThreePointPcsInUChannel) {
  // A generically rotated cube touching the floor and both walls of a U-channel whose gap is the
  // cube's width along x: three v-f PCs (3 dofs).
  const Polyhedron cube = testing::LoadModel("paper/cube.obj");
  const Eigen::Matrix3d R =
      Rot(Vector3d::UnitZ(), 20) * Rot(Vector3d::UnitX(), 30) * Rot(Vector3d::UnitY(), 15);
  double lo_x = 1e300, hi_x = -1e300, lo_z = 1e300;
  for (const Vertex& v : cube.vertices()) {
    const Vector3d p = R * v.p_P;
    lo_x = std::min(lo_x, p.x());
    hi_x = std::max(hi_x, p.x());
    lo_z = std::min(lo_z, p.z());
  }
  const double r = 20 + (hi_x - lo_x);
  const Polyhedron u = testing::MakePrism(
      {{0, 0}, {r + 20, 0}, {r + 20, 60}, {r, 60}, {r, 20}, {20, 20}, {20, 60}, {0, 60}}, 80, "u");
  ContactPair pair(cube, u);
  SampleAndCheck(pair, MakePose(R, Vector3d(20 - lo_x, 40, 20 - lo_z)), SampleMethod::kAuto, 3);
}

TEST(SampleContactsProjection, ProjectionMethodOnTwoPointPcs) {
  ContactPair pair(testing::LoadModel("paper/cube.obj"), testing::LoadModel("paper/l_shape.obj"));
  const Eigen::Matrix3d R =
      Rot(Vector3d::UnitZ(), 20) * Rot(Vector3d::UnitX(), 30) * Rot(Vector3d::UnitY(), 15);
  double mx = 1e300, mz = 1e300;
  for (const Vertex& v : pair.moving().vertices()) {
    mx = std::min(mx, (R * v.p_P).x());
    mz = std::min(mz, (R * v.p_P).z());
  }
  const SampleResult r = SampleAndCheck(pair, MakePose(R, Vector3d(20 - mx, 40, 20 - mz)),
                                        SampleMethod::kProjection, 2);
  EXPECT_EQ(r.stats.paper_samples, 0);
}

TEST(SampleContactsProjection, GloballyValidSamplesOnNonConvexParts) {
  // The paper's cube on the L's floor: local validity alone ignores the wall when the cube's
  // neighbourhood does not reach it; with globally_valid every sample is overlap-free.
  ContactPair pair(testing::LoadModel("paper/cube.obj"), testing::LoadModel("paper/l_shape.obj"));
  SampleAndCheck(pair, MakePose(Eigen::Matrix3d::Identity(), Vector3d(50, 40, 30)),
                 SampleMethod::kAuto, 1, /*global=*/true);
}

TEST(ContactConstraintResiduals, VanishOnTheCfAndNotOffIt) {
  ContactPair pair(testing::LoadModel("paper/cube.obj"), testing::LoadModel("paper/l_shape.obj"));
  const Eigen::Isometry3d X = MakePose(Eigen::Matrix3d::Identity(), Vector3d(30, 40, 30));
  const ContactFormation cf = Identify(pair, X).cf;
  ASSERT_EQ(cf.size(), 2);
  EXPECT_LT(ContactConstraintResiduals(pair, cf, X).cwiseAbs().maxCoeff(), 1e-9);
  Eigen::Isometry3d Y = X;
  Y.translation().z() += 1.0;
  EXPECT_GT(ContactConstraintResiduals(pair, cf, Y).cwiseAbs().maxCoeff(), 0.5);
  const std::optional<Eigen::Isometry3d> P = ProjectOntoContactFormation(pair, cf, Y);
  ASSERT_TRUE(P.has_value());
  EXPECT_TRUE(CheckConfiguration(pair, cf, *P).valid);
}

}  // namespace
}  // namespace cfplan
