#include "cfplan/core/pose.h"

#include <cmath>

#include <gtest/gtest.h>

#include "cfplan/core/constants.h"
#include "test_utilities/expect.h"

namespace cfplan {
namespace {

TEST(ParsePose, ReadsTranslationAndQuaternion) {
  const Eigen::Isometry3d X = ParsePose("1,2,3,0.7071067811865476,0,0,0.7071067811865476");
  EXPECT_TRUE(testing::MatricesNear(X.translation(), Eigen::Vector3d(1, 2, 3), 0));
  // 90 degrees about z maps x to y.
  EXPECT_TRUE(testing::MatricesNear(X.linear() * Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(),
                                    1e-15));
  EXPECT_TRUE(IsRigidTransform(X));
}

TEST(ParsePose, AcceptsSpacesAndBrackets) {
  const Eigen::Isometry3d X = ParsePose("[0 0 1, 1 0 0 0]");
  EXPECT_DOUBLE_EQ(X.translation().z(), 1.0);
}

TEST(ParsePose, RoundTripsThroughArray) {
  const Eigen::Isometry3d X = ParsePose("0.5,-1,2,0.5,0.5,-0.5,0.5");
  const PoseArray a = PoseToArray(X);
  const Eigen::Isometry3d Y = PoseFromArray(a);
  EXPECT_TRUE(testing::MatricesNear(X.matrix(), Y.matrix(), 1e-15));
  EXPECT_GE(a[3], 0.0);
}

TEST(PoseToArray, ChoosesNonNegativeQw) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(1.5 * kPi, Eigen::Vector3d::UnitX()).toRotationMatrix();
  EXPECT_GE(PoseToArray(X)[3], 0.0);
}

TEST(ParsePose, BadInputNamesTheValue) {
  CFPLAN_EXPECT_THROWS_MESSAGE(ParsePose("1,2,3", "--pose"), "--pose: expected 7 numbers");
  CFPLAN_EXPECT_THROWS_MESSAGE(ParsePose("1,2,3,1,0,0,0,9", "--pose"), "got more");
  CFPLAN_EXPECT_THROWS_MESSAGE(ParsePose("1,2,x,1,0,0,0", "--pose"), "'x' is not a number");
  CFPLAN_EXPECT_THROWS_MESSAGE(ParsePose("0,0,0,2,0,0,0", "goal.pose"), "goal.pose: quaternion");
  CFPLAN_EXPECT_THROWS_MESSAGE(ParsePose("0,0,0,0,0,0,0", "p"), "not unit");
  CFPLAN_EXPECT_THROWS_MESSAGE(ParsePose("nan,0,0,1,0,0,0", "p"),
                               "p[0]: 'nan' is not a finite number");
  CFPLAN_EXPECT_THROWS_MESSAGE(ParsePose("inf,0,0,1,0,0,0", "p"), "not a finite number");
}

TEST(IsRigidTransform, RejectsScaleAndReflection) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = 2.0 * Eigen::Matrix3d::Identity();
  EXPECT_FALSE(IsRigidTransform(X));
  X.linear() = Eigen::Vector3d(1, 1, -1).asDiagonal();
  EXPECT_FALSE(IsRigidTransform(X));
}

}  // namespace
}  // namespace cfplan
