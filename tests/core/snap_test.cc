#include "cfplan/core/snap.h"

#include <gtest/gtest.h>

#include "cfplan/core/error.h"
#include "cfplan/core/identification.h"
#include "cfplan/core/validity.h"
#include "test_utilities/contact_fixtures.h"
#include "test_utilities/model_fixtures.h"

namespace cfplan {
namespace {

using Eigen::Vector3d;

class SnapCubeOnL : public ::testing::Test {
 protected:
  SnapCubeOnL()
      : pair_(testing::LoadModel("paper/cube.obj"), testing::LoadModel("paper/l_shape.obj")) {}
  // The cube (side 20) over the floor (top z = 20), centred at (50, 40), lifted by dz.
  static Eigen::Isometry3d Over(double dz) { return testing::PoseAt(Vector3d(50, 40, 30 + dz)); }
  ContactFormation FloorCf() const {
    return ContactFormation({PrincipalContact{
        testing::FaceAt(pair_.moving(), -Vector3d::UnitZ(), Vector3d(0, 0, -10)),
        testing::FaceAt(pair_.fixed(), Vector3d::UnitZ(), Vector3d(50, 40, 20))}});
  }
  ContactPair pair_;
};

TEST_F(SnapCubeOnL, LiftsOrSinksAPoseOntoTheFaceContactItAlmostHas) {
  for (const double dz : {4e-6, -4e-6}) {
    SCOPED_TRACE(dz);
    ASSERT_NE(Identify(pair_, Over(dz)).cf, FloorCf());  // beyond the contact tolerance
    std::string why;
    const std::optional<SnapResult> s = SnapToContact(pair_, Over(dz), 1e-5, &why);
    ASSERT_TRUE(s.has_value()) << why;
    EXPECT_EQ(s->cf, FloorCf());
    EXPECT_NEAR(s->moved, std::abs(dz), 1e-9);
    // Judged independently: the snapped pose is a valid configuration of the floor contact.
    EXPECT_TRUE(CheckConfiguration(pair_, FloorCf(), s->X_BA, true).valid);
  }
}

TEST_F(SnapCubeOnL, SaysWhyWhenNothingIsWithinTheDistance) {
  std::string why;
  EXPECT_FALSE(SnapToContact(pair_, Over(1e-3), 1e-5, &why).has_value());
  EXPECT_NE(why.find("no contact within"), std::string::npos) << why;
}

TEST_F(SnapCubeOnL, RejectsDistancesOutOfRange) {
  for (const double d : {0.0, -1.0, 1e9, std::nan("")}) {
    EXPECT_THROW(SnapToContact(pair_, Over(0.0), d), InputError) << d;
  }
}

}  // namespace
}  // namespace cfplan
