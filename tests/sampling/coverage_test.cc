// Coverage of the sampler (issue #3, "What must show"): for f-f, the contact point over the face
// and the rotation about the normal are uniform (chi-square); for hybrid two-PC kinds, resampling
// and convergent iteration cover the same ranges (a binned two-sample support test on each
// free variable, with a Kolmogorov-Smirnov test between two resampling chains as the control);
// the same seed gives the same samples.

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "cfplan/core/constants.h"
#include "cfplan/core/contact_geometry.h"
#include "cfplan/core/identification.h"
#include "cfplan/core/validity.h"
#include "cfplan/sampling/contact_sampler.h"
#include "test_utilities/model_fixtures.h"
#include "test_utilities/sampling_fixtures.h"

namespace cfplan {
namespace {

using Eigen::Vector3d;
using sampling_testing::FaceAt;
using sampling_testing::MakePose;
using sampling_testing::Rot;

// Upper 0.1% point of the chi-square distribution with `dof` degrees of freedom
// (Wilson-Hilferty approximation; z = 3.090 for 0.001).
double ChiSquareCritical(int dof) {
  const double z = 3.090;
  const double a = 2.0 / (9.0 * dof);
  return dof * std::pow(1.0 - a + z * std::sqrt(a), 3);
}

double ChiSquare(const std::vector<int>& counts) {
  double total = 0.0;
  for (int c : counts) total += c;
  const double expected = total / counts.size();
  double chi2 = 0.0;
  for (int c : counts) chi2 += (c - expected) * (c - expected) / expected;
  return chi2;
}

// Two-sample Kolmogorov-Smirnov statistic.
double KsStatistic(std::vector<double> a, std::vector<double> b) {
  std::sort(a.begin(), a.end());
  std::sort(b.begin(), b.end());
  std::size_t i = 0, j = 0;
  double d = 0.0;
  while (i < a.size() && j < b.size()) {
    const double x = std::min(a[i], b[j]);
    while (i < a.size() && a[i] <= x) ++i;
    while (j < b.size() && b[j] <= x) ++j;
    d = std::max(d,
                 std::abs(static_cast<double>(i) / a.size() - static_cast<double>(j) / b.size()));
  }
  return d;
}

TEST(SampleContactsCoverage, FaceFaceContactPointAndRotationAreUniform) {
  // The paper's cube on a large plate: no obstacle, so the rotation range is the whole circle.
  ContactPair pair(testing::LoadModel("paper/cube.obj"),
                   testing::MakeBox(Vector3d(200, 200, 20), Vector3d::Zero()));
  const ElementRef fa = FaceAt(pair.moving(), -Vector3d::UnitZ(), Vector3d(0, 0, -10));
  const ElementRef fb = FaceAt(pair.fixed(), Vector3d::UnitZ(), Vector3d(0, 0, 10));
  const PrincipalContact pc{fa, fb};
  SampleOptions request;
  request.cf = ContactFormation({pc});
  request.seed_X_BA = MakePose(Eigen::Matrix3d::Identity(), Vector3d(0, 0, 20));
  // A statistical test keeps its sample size in every build (not reduced under sanitizers).
  request.count = 10000;
  RandomGenerator rng(2024);
  const SampleResult result = SampleContacts(pair, request, rng);
  ASSERT_EQ(result.status, SampleStatus::kOk) << result.message;

  // Contact point: a point drawn uniformly from each sample's overlap polygon (computed by the
  // contact module, not the sampler) is uniform over B's face.
  constexpr int kGrid = 10;
  std::vector<int> cells(kGrid * kGrid, 0);
  constexpr int kAngleBins = 36;
  std::vector<int> angles(kAngleBins, 0);
  RandomGenerator test_rng(99);
  for (const Eigen::Isometry3d& X : result.samples) {
    const std::optional<ContactRegion> region = TouchingRegion(pair, pc, X);
    ASSERT_TRUE(region.has_value());
    const std::vector<Vector3d>& poly = region->points_B;
    ASSERT_GE(poly.size(), 3u);
    std::vector<double> cum;
    double total = 0.0;
    for (std::size_t i = 1; i + 1 < poly.size(); ++i) {
      total += 0.5 * (poly[i] - poly[0]).cross(poly[i + 1] - poly[0]).norm();
      cum.push_back(total);
    }
    const double u = test_rng.Uniform01() * total;
    const std::size_t t = std::min<std::size_t>(
        std::upper_bound(cum.begin(), cum.end(), u) - cum.begin(), cum.size() - 1);
    const double r1 = std::sqrt(test_rng.Uniform01()), r2 = test_rng.Uniform01();
    const Vector3d p = (1 - r1) * poly[0] + r1 * (1 - r2) * poly[t + 1] + r1 * r2 * poly[t + 2];
    const int ix = std::clamp(static_cast<int>((p.x() + 100) / 200 * kGrid), 0, kGrid - 1);
    const int iy = std::clamp(static_cast<int>((p.y() + 100) / 200 * kGrid), 0, kGrid - 1);
    ++cells[iy * kGrid + ix];
    // Rotation about the normal: the angle of A's x axis in B's xy-plane, modulo the cube's
    // quarter-turn symmetry is not needed: the sampler does not know the symmetry.
    const Vector3d x_axis = X.linear().col(0);
    const double angle = std::atan2(x_axis.y(), x_axis.x());
    ++angles[std::clamp(static_cast<int>((angle + kPi) / (2 * kPi) * kAngleBins), 0,
                        kAngleBins - 1)];
  }
  EXPECT_LT(ChiSquare(cells), ChiSquareCritical(kGrid * kGrid - 1));
  EXPECT_LT(ChiSquare(angles), ChiSquareCritical(kAngleBins - 1));
}

// The free variables of a sample: position of A's origin and rotation vector.
std::vector<std::vector<double>> Variables(const std::vector<Eigen::Isometry3d>& samples,
                                           int thin) {
  std::vector<std::vector<double>> vars(6);
  for (std::size_t i = 0; i < samples.size(); i += thin) {
    const Eigen::AngleAxisd aa(samples[i].linear());
    const Vector3d w = aa.axis() * aa.angle();
    for (int k = 0; k < 3; ++k) vars[k].push_back(samples[i].translation()[k]);
    for (int k = 0; k < 3; ++k) vars[3 + k].push_back(w[k]);
  }
  return vars;
}

struct HybridCase {
  const char* name;
  Polyhedron A, B;
  Eigen::Isometry3d seed;
};

// The range of free variable k over every run (vars[run][variable][sample]).
std::pair<double, double> PooledRange(const std::vector<std::vector<std::vector<double>>>& vars,
                                      int k) {
  double lo = vars[0][k].front(), hi = lo;
  for (const auto& run : vars) {
    for (double x : run[k]) {
      lo = std::min(lo, x);
      hi = std::max(hi, x);
    }
  }
  return {lo, hi};
}

// Counts of `v` in `bins` equal bins over [lo, hi].
std::vector<int> Histogram(const std::vector<double>& v, double lo, double hi, int bins) {
  std::vector<int> counts(bins, 0);
  for (double x : v)
    ++counts[std::clamp(static_cast<int>((x - lo) / (hi - lo) * bins), 0, bins - 1)];
  return counts;
}

// Resampling and convergent iteration must cover the same ranges (issue #3). They do not have the
// same density: convergent iteration maps a rejected value t to k t, k^2 t, ..., i.e. towards the
// previous sample, so it lands between the previous sample and the nearest boundary of the valid
// set; the chain piles up near the boundaries (histograms of 16,000 samples: up to ~7x
// resampling's density in an outermost bin of ten, ~20x before the hybrid ranges excluded values
// that are certainly invalid) and a Kolmogorov-Smirnov test of resample vs converge fails on every
// kind with a Y step, while both reach the same extremes (on point+plane, whose X range is now
// nearly the valid set, the two agree even in distribution). What both must share is the
// SUPPORT, tested here per free variable (absolute position of A's origin and rotation vector)
// with a binned two-sample support test:
//  - kBins = 10 equal bins over the pooled range of the three chains;
//  - a chain "fills" a bin when it holds at least kFilled = n / (4 kBins) = 100 of its n = 4000
//    samples there (a quarter of the share of a uniform density); then the other chain must
//    reach that bin (at least one sample). Under a common support and a density ratio of at most
//    ~20, the other chain's expected count there is >= 5 (an empty bin has Poisson probability
//    < 1%), while a chain confined to half the range leaves ~kBins / 2 bins empty that the other
//    fills with up to ~n / kBins = 400 samples each (checked by rejecting, in convergent iteration
//    only, every pose whose x lies beyond the middle of its range, and by halving the hybrid
//    steps' ranges to one side: every hybrid kind then fails).
// Control that the harness is sensitive: two resampling chains with different seeds agree in
// distribution (two-sample KS at the 0.1% level on every fourth sample, which mixes).
// Every sample of every chain is checked with CheckConfiguration.
void ExpectStrategiesAgree(const HybridCase& c) {
  ContactPair pair(c.A, c.B);
  const ContactFormation cf = Identify(pair, c.seed).cf;
  ASSERT_EQ(cf.size(), 2) << c.name << ": " << cf.ToString();
  ASSERT_TRUE(CheckConfiguration(pair, cf, c.seed).valid) << c.name;
  constexpr int n = 4000;  // statistical test: the same sample size in every build
  constexpr int kBins = 10;
  constexpr int kFilled = n / (4 * kBins);
  constexpr int kThin = 4;
  // vars[run][variable][sample]
  std::vector<std::vector<std::vector<double>>> vars;
  // The last run is the projection sampler (beyond the paper: random perturbation projected onto
  // the CF's constraints, judged by identification), an independent reference for the support.
  const std::pair<SampleStrategy, std::uint64_t> runs[] = {{SampleStrategy::kResample, 5},
                                                           {SampleStrategy::kResample, 6},
                                                           {SampleStrategy::kConverge, 5},
                                                           {SampleStrategy::kResample, 7}};
  for (std::size_t run = 0; run < std::size(runs); ++run) {
    const auto& [strategy, seed] = runs[run];
    SampleOptions request;
    request.cf = cf;
    request.seed_X_BA = c.seed;
    request.count = n;
    request.strategy = strategy;
    if (run == 3) request.method = SampleMethod::kProjection;
    RandomGenerator rng(seed);
    const SampleResult result = SampleContacts(pair, request, rng);
    ASSERT_EQ(result.status, SampleStatus::kOk) << c.name << ": " << result.message;
    ASSERT_EQ(result.samples.size(), static_cast<std::size_t>(n));
    const sampling_testing::BatchVerdict verdict =
        sampling_testing::CheckBatch(pair, cf, result.samples);
    EXPECT_EQ(verdict.invalid, 0) << c.name << " " << SampleStrategyName(strategy) << ": "
                                  << verdict.first_failure;
    vars.push_back(Variables(result.samples, 1));
  }
  const char* names[] = {"x", "y", "z", "wx", "wy", "wz"};
  int free_variables = 0;
  for (int k = 0; k < 6; ++k) {
    const auto [lo, hi] = PooledRange(vars, k);
    if (hi - lo < 1e-6 * (std::abs(lo) + std::abs(hi) + 1.0)) continue;  // fixed by the CF
    ++free_variables;
    const std::vector<int> resample = Histogram(vars[0][k], lo, hi, kBins);
    const std::vector<int> converge = Histogram(vars[2][k], lo, hi, kBins);
    for (int b = 0; b < kBins; ++b) {
      const double bin_lo = lo + (hi - lo) * b / kBins, bin_hi = lo + (hi - lo) * (b + 1) / kBins;
      EXPECT_FALSE(resample[b] >= kFilled && converge[b] == 0)
          << c.name << " " << names[k] << " in [" << bin_lo << ", " << bin_hi
          << "]: resampling has " << resample[b] << " samples, convergent iteration none";
      EXPECT_FALSE(converge[b] >= kFilled && resample[b] == 0)
          << c.name << " " << names[k] << " in [" << bin_lo << ", " << bin_hi
          << "]: convergent iteration has " << converge[b] << " samples, resampling none";
      // What the independent projection sampler fills, both paper strategies reach (the
      // projection chain mixes more slowly, so the converse is not asked).
      const std::vector<int> projection = Histogram(vars[3][k], lo, hi, kBins);
      EXPECT_FALSE(projection[b] >= kFilled && (resample[b] == 0 || converge[b] == 0))
          << c.name << " " << names[k] << " in [" << bin_lo << ", " << bin_hi
          << "]: projection has " << projection[b] << " samples, resampling " << resample[b]
          << ", convergent iteration " << converge[b];
    }
    // Control: two resampling chains with different seeds agree in distribution.
    std::vector<double> a, b;
    for (std::size_t i = 0; i < vars[0][k].size(); i += kThin) a.push_back(vars[0][k][i]);
    for (std::size_t i = 0; i < vars[1][k].size(); i += kThin) b.push_back(vars[1][k][i]);
    const double critical = 1.949 * std::sqrt(2.0 / a.size());
    EXPECT_LT(KsStatistic(a, b), critical)
        << c.name << " " << cf.ToString() << ": two resampling chains differ in " << names[k];
  }
  EXPECT_GE(free_variables, 2) << c.name;
}

Polyhedron Cube() { return testing::LoadModel("paper/cube.obj"); }
Polyhedron LShape() { return testing::LoadModel("paper/l_shape.obj"); }

Vector3d PushTo(const Polyhedron& A, const Eigen::Matrix3d& R, double x_lo, double z_lo, double y) {
  double mx = 1e300, mz = 1e300;
  for (const Vertex& v : A.vertices()) {
    mx = std::min(mx, (R * v.p_P).x());
    mz = std::min(mz, (R * v.p_P).z());
  }
  return Vector3d(x_lo - mx, y, z_lo - mz);
}

// The two-PC cases of the coverage tests (cube or wedge against the L-shape).
HybridCase TwoParallelLinesCase() {
  const double s = 10 * std::sqrt(2.0);
  return {"two parallel lines (Y)", Cube(), LShape(),
          MakePose(Rot(Vector3d::UnitY(), 45), Vector3d(20 + s, 40, 20 + s))};
}

HybridCase PointLineCase() {
  const Eigen::Matrix3d R = Rot(Vector3d::UnitZ(), 20) * Rot(Vector3d::UnitX(), 45);
  return {"point+line (X, Y)", Cube(), LShape(), MakePose(R, PushTo(Cube(), R, 20, 20, 40))};
}

HybridCase TwoPointsCase() {
  const Eigen::Matrix3d R =
      Rot(Vector3d::UnitZ(), 20) * Rot(Vector3d::UnitX(), 30) * Rot(Vector3d::UnitY(), 15);
  return {"two points (X, Y, Z)", Cube(), LShape(), MakePose(R, PushTo(Cube(), R, 20, 20, 40))};
}

HybridCase PointPlaneCase() {
  const Polyhedron wedge = testing::MakePrism({{-10, -10}, {10, -10}, {-15, 10}}, 20, "wedge");
  const Eigen::Matrix3d R = Rot(Vector3d::UnitZ(), 30);
  return {"point+plane (X)", wedge, LShape(), MakePose(R, PushTo(wedge, R, 20, 20, 30))};
}

TEST(SampleContactsCoverage, HybridStrategiesAgreeTwoParallelLines) {
  ExpectStrategiesAgree(TwoParallelLinesCase());
}

TEST(SampleContactsCoverage, HybridStrategiesAgreePointLine) {
  ExpectStrategiesAgree(PointLineCase());
}

TEST(SampleContactsCoverage, HybridStrategiesAgreeTwoPoints) {
  ExpectStrategiesAgree(TwoPointsCase());
}

TEST(SampleContactsCoverage, HybridStrategiesAgreePointPlane) {
  ExpectStrategiesAgree(PointPlaneCase());
}

// Direct Calculation reaches every region of the CF that the independent projection sampler
// fills (the binned support test of ExpectStrategiesAgree, one direction), e.g. contact regions
// that overhang the end of a face; every sample checked.
void ExpectDirectCoversProjection(const HybridCase& c,
                                  SampleMeasure measure = SampleMeasure::kContactPoint) {
  ContactPair pair(c.A, c.B);
  const ContactFormation cf = Identify(pair, c.seed).cf;
  ASSERT_GE(cf.size(), 1) << c.name;
  ASSERT_LE(cf.size(), 2) << c.name << ": " << cf.ToString();
  constexpr int n = 4000;
  constexpr int kBins = 10;
  constexpr int kFilled = n / (4 * kBins);
  std::vector<std::vector<std::vector<double>>> vars;
  for (const SampleMethod method : {SampleMethod::kAuto, SampleMethod::kProjection}) {
    SampleOptions request;
    request.cf = cf;
    request.seed_X_BA = c.seed;
    request.count = n;
    request.strategy = SampleStrategy::kDirect;
    request.method = method;
    request.measure = measure;
    // The paper's method as the paper runs it: samples valid by construction unchecked inside
    // the sampler (every one is judged below).
    request.verify_direct = false;
    RandomGenerator rng(11);
    const SampleResult result = SampleContacts(pair, request, rng);
    ASSERT_EQ(result.status, SampleStatus::kOk) << c.name << ": " << result.message;
    const sampling_testing::BatchVerdict verdict =
        sampling_testing::CheckBatch(pair, cf, result.samples);
    EXPECT_EQ(verdict.invalid, 0) << c.name << ": " << verdict.first_failure;
    vars.push_back(Variables(result.samples, 1));
  }
  const char* names[] = {"x", "y", "z", "wx", "wy", "wz"};
  for (int k = 0; k < 6; ++k) {
    const auto [lo, hi] = PooledRange(vars, k);
    if (hi - lo < 1e-6 * (std::abs(lo) + std::abs(hi) + 1.0)) continue;  // fixed by the CF
    const std::vector<int> direct = Histogram(vars[0][k], lo, hi, kBins);
    const std::vector<int> projection = Histogram(vars[1][k], lo, hi, kBins);
    for (int b = 0; b < kBins; ++b) {
      EXPECT_FALSE(projection[b] >= kFilled && direct[b] == 0)
          << c.name << " " << names[k] << " in [" << lo + (hi - lo) * b / kBins << ", "
          << lo + (hi - lo) * (b + 1) / kBins << "]: projection has " << projection[b]
          << " samples, direct calculation none";
    }
  }
}

TEST(SampleContactsCoverage, DirectCoversProjectionTwoPlanes) {
  ExpectDirectCoversProjection({"two planes (corner)", Cube(), LShape(),
                                MakePose(Eigen::Matrix3d::Identity(), Vector3d(30, 40, 30))});
}

TEST(SampleContactsCoverage, DirectCoversProjectionTwoParallelLines) {
  ExpectDirectCoversProjection(TwoParallelLinesCase());
}

TEST(SampleContactsCoverage, DirectCoversProjectionPointPlane) {
  ExpectDirectCoversProjection(PointPlaneCase());
}

TEST(SampleContactsCoverage, DirectCoversProjectionPointLine) {
  ExpectDirectCoversProjection(PointLineCase());
}

TEST(SampleContactsCoverage, DirectCoversProjectionTwoPoints) {
  ExpectDirectCoversProjection(TwoPointsCase());
}

// Under the paper's measure (SampleMeasure::kContactPoint) direct calculation does not cover
// this CF: with the cube overhanging the L's front end next to the wall (centre x in [15, 23],
// y < 0, turned so that its corner clears the wall) the projection sampler puts ~4% of its 4000
// samples there, all valid, and direct calculation none of 40,000 (closest centre x = 23.9):
// trans_1PC's uniform pair of contact points weights a configuration by its overlap area, which
// is small there. The configuration measure draws the translation uniformly over those that keep
// the faces overlapping, and covers it (the contact-point measure fails this test: "x in [15.3,
// 23.1]: projection has 156 samples, direct calculation none").
TEST(SampleContactsCoverage, DirectCoversProjectionFaceOnFloorUnderTheConfigurationMeasure) {
  ExpectDirectCoversProjection({"f-f (floor)", Cube(), LShape(),
                                MakePose(Eigen::Matrix3d::Identity(), Vector3d(50, 40, 30))},
                               SampleMeasure::kConfiguration);
}

TEST(SampleContactsCoverage, TheConfigurationMeasureReachesSmallOverlapsMoreOften) {
  // The cube flat on the L's floor: the fraction of samples whose bottom face overlaps the floor
  // by less than a quarter of its area (the footprint's overlap with the floor's polygon, an
  // independent computation), under each measure (measured: 0.039 and 0.096).
  ContactPair pair(Cube(), LShape());
  const Eigen::Isometry3d seed = MakePose(Eigen::Matrix3d::Identity(), Vector3d(50, 40, 30));
  const ContactFormation cf = Identify(pair, seed).cf;
  ASSERT_EQ(cf.size(), 1);
  std::vector<double> small_fraction;
  for (const SampleMeasure measure :
       {SampleMeasure::kContactPoint, SampleMeasure::kConfiguration}) {
    SampleOptions request;
    request.cf = cf;
    request.seed_X_BA = seed;
    request.count = 2000;
    request.measure = measure;
    RandomGenerator rng(5);
    const SampleResult result = SampleContacts(pair, request, rng);
    ASSERT_EQ(result.status, SampleStatus::kOk) << result.message;
    const sampling_testing::BatchVerdict verdict =
        sampling_testing::CheckBatch(pair, cf, result.samples);
    EXPECT_EQ(verdict.invalid, 0) << verdict.first_failure;
    int small = 0;
    for (const Eigen::Isometry3d& X : result.samples) {
      if (sampling_testing::FootprintOverlapFraction(pair, cf, X) < 0.25) ++small;
    }
    small_fraction.push_back(static_cast<double>(small) / result.samples.size());
  }
  EXPECT_GT(small_fraction[1], 2.0 * small_fraction[0])
      << "contact-point " << small_fraction[0] << ", configuration " << small_fraction[1];
}

TEST(SampleContactsCoverage, DirectCoversProjectionEdgeOnFloor) {
  ExpectDirectCoversProjection(
      {"e-f (floor)", Cube(), LShape(),
       MakePose(Rot(Vector3d::UnitX(), 45), Vector3d(50, 40, 20 + 10 * std::sqrt(2.0)))});
}

TEST(SampleContactsCoverage, SameSeedSameSamples) {
  ContactPair pair(Cube(), LShape());
  const Eigen::Matrix3d R = Rot(Vector3d::UnitZ(), 20) * Rot(Vector3d::UnitX(), 45);
  SampleOptions request;
  request.seed_X_BA = MakePose(R, PushTo(pair.moving(), R, 20, 20, 40));
  request.cf = Identify(pair, request.seed_X_BA).cf;
  request.count = 500;
  request.strategy = SampleStrategy::kConverge;
  RandomGenerator rng1(77), rng2(77), rng3(78);
  const SampleResult a = SampleContacts(pair, request, rng1);
  const SampleResult b = SampleContacts(pair, request, rng2);
  const SampleResult c = SampleContacts(pair, request, rng3);
  ASSERT_EQ(a.samples.size(), b.samples.size());
  for (std::size_t i = 0; i < a.samples.size(); ++i)
    ASSERT_EQ(a.samples[i].matrix(), b.samples[i].matrix()) << "sample " << i;
  EXPECT_EQ(a.stats.tries, b.stats.tries);
  EXPECT_NE(a.samples.back().matrix(), c.samples.back().matrix());
}

}  // namespace
}  // namespace cfplan
