#include "cfplan/sampling/guarded_motion.h"

#include <gtest/gtest.h>

#include "cfplan/core/error.h"
#include "cfplan/core/identification.h"
#include "cfplan/core/validity.h"
#include "test_utilities/contact_fixtures.h"

namespace cfplan {
namespace {

using V = Eigen::Vector3d;

// The paper's cube (side 20, centred at its origin) and L-shape (floor top z = 20 for x >= 20,
// wall face x = 20).
class GuardedMotionTest : public ::testing::Test {
 protected:
  GuardedMotionTest() : pair_(testing::CubeLShapePair()) {}
  Eigen::Isometry3d At(const V& p) const {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.translation() = p;
    return X;
  }
  ContactFormation Floor() const {
    return ContactFormation({{testing::FaceAt(pair_.moving(), -V::UnitZ(), V(0, 0, -10)),
                              testing::FaceAt(pair_.fixed(), V::UnitZ(), V(50, 40, 20))}});
  }
  ContactPair pair_;
};

// Dropped from 17 above the floor, the cube stops exactly on it: distance from the geometry,
// and identification finds the face-face contact there.
TEST_F(GuardedMotionTest, FallsOntoTheFloor) {
  const std::optional<GuardedStop> stop =
      GuardedTranslation(pair_, ContactFormation(), At(V(50, 40, 47)), -V::UnitZ(), 200.0);
  ASSERT_TRUE(stop.has_value());
  EXPECT_NEAR(stop->distance, 17.0, 1e-9);
  EXPECT_EQ(Identify(pair_, stop->X_BA).cf, Floor());
  EXPECT_TRUE(IsValidConfiguration(pair_, Floor(), stop->X_BA, true));
}

// Upwards nothing is met; a limit shorter than the gap stops nothing either.
TEST_F(GuardedMotionTest, MeetsNothingAwayFromTheParts) {
  EXPECT_FALSE(GuardedTranslation(pair_, ContactFormation(), At(V(50, 40, 47)), V::UnitZ(), 200.0));
  EXPECT_FALSE(GuardedTranslation(pair_, ContactFormation(), At(V(50, 40, 47)), -V::UnitZ(), 16.0));
}

// Sliding on the floor towards the wall keeps the floor contact and stops at the wall: the
// corner CF (two face-face PCs), at the distance from the cube's left face (x = 40) to x = 20.
TEST_F(GuardedMotionTest, SlidesIntoTheCorner) {
  const std::optional<GuardedStop> stop =
      GuardedTranslation(pair_, Floor(), At(V(50, 40, 30)), -V::UnitX(), 200.0);
  ASSERT_TRUE(stop.has_value());
  EXPECT_NEAR(stop->distance, 20.0, 1e-9);
  const ContactFormation corner = Identify(pair_, stop->X_BA).cf;
  EXPECT_EQ(corner.size(), 2);
  EXPECT_TRUE(corner.Contains(Floor().pcs()[0]));
  EXPECT_TRUE(IsValidConfiguration(pair_, corner, stop->X_BA, true));
}

TEST_F(GuardedMotionTest, FreeTranslationDirectionsSpanTheComplementOfTheNormals) {
  EXPECT_EQ(FreeTranslationDirections(pair_, ContactFormation(), At(V(50, 40, 47))).size(), 3u);
  const std::vector<V> floor = FreeTranslationDirections(pair_, Floor(), At(V(50, 40, 30)));
  ASSERT_EQ(floor.size(), 2u);
  EXPECT_NEAR(floor[0].dot(floor[1]), 0.0, 1e-12);
  for (const V& v : floor) {
    EXPECT_NEAR(v.norm(), 1.0, 1e-12);
    EXPECT_NEAR(v.z(), 0.0, 1e-12);  // in the floor's plane
  }
  const Eigen::Isometry3d X_corner = At(V(30, 40, 30));
  const ContactFormation corner = Identify(pair_, X_corner).cf;
  const std::vector<V> line = FreeTranslationDirections(pair_, corner, X_corner);
  ASSERT_EQ(line.size(), 1u);
  EXPECT_NEAR(std::abs(line[0].y()), 1.0, 1e-12);  // along the corner line
}

TEST_F(GuardedMotionTest, BadArgumentsThrow) {
  EXPECT_THROW(GuardedTranslation(pair_, ContactFormation(), At(V(50, 40, 47)), V(0, 0, -2), 10.0),
               InputError);
  EXPECT_THROW(GuardedTranslation(pair_, ContactFormation(), At(V(50, 40, 47)), -V::UnitZ(), 0.0),
               InputError);
}

}  // namespace
}  // namespace cfplan
