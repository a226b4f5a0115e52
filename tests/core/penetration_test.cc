#include "cfplan/core/penetration.h"

#include <cmath>

#include <gtest/gtest.h>

#include "cfplan/core/constants.h"
#include "cfplan/core/contact_pair.h"
#include "cfplan/core/identification.h"
#include "cfplan/core/random.h"
#include "cfplan/core/triangle_contact.h"
#include "test_utilities/contact_fixtures.h"
#include "test_utilities/expect.h"
#include "test_utilities/model_fixtures.h"
#include "test_utilities/penetration_fixtures.h"

namespace cfplan {
namespace {

using Eigen::Vector3d;
using testing::penetration::EdgeBetween;
using testing::penetration::FaceAt;
using testing::penetration::MakePose;
using testing::penetration::RotatedAbout;
using testing::penetration::Rotation;
using testing::penetration::VertexAt;

// Cube of side 20 centred at its origin (A) against the L-shaped block (B): floor slab top at
// z = 20 for x in [20, 80], wall inner face at x = 20 for z in [20, 80], y in [0, 80].
class CubeOnL : public ::testing::Test {
 protected:
  CubeOnL()
      : pair_(testing::LoadModel("paper/cube.obj"), testing::LoadModel("paper/l_shape.obj")) {}

  const Polyhedron& A() const { return pair_.moving(); }
  const Polyhedron& B() const { return pair_.fixed(); }
  double tol() const { return pair_.tolerances().length; }
  ElementRef CubeBottom() const { return FaceAt(A(), -Vector3d::UnitZ(), Vector3d(0, 0, -10)); }
  ElementRef FloorTop() const { return FaceAt(B(), Vector3d::UnitZ(), Vector3d(50, 40, 20)); }
  ContactFormation FaceOnFloor() const {
    return ContactFormation({PrincipalContact{CubeBottom(), FloorTop()}});
  }
  // The cube resting on the floor's top, centred at (50, 40).
  static Eigen::Isometry3d Resting(double dz = 0.0) {
    return MakePose(Eigen::Matrix3d::Identity(), Vector3d(50, 40, 30 + dz));
  }

  ContactPair pair_;
};

TEST_F(CubeOnL, RestingCubeHasNoPenetration) {
  const ContactFormation cf = FaceOnFloor();
  ASSERT_EQ(Identify(pair_, Resting()).cf, cf);
  EXPECT_FALSE(HasLocalPenetration(pair_, cf, Resting()));
  EXPECT_FALSE(HasGlobalOverlap(pair_, Resting()));
  // Half a tolerance deep is still resting.
  EXPECT_FALSE(HasLocalPenetration(pair_, cf, Resting(-0.5 * tol())));
  EXPECT_FALSE(HasGlobalOverlap(pair_, Resting(-0.5 * tol())));
}

TEST_F(CubeOnL, CubePushedIntoFloorPenetratesLocallyAndGlobally) {
  const Eigen::Isometry3d X = Resting(-10 * tol());
  EXPECT_TRUE(HasLocalPenetration(pair_, FaceOnFloor(), X));
  EXPECT_TRUE(HasGlobalOverlap(pair_, X));
}

TEST_F(CubeOnL, AdjacentFaceDippingBelowFloorIsLocalPenetration) {
  // Paper Fig. 5b: the cube stands on its bottom edge x = 40 (in B) on the floor. Turned about
  // that edge one way it rests on the edge (valid e-f); the other way its bottom face dips below
  // the floor while the edge stays on it.
  const ElementRef edge = EdgeBetween(A(), Vector3d(-10, -10, -10), Vector3d(-10, 10, -10));
  const ContactFormation cf({PrincipalContact{edge, FloorTop()}});
  const Vector3d pivot(40, 40, 20);
  const Eigen::Isometry3d on_edge =
      RotatedAbout(Resting(), -10 * kPi / 180, pivot, Vector3d::UnitY());
  ASSERT_EQ(Identify(pair_, on_edge).cf, cf);
  EXPECT_FALSE(HasLocalPenetration(pair_, cf, on_edge));
  EXPECT_FALSE(HasGlobalOverlap(pair_, on_edge));

  const Eigen::Isometry3d dipping =
      RotatedAbout(Resting(), 10 * kPi / 180, pivot, Vector3d::UnitY());
  EXPECT_TRUE(HasLocalPenetration(pair_, cf, dipping));
  EXPECT_TRUE(HasGlobalOverlap(pair_, dipping));
}

TEST_F(CubeOnL, CubeInCornerHasNoPenetration) {
  const Eigen::Isometry3d X = MakePose(Eigen::Matrix3d::Identity(), Vector3d(30, 40, 30));
  const ContactFormation cf = Identify(pair_, X).cf;
  ASSERT_EQ(cf.size(), 2) << cf.ToString();
  EXPECT_FALSE(HasLocalPenetration(pair_, cf, X));
  EXPECT_FALSE(HasGlobalOverlap(pair_, X));
  // Pushed 10 tol into the wall.
  const Eigen::Isometry3d into_wall =
      MakePose(Eigen::Matrix3d::Identity(), Vector3d(30 - 10 * tol(), 40, 30));
  EXPECT_TRUE(HasLocalPenetration(pair_, cf, into_wall));
  EXPECT_TRUE(HasGlobalOverlap(pair_, into_wall));
}

TEST_F(CubeOnL, VertexOnFloorFromAboveIsValidAndFromBelowPenetrates) {
  // The cube's vertex (-10, -10, -10) pointing straight down onto the floor at (50, 40, 20).
  const Eigen::Matrix3d R =
      Eigen::Quaterniond::FromTwoVectors(Vector3d(-1, -1, -1), Vector3d(0, 0, -1))
          .toRotationMatrix();
  const Vector3d contact(50, 40, 20);
  const Eigen::Isometry3d X = MakePose(R, contact - R * Vector3d(-10, -10, -10));
  const ContactFormation cf({PrincipalContact{VertexAt(A(), Vector3d(-10, -10, -10)), FloorTop()}});
  ASSERT_EQ(Identify(pair_, X).cf, cf);
  EXPECT_FALSE(HasLocalPenetration(pair_, cf, X));
  EXPECT_FALSE(HasGlobalOverlap(pair_, X));
  // Turned upside down about the contact point the cube hangs inside the slab from the same
  // vertex: no face of A crosses the floor transversally, yet A's faces enter B.
  const Eigen::Isometry3d inside = RotatedAbout(X, kPi, contact, Vector3d::UnitX());
  EXPECT_TRUE(HasLocalPenetration(pair_, cf, inside));
  EXPECT_TRUE(HasGlobalOverlap(pair_, inside));
}

TEST_F(CubeOnL, EdgeCrossingEdgePushedThroughPenetrates) {
  // The cube's edge x = z = 10 crosses the slab's outer top edge (x = 80, z = 20) at one point;
  // pushed 10 tol along the slab edge's inward normal, it cuts into the slab.
  const ElementRef edge = EdgeBetween(A(), Vector3d(10, -10, 10), Vector3d(10, 10, 10));
  const ElementRef slab_edge = EdgeBetween(B(), Vector3d(80, 0, 20), Vector3d(80, 80, 20));
  Eigen::Matrix3d from, to;
  from << Vector3d(0, 1, 0), Vector3d(1, 0, 1).normalized(), Vector3d(1, 0, -1).normalized();
  to << Vector3d(1, 0, -1).normalized(), Vector3d(-1, 0, -1).normalized(), Vector3d(0, 1, 0);
  const Eigen::Matrix3d R = to * from.transpose();
  const Eigen::Isometry3d X = MakePose(R, Vector3d(80, 40, 20) - R * Vector3d(10, 0, 10));
  const ContactFormation cf({PrincipalContact{edge, slab_edge}});
  ASSERT_EQ(Identify(pair_, X).cf, cf);
  EXPECT_FALSE(HasLocalPenetration(pair_, cf, X));
  const Eigen::Isometry3d pushed =
      MakePose(R, X.translation() - 10 * tol() * Vector3d(1, 0, 1).normalized());
  EXPECT_TRUE(HasLocalPenetration(pair_, cf, pushed));
  EXPECT_TRUE(HasGlobalOverlap(pair_, pushed));
}

TEST_F(CubeOnL, OverlapAwayFromTheStarsIsOnlyGlobal) {
  // The cube sits across the wall's outer top edge (x = 0, z = 80), far from the floor. The CF
  // names the cube's bottom and the floor top: no face in their stars meets.
  const Eigen::Isometry3d X = MakePose(Eigen::Matrix3d::Identity(), Vector3d(0, 40, 80));
  EXPECT_FALSE(HasLocalPenetration(pair_, FaceOnFloor(), X));
  EXPECT_TRUE(HasGlobalOverlap(pair_, X));
}

TEST_F(CubeOnL, FarAwayIsFree) {
  const Eigen::Isometry3d X = MakePose(Rotation(0.3, Vector3d(1, 2, 3)), Vector3d(200, 0, 0));
  EXPECT_FALSE(HasGlobalOverlap(pair_, X));
  EXPECT_FALSE(HasLocalPenetration(pair_, FaceOnFloor(), X));
}

TEST_F(CubeOnL, RejectsElementsOutOfRangeAndNonRigidPoses) {
  const ContactFormation cf({PrincipalContact{ElementRef::Face(FaceIndex(99)), FloorTop()}});
  CFPLAN_EXPECT_THROWS_MESSAGE(HasLocalPenetration(pair_, cf, Resting()), "A.f99");
  Eigen::Isometry3d sheared = Resting();
  sheared.linear()(0, 1) = 0.5;
  CFPLAN_EXPECT_THROWS_MESSAGE(HasLocalPenetration(pair_, FaceOnFloor(), sheared), "rigid");
  CFPLAN_EXPECT_THROWS_MESSAGE(HasGlobalOverlap(pair_, sheared), "rigid");
}

TEST_F(CubeOnL, GlobalCandidatesMissNoCrossingPair) {
  // Against a brute-force classification of every triangle pair, over random poses around the
  // L's corner and resting poses nudged by a few tolerances.
  RandomGenerator rng(11);
  std::vector<OrientedTriangle> triangles_B;
  for (const Face& face : B().faces()) {
    for (const auto& t : face.triangles) {
      OrientedTriangle tri;
      for (int i = 0; i < 3; ++i) tri.p_F[i] = B().vertex(t[i]).p_P;
      for (int i = 0; i < 3; ++i) {
        tri.on_face_boundary[i] = B().FindEdge(t[i], t[(i + 1) % 3]).is_valid();
      }
      triangles_B.push_back(tri);
    }
  }
  int crossing = 0, free = 0;
  for (int k = 0; k < 200; ++k) {
    const Vector3d axis(rng.Normal(), rng.Normal(), rng.Normal());
    const Eigen::Isometry3d X =
        k % 2 == 0
            ? MakePose(Rotation(rng.Uniform(0, kPi), axis),
                       Vector3d(rng.Uniform(0, 100), rng.Uniform(-10, 90), rng.Uniform(0, 100)))
            : Resting(rng.Uniform(-3, 3) * tol());
    bool brute = false;
    for (const Face& face : A().faces()) {
      for (const auto& t : face.triangles) {
        OrientedTriangle a;
        for (int i = 0; i < 3; ++i) a.p_F[i] = X * A().vertex(t[i]).p_P;
        for (int i = 0; i < 3; ++i) {
          a.on_face_boundary[i] = A().FindEdge(t[i], t[(i + 1) % 3]).is_valid();
        }
        for (const OrientedTriangle& b : triangles_B) {
          brute = brute || ClassifyTrianglePair(a, b, tol()) == TriangleContact::kCrossing;
        }
      }
    }
    // The cube is as thick as the L's slab and wall, so it cannot lie inside B: the global test
    // must agree with the pairwise classification exactly.
    const bool global = HasGlobalOverlap(pair_, X);
    EXPECT_EQ(global, brute) << "pose " << k;
    crossing += brute;
    free += !global;
  }
  EXPECT_GT(crossing, 20);
  EXPECT_GT(free, 20);
}

TEST_F(CubeOnL, FirstFoundAndDeepestAgreeWhetherThereIsAPenetration) {
  // HasLocalPenetration and HasGlobalOverlap stop at the first crossing deeper than the
  // tolerance, and within a crossing at the first part of its depth that is (CrossingDepth); the
  // deepest searches measure every part of every crossing. Over poses resting on the floor,
  // lowered, tilted and pushed into the wall by up to a few tolerances, a cube edge across the
  // floor's outer top edge pushed through it or held off, and poses anywhere at random, both must
  // find the same penetrations.
  const Vector3d d = Vector3d(1, 0, -1).normalized(), n = Vector3d(1, 0, 1).normalized();
  Eigen::Matrix3d E, F;
  E << Vector3d::UnitX(), Vector3d(0, -1, -1).normalized(), Vector3d(0, 1, -1).normalized();
  F << d, -n, d.cross(-n);
  const Eigen::Matrix3d R = F * E.transpose();  // the cube's edge at y = -10, z = -10 along d
  const Eigen::Isometry3d crossing = MakePose(R, Vector3d(80, 40, 20) - R * Vector3d(0, -10, -10));
  const ContactFormation edge_on_edge = Identify(pair_, crossing).cf;
  ASSERT_EQ(edge_on_edge.TypeSummary(), "e-e-c");
  RandomGenerator rng(12);
  int local = 0, clear = 0, through = 0;
  for (int k = 0; k < 500; ++k) {
    ContactFormation cf = FaceOnFloor();
    Eigen::Isometry3d X = Resting(rng.Uniform(-3, 3) * tol());
    const Vector3d horizontal(rng.Normal(), rng.Normal(), 0.0);
    switch (k % 5) {
      case 0: break;
      case 1:  // one edge or corner dips by up to four tolerances
        X = RotatedAbout(X, rng.Uniform(0, 0.4) * tol(), X * Vector3d(0, 0, -10), horizontal);
        break;
      case 2:  // against the wall (its inner face at x = 20, the cube's side at x = 30 - 10)
        X.translation().x() = 30 + rng.Uniform(-3, 3) * tol();
        break;
      case 3:  // the edges pushed through each other, or held apart, by up to three tolerances
        cf = edge_on_edge;
        X = crossing;
        X.translation() -= rng.Uniform(-3, 3) * tol() * n;
        through += HasGlobalOverlap(pair_, X);
        break;
      default:
        X = MakePose(
            Rotation(rng.Uniform(0, kPi), Vector3d(rng.Normal(), rng.Normal(), rng.Normal())),
            Vector3d(rng.Uniform(0, 100), rng.Uniform(-10, 90), rng.Uniform(0, 100)));
    }
    const bool first = HasLocalPenetration(pair_, cf, X);
    EXPECT_EQ(first, FindLocalPenetration(pair_, cf, X, true).has_value()) << "pose " << k;
    EXPECT_EQ(HasGlobalOverlap(pair_, X), FindPenetration(pair_, X).has_value()) << "pose " << k;
    local += first;
    clear += !first;
  }
  EXPECT_GT(local, 50);
  EXPECT_GT(clear, 50);
  EXPECT_GT(through, 10);
}

TEST(HasLocalPenetration, NoneInTheContactCatalogue) {
  // Every pose of the contact area's cube/L-shape catalogue touches without penetrating.
  const ContactPair pair = testing::CubeLShapePair();
  const std::vector<testing::ContactCase> cases =
      testing::CubeLShapeCases(pair.moving(), pair.fixed());
  ASSERT_GE(cases.size(), 10u);
  for (const testing::ContactCase& c : cases) {
    EXPECT_FALSE(HasLocalPenetration(pair, c.cf, c.X_BA)) << c.name;
    EXPECT_FALSE(HasGlobalOverlap(pair, c.X_BA)) << c.name;
  }
}

// The cube's vertex (-10, -10, -10) on the top of a slab 0.5 thick, the cube turned so that the
// vertex's edge along +x runs down through the slab and out of its underside (the Factory peg's
// corner on the blind hole's thin floor). No vertex of the cube is inside the slab and every
// edge's middle over the top face is already below the slab: the overlap is where the edge
// enters through the top face. Turned the other way, all three edges rise: the cube stands on
// its vertex.
TEST(Penetration, EdgePiercingAThinSlabThroughTheContactFaceIsLocal) {
  const ContactPair pair(testing::LoadModel("paper/cube.obj"),
                         testing::MakeBox(Vector3d(200, 200, 0.5), Vector3d(0, 0, -0.25)));
  const Vector3d corner(-10, -10, -10);
  const ContactFormation cf(
      {PrincipalContact{VertexAt(pair.moving(), corner),
                        FaceAt(pair.fixed(), Vector3d::UnitZ(), Vector3d(0, 0, 0))}});
  auto on_corner = [&](double angle_y_deg) {
    const Eigen::Matrix3d R = Rotation(20 * kPi / 180, Vector3d::UnitX()) *
                              Rotation(angle_y_deg * kPi / 180, Vector3d::UnitY());
    return MakePose(R, -(R * corner));
  };
  const Eigen::Isometry3d piercing = on_corner(45);
  EXPECT_LT((piercing * Vector3d(10, -10, -10)).z(), -0.5) << "the +x edge ends below the slab";
  EXPECT_TRUE(HasLocalPenetration(pair, cf, piercing));
  EXPECT_TRUE(HasGlobalOverlap(pair, piercing));
  const Eigen::Isometry3d standing = on_corner(-45);
  ASSERT_EQ(Identify(pair, standing).cf, cf);
  EXPECT_FALSE(HasLocalPenetration(pair, cf, standing));
  EXPECT_FALSE(HasGlobalOverlap(pair, standing));
}

TEST(HasGlobalOverlap, DetectsContainmentWithoutBoundaryCrossing) {
  // A small box fully inside the L's floor slab (x in [0, 80], z in [0, 20]).
  const ContactPair pair(testing::MakeBox(Vector3d(2, 2, 2)),
                         testing::LoadModel("paper/l_shape.obj"));
  const Eigen::Isometry3d inside = MakePose(Eigen::Matrix3d::Identity(), Vector3d(50, 40, 10));
  EXPECT_TRUE(HasGlobalOverlap(pair, inside));
  EXPECT_FALSE(HasLocalPenetration(pair, ContactFormation(), inside));
  // Inside, resting on the slab's bottom face from within (coplanar, same orientation).
  const Eigen::Isometry3d on_bottom = MakePose(Eigen::Matrix3d::Identity(), Vector3d(50, 40, 1));
  EXPECT_TRUE(HasGlobalOverlap(pair, on_bottom));
  // Below the slab, resting against its bottom face from outside.
  const Eigen::Isometry3d under = MakePose(Eigen::Matrix3d::Identity(), Vector3d(50, 40, -1));
  EXPECT_FALSE(HasGlobalOverlap(pair, under));
}

TEST(HasGlobalOverlap, DetectsFixedPartInsideMovingPart) {
  const ContactPair pair(testing::MakeBox(Vector3d(300, 300, 300)),
                         testing::LoadModel("paper/l_shape.obj"));
  EXPECT_TRUE(HasGlobalOverlap(pair, MakePose(Eigen::Matrix3d::Identity(), Vector3d(40, 40, 40))));
  EXPECT_FALSE(
      HasGlobalOverlap(pair, MakePose(Eigen::Matrix3d::Identity(), Vector3d(40, 40, 500))));
}

TEST(HasGlobalOverlap, IdenticalPartsOverlap) {
  const ContactPair pair(testing::LoadModel("paper/l_shape.obj"),
                         testing::LoadModel("paper/l_shape.obj"));
  EXPECT_TRUE(HasGlobalOverlap(pair, Eigen::Isometry3d::Identity()));
  // Side by side along y, sharing the profile face: touching only.
  EXPECT_FALSE(HasGlobalOverlap(pair, MakePose(Eigen::Matrix3d::Identity(), Vector3d(0, 80, 0))));
}

}  // namespace
}  // namespace cfplan

namespace cfplan {
namespace {

using Eigen::Vector3d;
using testing::penetration::FaceAt;
using testing::penetration::MakePose;

// A block [0,80]^2 x [0,20] with the square through-hole [30,50]^2 (genus 1; its top and bottom
// faces have a hole) against box pegs.
TEST(Penetration, PegsInAndOnAHoleBlock) {
  const Polyhedron block = testing::MakeHoleBlock();
  const ElementRef hole_wall = FaceAt(block, -Vector3d::UnitX(), Vector3d(50, 40, 10));
  const ElementRef top = FaceAt(block, Vector3d::UnitZ(), Vector3d(10, 10, 20));
  {
    // A 20 x 20 peg fills the hole exactly, touching its four walls.
    const ContactPair pair(testing::MakeBox(Vector3d(20, 20, 40)), block);
    const ElementRef side = FaceAt(pair.moving(), Vector3d::UnitX(), Vector3d(10, 0, 0));
    const ContactFormation cf({PrincipalContact{side, hole_wall}});
    const Eigen::Isometry3d in = MakePose(Eigen::Matrix3d::Identity(), Vector3d(40, 40, 20));
    EXPECT_FALSE(HasGlobalOverlap(pair, in));
    EXPECT_FALSE(HasLocalPenetration(pair, cf, in));
    const double tol = pair.tolerances().length;
    const Eigen::Isometry3d pushed =
        MakePose(Eigen::Matrix3d::Identity(), Vector3d(40 + 10 * tol, 40, 20));
    EXPECT_TRUE(HasGlobalOverlap(pair, pushed));
    EXPECT_TRUE(HasLocalPenetration(pair, cf, pushed));
  }
  {
    // A thin peg floating in the hole: its points are in the hole, outside B's material.
    const ContactPair pair(testing::MakeBox(Vector3d(10, 10, 40)), block);
    EXPECT_FALSE(
        HasGlobalOverlap(pair, MakePose(Eigen::Matrix3d::Identity(), Vector3d(40, 40, 10))));
    // Moved into the material beside the hole: contained, no boundary crossing.
    const ContactPair small(testing::MakeBox(Vector3d(4, 4, 4)), block);
    EXPECT_TRUE(
        HasGlobalOverlap(small, MakePose(Eigen::Matrix3d::Identity(), Vector3d(15, 15, 10))));
  }
  {
    // A plate lying on the top face across the hole (f-f with a face that has a hole).
    const ContactPair pair(testing::MakeBox(Vector3d(30, 30, 10)), block);
    const ElementRef bottom = FaceAt(pair.moving(), -Vector3d::UnitZ(), Vector3d(0, 0, -5));
    const ContactFormation cf({PrincipalContact{bottom, top}});
    const Eigen::Isometry3d on = MakePose(Eigen::Matrix3d::Identity(), Vector3d(40, 40, 25));
    EXPECT_FALSE(HasGlobalOverlap(pair, on));
    EXPECT_FALSE(HasLocalPenetration(pair, cf, on));
    const double tol = pair.tolerances().length;
    const Eigen::Isometry3d sunk =
        MakePose(Eigen::Matrix3d::Identity(), Vector3d(40, 40, 25 - 10 * tol));
    EXPECT_TRUE(HasGlobalOverlap(pair, sunk));
    EXPECT_TRUE(HasLocalPenetration(pair, cf, sunk));
  }
}

}  // namespace
}  // namespace cfplan

namespace cfplan {
namespace {

// The depth and elements a penetration is reported with (identify prints them).
TEST_F(CubeOnL, PenetrationIsReportedWithItsDepthAndElements) {
  EXPECT_FALSE(FindPenetration(pair_, Resting()).has_value());
  EXPECT_FALSE(FindLocalPenetration(pair_, FaceOnFloor(), Resting()).has_value());
  for (const double k : {2.0, 10.0, 1000.0}) {
    SCOPED_TRACE(k);
    const Eigen::Isometry3d X = Resting(-k * tol());
    const std::optional<Penetration> global = FindPenetration(pair_, X);
    const std::optional<Penetration> local = FindLocalPenetration(pair_, FaceOnFloor(), X, true);
    ASSERT_TRUE(global.has_value());
    ASSERT_TRUE(local.has_value());
    // The bottom face sunk by k tolerances: that deep, through the floor's top face.
    EXPECT_NEAR(global->depth, k * tol(), 1e-6 * k * tol());
    EXPECT_NEAR(local->depth, k * tol(), 1e-6 * k * tol());
    EXPECT_EQ(global->b, FloorTop());
    EXPECT_NEAR(global->p_B.z(), 20.0 - k * tol(), 1e-9);
  }
  // Half a tolerance in: touching, not penetrating.
  EXPECT_FALSE(FindPenetration(pair_, Resting(-0.5 * tol())).has_value());
}

TEST_F(CubeOnL, ContainmentIsReportedAsPenetration) {
  // A small box wholly inside the L's floor slab: no surfaces cross.
  const ContactPair pair(testing::MakeBox(Vector3d(2, 2, 2)),
                         testing::LoadModel("paper/l_shape.obj"));
  const std::optional<Penetration> p =
      FindPenetration(pair, MakePose(Eigen::Matrix3d::Identity(), Vector3d(50, 40, 10)));
  ASSERT_TRUE(p.has_value());
  EXPECT_GT(p->depth, 8.0);       // the sample point's distance to the slab's surface
  EXPECT_FALSE(p->a.is_valid());  // A as a whole
}

}  // namespace
}  // namespace cfplan
