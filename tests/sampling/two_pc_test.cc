// Validity of the paper's two-PC sampler (Ji & Xiao 2000, §3.2) for every kind of the paper's
// §2.2 list and Table 1, with Direct Calculation and both hybrid strategies. Every sample is
// judged by contact identification (CheckConfiguration).

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "cfplan/bench/paper_examples.h"
#include "cfplan/core/identification.h"
#include "cfplan/core/validity.h"
#include "cfplan/sampling/contact_sampler.h"
#include "test_utilities/model_fixtures.h"
#include "test_utilities/sampling_fixtures.h"

namespace cfplan {
namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;
using sampling_testing::MakePose;
using sampling_testing::Rot;

const double kSqrt2 = std::sqrt(2.0);

// Translation that puts the lowest point of R*A at `lo` along each axis where lo is finite, and
// at `t` elsewhere.
Vector3d PushTo(const Polyhedron& A, const Eigen::Matrix3d& R, const Vector3d& lo,
                const Vector3d& t) {
  Vector3d out = t;
  for (int i = 0; i < 3; ++i) {
    if (!std::isfinite(lo[i])) continue;
    double m = std::numeric_limits<double>::infinity();
    for (const Vertex& v : A.vertices()) m = std::min(m, (R * v.p_P)[i]);
    out[i] = lo[i] - m;
  }
  return out;
}

const double kFree = std::numeric_limits<double>::quiet_NaN();

// Samples the CF identified at `seed` (which must have the PC types `expected_types`) with each
// strategy and checks every sample.
void ExpectKindSamplesValid(const ContactPair& pair, const Eigen::Isometry3d& seed,
                            const std::string& expected_types, int expected_dof) {
  const ContactFormation cf = Identify(pair, seed).cf;
  ASSERT_EQ(cf.TypeSummary(), expected_types) << "seed CF " << cf.ToString();
  {
    const ValidityReport r = CheckConfiguration(pair, cf, seed);
    ASSERT_TRUE(r.valid) << cf.ToString() << " cf_matches " << r.cf_matches << " locally_valid "
                         << r.locally_valid << " degenerate " << r.identified.degenerate.size();
  }
  (void)expected_dof;
  for (SampleStrategy strategy :
       {SampleStrategy::kDirect, SampleStrategy::kResample, SampleStrategy::kConverge}) {
    SampleOptions request;
    request.cf = cf;
    request.seed_X_BA = seed;
    request.count = sampling_testing::SamplingTestCount() / 3;
    request.strategy = strategy;
    RandomGenerator rng(7);
    const SampleResult result = SampleContacts(pair, request, rng);
    ASSERT_EQ(result.status, SampleStatus::kOk)
        << cf.ToString() << " " << SampleStrategyName(strategy) << ": " << result.message;
    const sampling_testing::BatchVerdict verdict =
        sampling_testing::CheckBatch(pair, cf, result.samples);
    EXPECT_EQ(verdict.invalid, 0) << cf.ToString() << " " << SampleStrategyName(strategy) << ": "
                                  << verdict.first_failure;
    double spread = 0.0;
    for (const auto& X : result.samples)
      spread = std::max(spread, (X.translation() - seed.translation()).norm());
    EXPECT_GT(spread, 0.5) << cf.ToString() << " " << SampleStrategyName(strategy);
    std::printf("[ stats    ] %s %s: tries %lld rejections %lld conv max %d resample max %d\n",
                cf.ToString().c_str(), SampleStrategyName(strategy),
                static_cast<long long>(result.stats.tries),
                static_cast<long long>(result.stats.rejections),
                result.stats.convergent_iterations_max, result.stats.resamplings_max);
  }
}

Polyhedron Cube() { return testing::LoadModel("paper/cube.obj"); }
Polyhedron LShape() { return testing::LoadModel("paper/l_shape.obj"); }

// An L-profile with a slanted wall (x from 30 at the floor to 10 at the top).
Polyhedron SlantedL() {
  return testing::MakePrism({{0, 0}, {80, 0}, {80, 20}, {30, 20}, {10, 80}, {0, 80}}, 80,
                            "slanted_l");
}
// A triangular prism (profile in xz, depth 20 along y) whose apex edge overhangs its base.
Polyhedron Wedge() { return testing::MakePrism({{-10, -10}, {10, -10}, {-15, 10}}, 20, "wedge"); }
// An L-profile whose wall carries a horizontal knife edge at x = 30, z = 30 along y.
Polyhedron KnifeL() {
  return testing::MakePrism(
      {{0, 0}, {80, 0}, {80, 20}, {20, 20}, {20, 26}, {30, 30}, {20, 34}, {20, 80}, {0, 80}}, 80,
      "knife_l");
}
// A U-profile whose inner gap (x in [20, 20 + gap], floor z = 20, walls to z = 60).
Polyhedron UChannel(double gap) {
  const double r = 20 + gap;
  return testing::MakePrism(
      {{0, 0}, {r + 20, 0}, {r + 20, 60}, {r, 60}, {r, 20}, {20, 20}, {20, 60}, {0, 60}}, 80,
      "u_channel");
}

TEST(RandomSample2PC, TwoPlanePcs) {
  ContactPair pair(Cube(), LShape());
  ExpectKindSamplesValid(pair, MakePose(Eigen::Matrix3d::Identity(), Vector3d(30, 40, 30)),
                         "f-f+f-f", 1);
}

TEST(RandomSample2PC, LinePcAndPlanePc) {
  ContactPair pair(Cube(), LShape());
  ExpectKindSamplesValid(
      pair, MakePose(Rot(Vector3d::UnitX(), 45), Vector3d(30, 40, 20 + 10 * kSqrt2)), "e-f+f-f", 1);
}

TEST(RandomSample2PC, TwoParallelLinePcs) {
  ContactPair pair(Cube(), LShape());
  ExpectKindSamplesValid(
      pair, MakePose(Rot(Vector3d::UnitY(), 45), Vector3d(20 + 10 * kSqrt2, 40, 20 + 10 * kSqrt2)),
      "e-f+e-f", 2);
}

TEST(RandomSample2PC, TwoNonParallelLinePcs) {
  // A cube edge along d1 on the floor and a perpendicular edge on the slanted wall.
  const Polyhedron B = SlantedL();
  const Vector3d n_wall = Vector3d(-60, 0, -20).normalized() * -1.0;  // outward normal of the wall
  const Vector3d d1 = Vector3d(std::cos(0.4), std::sin(0.4), 0);
  const Vector3d d2 = d1.cross(n_wall).normalized();
  Eigen::Matrix3d R;
  R << d1, d2, d1.cross(d2);
  ContactPair pair(Cube(), B);
  // Push against the floor (z = 20) and along -n_wall until the wall touches, by projection.
  const Vector3d t = PushTo(pair.moving(), R, Vector3d(kFree, kFree, 20), Vector3d(30, 40, 0));
  Eigen::Isometry3d X = MakePose(R, t);
  // Slide along -x until the lowest point along n_wall reaches the wall plane.
  double m = std::numeric_limits<double>::infinity();
  for (const Vertex& v : pair.moving().vertices()) m = std::min(m, n_wall.dot(X * v.p_P));
  const double wall_offset = n_wall.dot(Vector3d(30, 0, 20));
  X.translation().x() -= (m - wall_offset) / n_wall.x();
  ExpectKindSamplesValid(pair, X, "e-f+e-f", 1);
}

TEST(RandomSample2PC, PointPcAndPlanePc) {
  ContactPair pair(Wedge(), LShape());
  const Eigen::Matrix3d R = Rot(Vector3d::UnitZ(), 30);
  ExpectKindSamplesValid(
      pair, MakePose(R, PushTo(pair.moving(), R, Vector3d(20, kFree, 20), Vector3d(0, 30, 0))),
      "f-f+v-f", 2);
}

TEST(RandomSample2PC, EdgeEdgeCrossAndPlanePc) {
  ContactPair pair(Cube(), KnifeL());
  const Eigen::Matrix3d R = Rot(Vector3d::UnitZ(), 30);
  ExpectKindSamplesValid(
      pair, MakePose(R, PushTo(pair.moving(), R, Vector3d(30, kFree, 20), Vector3d(0, 40, 0))),
      "e-e-c+f-f", 2);
}

TEST(RandomSample2PC, PointPcAndLinePc) {
  ContactPair pair(Cube(), LShape());
  const Eigen::Matrix3d R = Rot(Vector3d::UnitZ(), 20) * Rot(Vector3d::UnitX(), 45);
  ExpectKindSamplesValid(
      pair, MakePose(R, PushTo(pair.moving(), R, Vector3d(20, kFree, 20), Vector3d(0, 40, 0))),
      "e-f+v-f", 3);
}

TEST(RandomSample2PC, TwoPointPcs) {
  ContactPair pair(Cube(), LShape());
  const Eigen::Matrix3d R =
      Rot(Vector3d::UnitZ(), 20) * Rot(Vector3d::UnitX(), 30) * Rot(Vector3d::UnitY(), 15);
  ExpectKindSamplesValid(
      pair, MakePose(R, PushTo(pair.moving(), R, Vector3d(20, kFree, 20), Vector3d(0, 40, 0))),
      "v-f+v-f", 4);
}

TEST(RandomSample2PC, LinePcAndReversedLinePc) {
  // Paper Fig. 11(d): {e-f, f-e}: the bar's end edge on the floor, its face on the wall's top
  // edge; the two contact lines are parallel.
  ContactPair pair(testing::LoadModel("paper/bar.obj"), LShape());
  const Vector2d foot(60, 20), top(20, 80);
  const Vector2d dir = (top - foot).normalized();  // the bar's +x axis in the xz-plane
  // Rotation about y taking +x to (dir.x, 0, dir.y).
  const double theta = std::atan2(-dir.y(), dir.x());
  const Eigen::Matrix3d R = Eigen::AngleAxisd(theta, Vector3d::UnitY()).toRotationMatrix();
  const Vector3d edge_mid_A(-50, 0, 10);  // the end edge of the +z face
  const Vector3d t = Vector3d(foot.x(), 40, foot.y()) - R * edge_mid_A;
  ExpectKindSamplesValid(pair, MakePose(R, t), "e-f+f-e", 2);
}

TEST(RandomSample2PC, ParallelPlanesTwoPointPcs) {
  const Polyhedron A = Cube();
  const Eigen::Matrix3d R =
      Rot(Vector3d::UnitZ(), 20) * Rot(Vector3d::UnitX(), 30) * Rot(Vector3d::UnitY(), 15);
  double lo = 1e9, hi = -1e9;
  for (const Vertex& v : A.vertices()) {
    lo = std::min(lo, (R * v.p_P).x());
    hi = std::max(hi, (R * v.p_P).x());
  }
  ContactPair pair(Cube(), UChannel(hi - lo));
  ExpectKindSamplesValid(
      pair, MakePose(R, PushTo(pair.moving(), R, Vector3d(20, kFree, 35), Vector3d(0, 40, 0))),
      "v-f+v-f", 4);
}

TEST(RandomSample2PC, ParallelPlanesCollinearLinePcs) {
  // The bar on its edge across both wall tops of the paper's U-channel.
  ContactPair pair(testing::LoadModel("paper/bar.obj"), testing::LoadModel("paper/u_channel.obj"));
  ExpectKindSamplesValid(
      pair, MakePose(Rot(Vector3d::UnitX(), 45), Vector3d(30, 40, 60 + 10 * kSqrt2)), "e-f+e-f", 4);
}

TEST(RandomSample2PC, ParallelPlanesOther) {
  // The cube between the two walls of the paper's U-channel (gap = side), off the floor.
  ContactPair pair(Cube(), testing::LoadModel("paper/u_channel.obj"));
  ExpectKindSamplesValid(pair, MakePose(Eigen::Matrix3d::Identity(), Vector3d(30, 40, 40)),
                         "f-f+f-f", 3);
}

}  // namespace
}  // namespace cfplan

namespace cfplan {
namespace {

// Direct Calculation alone (no identification check of its by-construction samples, as in the
// paper: the default) gives only valid samples on every example of the paper's Table 2; so does
// the checked mode (verify_direct), which takes other code paths (no by-construction shortcut).
TEST(SampleContacts, UncheckedDirectSamplesAreValidOnTable2Examples) {
  for (const bool verify : {false, true}) {
    for (const PaperExample& e : PaperTable2Examples(CFPLAN_DATA_DIR)) {
      SampleOptions request;
      request.cf = e.cf;
      request.seed_X_BA = e.seed_X_BA;
      request.count = sampling_testing::SamplingTestCount(3000);
      request.strategy = e.hybrid ? SampleStrategy::kConverge : SampleStrategy::kDirect;
      request.verify_direct = verify;
      RandomGenerator rng(31);
      const SampleResult result = SampleContacts(*e.pair, request, rng);
      ASSERT_EQ(result.status, SampleStatus::kOk) << e.name << ": " << result.message;
      const sampling_testing::BatchVerdict verdict =
          sampling_testing::CheckBatch(*e.pair, e.cf, result.samples);
      EXPECT_EQ(verdict.invalid, 0) << e.name << " " << e.cf.ToString() << " verify " << verify
                                    << ": " << verdict.first_failure;
    }
  }
}

}  // namespace
}  // namespace cfplan
