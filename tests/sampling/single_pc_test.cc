// Validity of the paper's single-PC sampler (Ji & Xiao 2000, §3.1) for all six PC types on the
// paper's cube and L-shape, each sample judged by contact identification (CheckConfiguration).

#include <cmath>

#include <gtest/gtest.h>

#include "cfplan/core/validity.h"
#include "cfplan/sampling/contact_sampler.h"
#include "test_utilities/model_fixtures.h"
#include "test_utilities/sampling_fixtures.h"

namespace cfplan {
namespace {

using Eigen::Vector3d;
using sampling_testing::EdgeAt;
using sampling_testing::FaceAt;
using sampling_testing::MakePose;
using sampling_testing::Rot;
using sampling_testing::VertexAt;

const double kSqrt2 = std::sqrt(2.0);
const double kSqrt3 = std::sqrt(3.0);

class SinglePcTest : public ::testing::Test {
 protected:
  SinglePcTest()
      : pair_(testing::LoadModel("paper/cube.obj"), testing::LoadModel("paper/l_shape.obj")) {}
  const Polyhedron& A() const { return pair_.moving(); }
  const Polyhedron& B() const { return pair_.fixed(); }
  ElementRef Floor() const { return FaceAt(B(), Vector3d::UnitZ(), Vector3d(50, 40, 20)); }

  // Samples `cf` from `seed` and checks every sample independently.
  void ExpectAllValid(const ContactFormation& cf, const Eigen::Isometry3d& seed,
                      SampleStrategy strategy = SampleStrategy::kDirect) {
    ASSERT_TRUE(CheckConfiguration(pair_, cf, seed).valid)
        << "seed of " << cf.ToString() << " is not valid: identified '"
        << CheckConfiguration(pair_, cf, seed).identified.cf.ToString() << "'";
    SampleOptions request;
    request.cf = cf;
    request.seed_X_BA = seed;
    request.count = sampling_testing::SamplingTestCount();
    request.strategy = strategy;
    RandomGenerator rng(42);
    const SampleResult result = SampleContacts(pair_, request, rng);
    ASSERT_EQ(result.status, SampleStatus::kOk) << result.message;
    ASSERT_EQ(static_cast<int>(result.samples.size()), request.count);
    const sampling_testing::BatchVerdict verdict =
        sampling_testing::CheckBatch(pair_, cf, result.samples);
    EXPECT_EQ(verdict.invalid, 0) << cf.ToString() << ": " << verdict.first_failure;
    // The samples move: not all equal to the seed.
    double spread = 0.0;
    for (const auto& X : result.samples)
      spread = std::max(spread, (X.translation() - seed.translation()).norm());
    EXPECT_GT(spread, 1.0) << cf.ToString();
    RecordProperty("rejections", static_cast<int>(result.stats.rejections));
    std::printf("[ stats    ] %s: tries %lld rejections %lld\n", cf.ToString().c_str(),
                static_cast<long long>(result.stats.tries),
                static_cast<long long>(result.stats.rejections));
  }

  ContactPair pair_;
};

TEST_F(SinglePcTest, FaceFace) {
  const ElementRef fa = FaceAt(A(), -Vector3d::UnitZ(), Vector3d(0, 0, -10));
  const ContactFormation cf({{fa, Floor()}});
  ExpectAllValid(cf, MakePose(Eigen::Matrix3d::Identity(), Vector3d(50, 40, 30)));
}

TEST_F(SinglePcTest, EdgeFace) {
  const ElementRef ea = EdgeAt(A(), Vector3d(-10, -10, -10), Vector3d(10, -10, -10));
  const ContactFormation cf({{ea, Floor()}});
  ExpectAllValid(cf, MakePose(Rot(Vector3d::UnitX(), 45), Vector3d(50, 40, 20 + 10 * kSqrt2)));
}

TEST_F(SinglePcTest, VertexFace) {
  const ElementRef va = VertexAt(A(), Vector3d(-10, -10, -10));
  const Vector3d a = Vector3d(-1, -1, -1).normalized(), b(0, 0, -1);
  const Eigen::Matrix3d R =
      Eigen::AngleAxisd(std::acos(a.dot(b)), a.cross(b).normalized()).toRotationMatrix();
  const ContactFormation cf({{va, Floor()}});
  ExpectAllValid(cf, MakePose(R, Vector3d(50, 40, 20 + 10 * kSqrt3)));
}

TEST_F(SinglePcTest, FaceVertex) {
  const ElementRef fa = FaceAt(A(), -Vector3d::UnitZ(), Vector3d(0, 0, -10));
  const ElementRef vb = VertexAt(B(), Vector3d(80, 80, 20));
  const Vector3d up = Vector3d(1, 1, 1).normalized();
  const Eigen::Matrix3d R =
      Eigen::Quaterniond::FromTwoVectors(Vector3d::UnitZ(), up).toRotationMatrix();
  const ContactFormation cf({{fa, vb}});
  ExpectAllValid(cf, MakePose(R, Vector3d(80, 80, 20) - R * Vector3d(0, 0, -10)));
}

TEST_F(SinglePcTest, FaceEdge) {
  const ElementRef fa = FaceAt(A(), -Vector3d::UnitZ(), Vector3d(0, 0, -10));
  const ElementRef eb = EdgeAt(B(), Vector3d(80, 0, 20), Vector3d(80, 80, 20));
  const Eigen::Matrix3d R = Rot(Vector3d::UnitY(), 45);
  const ContactFormation cf({{fa, eb}});
  ExpectAllValid(cf, MakePose(R, Vector3d(80, 40, 20) - R * Vector3d(0, 0, -10)));
}

TEST_F(SinglePcTest, EdgeEdgeCross) {
  const ElementRef ea = EdgeAt(A(), Vector3d(-10, -10, -10), Vector3d(10, -10, -10));
  const ElementRef eb = EdgeAt(B(), Vector3d(80, 0, 20), Vector3d(80, 80, 20));
  const Vector3d d = Vector3d(1, 0, -1).normalized(), n = Vector3d(1, 0, 1).normalized();
  Eigen::Matrix3d E, F;
  const Vector3d e1 = Vector3d::UnitX(), e2 = Vector3d(0, -1, -1).normalized();
  E << e1, e2, e1.cross(e2);
  F << d, -n, d.cross(-n);
  const Eigen::Matrix3d R = F * E.transpose();
  const ContactFormation cf({{ea, eb}});
  ExpectAllValid(cf, MakePose(R, Vector3d(80, 40, 20) - R * Vector3d(0, -10, -10)));
}

}  // namespace
}  // namespace cfplan
