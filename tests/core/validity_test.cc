#include "cfplan/core/validity.h"

#include <gtest/gtest.h>

#include "cfplan/core/contact_geometry.h"
#include "test_utilities/contact_fixtures.h"
#include "test_utilities/model_fixtures.h"

namespace cfplan {
namespace {

using V = Eigen::Vector3d;

class CheckConfigurationTest : public ::testing::Test {
 protected:
  CheckConfigurationTest() : pair_(testing::CubeLShapePair()) {
    cases_ = testing::CubeLShapeCases(pair_.moving(), pair_.fixed());
  }
  const testing::ContactCase& Case(const std::string& name) const {
    for (const auto& c : cases_) {
      if (c.name == name) return c;
    }
    ADD_FAILURE() << "no case " << name;
    return cases_.front();
  }
  ContactPair pair_;
  std::vector<testing::ContactCase> cases_;
};

// Every catalogue pose touches without penetrating (see contact_fixtures.cc for the geometry):
// e.g. "f-f floor + f-f wall" is the cube x in [20,40], z in [20,40] resting in the L's concave
// corner, and "e-e-t" touches the L only along its outer edge x = 80, z = 20 (the cube lies in
// x >= 80). Penetration tests that report a crossing here are wrong, not the pose.
TEST_F(CheckConfigurationTest, EveryBuiltPoseIsValidForItsCf) {
  for (const auto& c : cases_) {
    SCOPED_TRACE(c.name);
    const ValidityReport local = CheckConfiguration(pair_, c.cf, c.X_BA);
    EXPECT_TRUE(local.cf_matches);
    EXPECT_TRUE(local.locally_valid);
    // A degenerate contact is another contact holding: such a pose is no valid configuration
    // of its (principal) CF.
    EXPECT_EQ(local.valid, c.degenerate.empty());
    EXPECT_EQ(local.identified.degenerate, c.degenerate);
    EXPECT_FALSE(local.globally_valid);  // not asked
    EXPECT_EQ(local.identified.cf, c.cf);
    const ValidityReport global = CheckConfiguration(pair_, c.cf, c.X_BA, true);
    EXPECT_TRUE(global.globally_valid);
    EXPECT_EQ(global.valid, c.degenerate.empty());
  }
}

TEST_F(CheckConfigurationTest, WrongCfDoesNotMatch) {
  const auto& two = Case("f-f floor + f-f wall");
  const auto& one = Case("f-f floor");
  // Only one of the two plane contacts requested: another PC holds, so not valid.
  const ValidityReport r = CheckConfiguration(pair_, one.cf, two.X_BA);
  EXPECT_FALSE(r.cf_matches);
  EXPECT_FALSE(r.valid);
  EXPECT_TRUE(r.locally_valid);
  EXPECT_EQ(r.identified.cf, two.cf);
  // The two-PC CF at the one-PC pose: the wall contact does not hold.
  const ValidityReport s = CheckConfiguration(pair_, two.cf, one.X_BA);
  EXPECT_FALSE(s.cf_matches);
  EXPECT_FALSE(s.valid);
}

TEST_F(CheckConfigurationTest, PenetrationByTenTolerancesIsFlagged) {
  const double tol = pair_.tolerances().length;
  for (const std::string name : {"f-f floor", "e-f", "v-f"}) {
    SCOPED_TRACE(name);
    const auto& c = Case(name);
    const Eigen::Isometry3d pushed = testing::Shifted(c.X_BA, V(0, 0, -10 * tol));
    const ValidityReport r = CheckConfiguration(pair_, c.cf, pushed, true);
    EXPECT_FALSE(r.identified.cf.Contains(c.cf[0]));
    EXPECT_FALSE(r.cf_matches);
    EXPECT_FALSE(r.locally_valid);
    EXPECT_FALSE(r.globally_valid);
    EXPECT_FALSE(r.valid);
    // Half a tolerance in is still a valid contact.
    const Eigen::Isometry3d grazing = testing::Shifted(c.X_BA, V(0, 0, -0.5 * tol));
    EXPECT_TRUE(CheckConfiguration(pair_, c.cf, grazing, true).valid);
  }
}

TEST_F(CheckConfigurationTest, PushedInAlongTheContactNormalIsLocalPenetration) {
  const double tol = pair_.tolerances().length;
  for (const auto& c : cases_) {
    if (c.cf.size() != 1) continue;
    SCOPED_TRACE(c.name);
    const auto region = TouchingRegion(pair_, c.cf[0], c.X_BA);
    ASSERT_TRUE(region.has_value());
    const ValidityReport in =
        CheckConfiguration(pair_, c.cf, testing::Shifted(c.X_BA, -10 * tol * region->n_B));
    EXPECT_FALSE(in.locally_valid);
    EXPECT_FALSE(in.valid);
    const ValidityReport out =
        CheckConfiguration(pair_, c.cf, testing::Shifted(c.X_BA, 10 * tol * region->n_B));
    EXPECT_TRUE(out.locally_valid);
    EXPECT_FALSE(out.cf_matches);
    EXPECT_FALSE(out.valid);
  }
}

TEST_F(CheckConfigurationTest, CubeSunkIntoTheWallIsNotValid) {
  // Bottom face on the floor, but the cube overlaps the wall by 5.
  const auto& c = Case("f-f floor");
  const Eigen::Isometry3d X =
      testing::PoseTaking(Eigen::Matrix3d::Identity(), V(0, 0, -10), V(25, 40, 20));
  const ValidityReport r = CheckConfiguration(pair_, c.cf, X, true);
  EXPECT_FALSE(r.globally_valid);
  EXPECT_FALSE(r.valid);
}

// The short-circuiting verdict agrees with the full report on valid poses, on wrong CFs, and on
// poses pushed in or lifted off along each axis (local and global checks).
TEST_F(CheckConfigurationTest, IsValidConfigurationAgreesWithTheReport) {
  const double tol = pair_.tolerances().length;
  int valid = 0, invalid = 0;
  for (const auto& c : cases_) {
    for (const auto& other : cases_) {
      for (const V& shift : {V(0, 0, 0), V(0, 0, -10 * tol), V(0, 0, 10 * tol), V(-10 * tol, 0, 0),
                             V(10 * tol, 0, 0), V(0, 0, -3.0)}) {
        const Eigen::Isometry3d X = testing::Shifted(c.X_BA, shift);
        for (const bool global : {false, true}) {
          const bool expected = CheckConfiguration(pair_, other.cf, X, global).valid;
          EXPECT_EQ(IsValidConfiguration(pair_, other.cf, X, global), expected)
              << c.name << " pose, CF of " << other.name << ", shift " << shift.transpose();
          (expected ? valid : invalid)++;
        }
      }
    }
  }
  EXPECT_GT(valid, 0);
  EXPECT_GT(invalid, 0);
}

}  // namespace
}  // namespace cfplan
