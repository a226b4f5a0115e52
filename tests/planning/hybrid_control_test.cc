// The constrained and free directions of hybrid force/position control for every contact case
// of the cube against the L-shape: the free twists keep every constraint (rows × twist = 0),
// are orthonormal in the scaled metric, and count the CF's dofs as ComputeDof does; for the
// cube flat on the floor they are the two floor translations and the turn about the vertical.

#include "cfplan/planning/hybrid_control.h"

#include <gtest/gtest.h>

#include "cfplan/core/contact_constraints.h"
#include "cfplan/core/dof.h"
#include "cfplan/core/identification.h"
#include "test_utilities/contact_fixtures.h"
#include "test_utilities/expect.h"

namespace cfplan {
namespace {

TEST(ComputeHybridControlDirections, FreeTwistsKeepEveryConstraintAndCountTheDofs) {
  const ContactPair pair = testing::CubeLShapePair();
  const double r = 0.5 * pair.moving().diagonal();
  int cases = 0;
  for (const testing::ContactCase& c : testing::CubeLShapeCases(pair.moving(), pair.fixed())) {
    if (c.cf.empty() || !c.degenerate.empty()) continue;
    ++cases;
    const HybridControlDirections d = ComputeHybridControlDirections(pair, c.cf, c.X_BA);
    SCOPED_TRACE(c.name);
    EXPECT_TRUE(d.o_B.isApprox(c.X_BA * pair.moving().bounding_box().center(), 1e-12));
    EXPECT_EQ(d.constrained.rows(), static_cast<Eigen::Index>(ConstraintsOf(pair, c.cf).size()));
    EXPECT_EQ(d.dof, ComputeDof(pair, c.cf, c.X_BA));
    EXPECT_EQ(d.free.rows(), 6 - d.rank);
    EXPECT_EQ(d.dof.total, 6 - d.rank);
    for (Eigen::Index k = 0; k < d.free.rows(); ++k) {
      const Eigen::Matrix<double, 6, 1> twist = d.free.row(k).transpose();
      EXPECT_LT((d.constrained * twist).cwiseAbs().maxCoeff(), 1e-9 * r);
      for (Eigen::Index l = 0; l < d.free.rows(); ++l) {
        const Eigen::Matrix<double, 6, 1> other = d.free.row(l).transpose();
        const double dot =
            twist.head<3>().dot(other.head<3>()) + r * r * twist.tail<3>().dot(other.tail<3>());
        EXPECT_NEAR(dot, k == l ? 1.0 : 0.0, 1e-9);
      }
    }
  }
  EXPECT_GE(cases, 8);
}

TEST(ComputeHybridControlDirections, CubeFlatOnTheFloorSlidesAndTurnsAboutTheVertical) {
  const ContactPair pair = testing::CubeLShapePair();
  const Eigen::Isometry3d X = testing::PoseAt(Eigen::Vector3d(50, 40, 30));
  const ContactFormation cf = Identify(pair, X).cf;
  ASSERT_EQ(cf.TypeSummary(), "f-f");
  const HybridControlDirections d = ComputeHybridControlDirections(pair, cf, X);
  EXPECT_EQ(d.rank, 3);
  EXPECT_EQ(d.dof.translational, 2);
  EXPECT_EQ(d.dof.rotational, 1);
  // Every constraint is a unit force along the floor's normal: a wrench (0, 0, 1, m).
  for (Eigen::Index i = 0; i < d.constrained.rows(); ++i) {
    EXPECT_TRUE(
        d.constrained.row(i).head<3>().transpose().isApprox(Eigen::Vector3d::UnitZ(), 1e-12));
    EXPECT_NEAR(d.constrained(i, 5), 0.0, 1e-12);  // no moment about the vertical
  }
  // The free twists span x, y translations and the rotation about z: no z, no tilt.
  for (Eigen::Index k = 0; k < d.free.rows(); ++k) {
    EXPECT_NEAR(d.free(k, 2), 0.0, 1e-12);
    EXPECT_NEAR(d.free(k, 3), 0.0, 1e-12);
    EXPECT_NEAR(d.free(k, 4), 0.0, 1e-12);
  }
}

TEST(ComputeHybridControlDirections, TheEmptyCfIsAnError) {
  const ContactPair pair = testing::CubeLShapePair();
  CFPLAN_EXPECT_THROWS_MESSAGE(
      ComputeHybridControlDirections(pair, ContactFormation{}, Eigen::Isometry3d::Identity()),
      "the CF is empty");
}

}  // namespace
}  // namespace cfplan
