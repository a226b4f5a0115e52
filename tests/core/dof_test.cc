#include "cfplan/core/dof.h"

#include <algorithm>
#include <cmath>
#include <ostream>

#include <gtest/gtest.h>

#include "cfplan/core/constants.h"
#include "cfplan/core/contact_pair.h"
#include "cfplan/core/identification.h"
#include "cfplan/core/penetration.h"
#include "test_utilities/expect.h"
#include "test_utilities/model_fixtures.h"
#include "test_utilities/penetration_fixtures.h"

namespace cfplan {

void PrintTo(const DegreesOfFreedom& d, std::ostream* os) {
  *os << d.total << " (" << d.translational << "t " << d.rotational << "r)";
}

namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;
using testing::penetration::EdgeBetween;
using testing::penetration::FaceAt;
using testing::penetration::MakePose;
using testing::penetration::RotatedAbout;
using testing::penetration::Rotation;
using testing::penetration::VertexAt;

constexpr double kDeg = kPi / 180.0;

DegreesOfFreedom Dof(int total, int translational, int rotational) {
  DegreesOfFreedom d;
  d.total = total;
  d.translational = translational;
  d.rotational = rotational;
  return d;
}

// Checks that X realises exactly `cf` (contact identification), without local or global
// penetration, and returns its dofs.
DegreesOfFreedom VerifiedDof(const ContactPair& pair, const ContactFormation& cf,
                             const Eigen::Isometry3d& X) {
  const Identification id = Identify(pair, X);
  EXPECT_EQ(id.cf, cf) << "identified '" << id.cf.ToString() << "', intended '" << cf.ToString()
                       << "'";
  EXPECT_FALSE(HasLocalPenetration(pair, cf, X));
  EXPECT_FALSE(HasGlobalOverlap(pair, X));
  return ComputeDof(pair, cf, X);
}

PrincipalContact Pc(ElementRef a, ElementRef b) { return PrincipalContact{a, b}; }

// Part B: the L-shaped block. Floor slab top z = 20 (x in [20, 80]), wall inner face x = 20
// (z in [20, 80]), slab outer top edge at x = 80, z = 20; y in [0, 80].
class OnL : public ::testing::Test {
 protected:
  OnL() : B_(testing::LoadModel("paper/l_shape.obj")) {}
  ElementRef FloorTop() const { return FaceAt(B_, Vector3d::UnitZ(), Vector3d(50, 40, 20)); }
  ElementRef Wall() const { return FaceAt(B_, Vector3d::UnitX(), Vector3d(20, 40, 50)); }
  ElementRef SlabEdge() const { return EdgeBetween(B_, Vector3d(80, 0, 20), Vector3d(80, 80, 20)); }
  ContactPair With(const std::string& model) const {
    return ContactPair(testing::LoadModel(model), B_);
  }
  Polyhedron B_;
};

// ---- Single-PC CFs (paper §2.2): plane 3 (2t1r), line 4 (2t2r), point 5 (2t3r). ----

TEST_F(OnL, FaceFaceHasThreeDof) {
  const ContactPair pair = With("paper/cube.obj");
  const ElementRef bottom = FaceAt(pair.moving(), -Vector3d::UnitZ(), Vector3d(0, 0, -10));
  const Eigen::Isometry3d X = MakePose(Matrix3d::Identity(), Vector3d(50, 40, 30));
  EXPECT_EQ(VerifiedDof(pair, ContactFormation({Pc(bottom, FloorTop())}), X), Dof(3, 2, 1));
}

TEST_F(OnL, EdgeFaceHasFourDof) {
  const ContactPair pair = With("paper/cube.obj");
  const ElementRef edge = EdgeBetween(pair.moving(), Vector3d(10, -10, -10), Vector3d(10, 10, -10));
  const Eigen::Isometry3d X =
      MakePose(Rotation(45 * kDeg, Vector3d::UnitY()), Vector3d(50, 40, 20 + 10 * std::sqrt(2.0)));
  EXPECT_EQ(VerifiedDof(pair, ContactFormation({Pc(edge, FloorTop())}), X), Dof(4, 2, 2));
}

TEST_F(OnL, FaceEdgeHasFourDof) {
  // The cube's bottom face, tilted 30 degrees, rests on the slab's outer top edge.
  const ContactPair pair = With("paper/cube.obj");
  const ElementRef bottom = FaceAt(pair.moving(), -Vector3d::UnitZ(), Vector3d(0, 0, -10));
  const double t = 30 * kDeg;
  const Eigen::Isometry3d X = MakePose(Rotation(t, Vector3d::UnitY()),
                                       Vector3d(80 + 10 * std::sin(t), 40, 20 + 10 * std::cos(t)));
  EXPECT_EQ(VerifiedDof(pair, ContactFormation({Pc(bottom, SlabEdge())}), X), Dof(4, 2, 2));
}

TEST_F(OnL, VertexFaceHasFiveDof) {
  const ContactPair pair = With("paper/cube.obj");
  const Vector3d corner(-10, -10, -10);
  const Matrix3d R =
      Eigen::Quaterniond::FromTwoVectors(corner, -Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Isometry3d X = MakePose(R, Vector3d(50, 40, 20) - R * corner);
  EXPECT_EQ(
      VerifiedDof(pair, ContactFormation({Pc(VertexAt(pair.moving(), corner), FloorTop())}), X),
      Dof(5, 2, 3));
}

TEST_F(OnL, FaceVertexHasFiveDof) {
  // The cube's bottom face, normal turned to (-1, 1, -1), centred on the slab corner (80, 0, 20).
  const ContactPair pair = With("paper/cube.obj");
  const ElementRef bottom = FaceAt(pair.moving(), -Vector3d::UnitZ(), Vector3d(0, 0, -10));
  const Vector3d corner(80, 0, 20);
  const Matrix3d R = Eigen::Quaterniond::FromTwoVectors(-Vector3d::UnitZ(), Vector3d(-1, 1, -1))
                         .toRotationMatrix();
  const Eigen::Isometry3d X = MakePose(R, corner - R * Vector3d(0, 0, -10));
  EXPECT_EQ(VerifiedDof(pair, ContactFormation({Pc(bottom, VertexAt(B_, corner))}), X),
            Dof(5, 2, 3));
}

TEST_F(OnL, EdgeEdgeCrossHasFiveDof) {
  // The cube's edge x = z = 10 (direction y) crosses the slab's outer top edge at (80, 40, 20),
  // running along (1, 0, -1) with its outward normal along (-1, 0, -1).
  const ContactPair pair = With("paper/cube.obj");
  const ElementRef edge = EdgeBetween(pair.moving(), Vector3d(10, -10, 10), Vector3d(10, 10, 10));
  Matrix3d from, to;
  from << Vector3d(0, 1, 0), Vector3d(1, 0, 1).normalized(), Vector3d(1, 0, -1).normalized();
  to << Vector3d(1, 0, -1).normalized(), Vector3d(-1, 0, -1).normalized(), Vector3d(0, 1, 0);
  const Matrix3d R = to * from.transpose();
  const Eigen::Isometry3d X = MakePose(R, Vector3d(80, 40, 20) - R * Vector3d(10, 0, 10));
  EXPECT_EQ(VerifiedDof(pair, ContactFormation({Pc(edge, SlabEdge())}), X), Dof(5, 2, 3));
}

// ---- Two-PC CFs with non-parallel contact planes. ----

TEST_F(OnL, TwoPlanesHaveOneDof) {
  const ContactPair pair = With("paper/cube.obj");
  const ElementRef bottom = FaceAt(pair.moving(), -Vector3d::UnitZ(), Vector3d(0, 0, -10));
  const ElementRef left = FaceAt(pair.moving(), -Vector3d::UnitX(), Vector3d(-10, 0, 0));
  const Eigen::Isometry3d X = MakePose(Matrix3d::Identity(), Vector3d(30, 40, 30));
  EXPECT_EQ(VerifiedDof(pair, ContactFormation({Pc(bottom, FloorTop()), Pc(left, Wall())}), X),
            Dof(1, 1, 0));
}

TEST_F(OnL, LineAndPlaneHaveOneDof) {
  // Tetrahedron: bottom on the floor, inclined edge (0,0,0)-(0,20,10) on the wall.
  const ContactPair pair = With("paper/dof_tetra_inclined_edge.obj");
  const ElementRef bottom = FaceAt(pair.moving(), -Vector3d::UnitZ(), Vector3d(0, 0, 0));
  const ElementRef edge = EdgeBetween(pair.moving(), Vector3d(0, 0, 0), Vector3d(0, 20, 10));
  const Eigen::Isometry3d X = MakePose(Matrix3d::Identity(), Vector3d(20, 30, 20));
  EXPECT_EQ(VerifiedDof(pair, ContactFormation({Pc(bottom, FloorTop()), Pc(edge, Wall())}), X),
            Dof(1, 1, 0));
}

TEST_F(OnL, PointAndPlaneHaveTwoDof) {
  // The same tetrahedron turned 20 degrees about the vertical through its top vertex: only that
  // vertex stays on the wall.
  const ContactPair pair = With("paper/dof_tetra_inclined_edge.obj");
  const ElementRef bottom = FaceAt(pair.moving(), -Vector3d::UnitZ(), Vector3d(0, 0, 0));
  const ElementRef top = VertexAt(pair.moving(), Vector3d(0, 20, 10));
  const Eigen::Isometry3d X = RotatedAbout(MakePose(Matrix3d::Identity(), Vector3d(20, 30, 20)),
                                           20 * kDeg, Vector3d(20, 50, 30), Vector3d::UnitZ());
  EXPECT_EQ(VerifiedDof(pair, ContactFormation({Pc(bottom, FloorTop()), Pc(top, Wall())}), X),
            Dof(2, 1, 1));
}

TEST_F(OnL, TwoParallelLinesHaveTwoDof) {
  // Paper Fig. 3a: the cube turned 30 degrees about y leans in the corner on two edges along y.
  const ContactPair pair = With("paper/cube.obj");
  const ElementRef low = EdgeBetween(pair.moving(), Vector3d(10, -10, -10), Vector3d(10, 10, -10));
  const ElementRef back =
      EdgeBetween(pair.moving(), Vector3d(-10, -10, -10), Vector3d(-10, 10, -10));
  const double t = 30 * kDeg;
  const double reach = 10 * (std::cos(t) + std::sin(t));
  const Eigen::Isometry3d X =
      MakePose(Rotation(t, Vector3d::UnitY()), Vector3d(20 + reach, 40, 20 + reach));
  EXPECT_EQ(VerifiedDof(pair, ContactFormation({Pc(low, FloorTop()), Pc(back, Wall())}), X),
            Dof(2, 1, 1));
}

TEST_F(OnL, TwoNonParallelLinesHaveTwoDofNotOne) {
  // Paper Fig. 3b claims 1 dof (1t). Two line PCs are four point constraints, so the rank is at
  // most 4 and at least 2 dofs remain (dof.h): 1t along the floor-wall edge and 1r.
  const ContactPair pair = With("paper/dof_tetra_skew_edges.obj");
  const ElementRef floor_edge = EdgeBetween(pair.moving(), Vector3d(10, 0, 0), Vector3d(10, 20, 0));
  const ElementRef wall_edge = EdgeBetween(pair.moving(), Vector3d(0, 5, 10), Vector3d(0, 15, 20));
  const Eigen::Isometry3d X = MakePose(Matrix3d::Identity(), Vector3d(20, 30, 20));
  EXPECT_EQ(
      VerifiedDof(pair, ContactFormation({Pc(floor_edge, FloorTop()), Pc(wall_edge, Wall())}), X),
      Dof(2, 1, 1));
}

TEST_F(OnL, PointAndLineHaveThreeDof) {
  // The cube on its bottom edge (turned 45 degrees about y), yawed 20 degrees, with one vertex
  // on the wall.
  const ContactPair pair = With("paper/cube.obj");
  const ElementRef edge = EdgeBetween(pair.moving(), Vector3d(10, -10, -10), Vector3d(10, 10, -10));
  const Vector3d corner(-10, 10, -10);
  const Matrix3d R =
      Rotation(20 * kDeg, Vector3d::UnitZ()) * Rotation(45 * kDeg, Vector3d::UnitY());
  double min_x = 1e9;
  for (const Vertex& v : pair.moving().vertices()) min_x = std::min(min_x, (R * v.p_P).x());
  ASSERT_DOUBLE_EQ((R * corner).x(), min_x);
  const Eigen::Isometry3d X = MakePose(R, Vector3d(20 - min_x, 40, 20 + 10 * std::sqrt(2.0)));
  EXPECT_EQ(
      VerifiedDof(
          pair,
          ContactFormation({Pc(edge, FloorTop()), Pc(VertexAt(pair.moving(), corner), Wall())}), X),
      Dof(3, 1, 2));
}

TEST_F(OnL, TwoPointsHaveFourDof) {
  // A generically turned cube with its lowest vertex on the floor and its leftmost on the wall.
  const ContactPair pair = With("paper/cube.obj");
  const Matrix3d R = Rotation(0.5, Vector3d(1, 2, 3));
  int lowest = 0, leftmost = 0;
  const auto& vertices = pair.moving().vertices();
  for (int v = 0; v < static_cast<int>(vertices.size()); ++v) {
    if ((R * vertices[v].p_P).z() < (R * vertices[lowest].p_P).z()) lowest = v;
    if ((R * vertices[v].p_P).x() < (R * vertices[leftmost].p_P).x()) leftmost = v;
  }
  ASSERT_NE(lowest, leftmost);
  const Vector3d low = R * vertices[lowest].p_P;
  const Vector3d left = R * vertices[leftmost].p_P;
  const Eigen::Isometry3d X = MakePose(R, Vector3d(20 - left.x(), 40, 20 - low.z()));
  EXPECT_EQ(VerifiedDof(pair,
                        ContactFormation({Pc(ElementRef::Vertex(VertexIndex(lowest)), FloorTop()),
                                          Pc(ElementRef::Vertex(VertexIndex(leftmost)), Wall())}),
                        X),
            Dof(4, 1, 3));
}

TEST_F(OnL, VerticalEdgeOnWallWithFaceOnFloorHasTwoDofNotOne) {
  // Special pose (dof.h): the table's generic count for {line, plane} is 1, but a vertical edge
  // (perpendicular to the floor) repeats the floor's tilt constraint: rank 4, 2 dofs (1t 1r).
  const ContactPair pair = With("paper/cube.obj");
  const ElementRef bottom = FaceAt(pair.moving(), -Vector3d::UnitZ(), Vector3d(0, 0, -10));
  const ElementRef edge = EdgeBetween(pair.moving(), Vector3d(-10, 10, -10), Vector3d(-10, 10, 10));
  const double t = 30 * kDeg;
  const Eigen::Isometry3d X = MakePose(Rotation(t, Vector3d::UnitZ()),
                                       Vector3d(20 + 10 * (std::cos(t) + std::sin(t)), 40, 30));
  EXPECT_EQ(VerifiedDof(pair, ContactFormation({Pc(bottom, FloorTop()), Pc(edge, Wall())}), X),
            Dof(2, 1, 1));
}

// ---- Two-PC CFs with parallel contact planes: B is the U-channel. Inner walls x = 20 (normal
// +x) and x = 40 (normal -x) for z in [20, 60]; wall tops z = 60 over x in [0, 20] and [40, 60].
// ----

class OnU : public ::testing::Test {
 protected:
  OnU() : B_(testing::LoadModel("paper/u_channel.obj")) {}
  ElementRef LeftWall() const { return FaceAt(B_, Vector3d::UnitX(), Vector3d(20, 40, 40)); }
  ElementRef RightWall() const { return FaceAt(B_, -Vector3d::UnitX(), Vector3d(40, 40, 40)); }
  ElementRef LeftTop() const { return FaceAt(B_, Vector3d::UnitZ(), Vector3d(10, 40, 60)); }
  ElementRef RightTop() const { return FaceAt(B_, Vector3d::UnitZ(), Vector3d(50, 40, 60)); }
  Polyhedron B_;
};

TEST_F(OnU, TwoPointsHaveFourDof) {
  // A generically turned box, sized to span the 20-wide gap exactly between two vertices.
  const Matrix3d R = Rotation(0.4, Vector3d(2, 1, 3));
  const double side = 20.0 / R.row(0).cwiseAbs().sum();
  const ContactPair pair(testing::MakeBox(Vector3d::Constant(side)), B_);
  int left = 0, right = 0;
  const auto& vertices = pair.moving().vertices();
  for (int v = 0; v < static_cast<int>(vertices.size()); ++v) {
    if ((R * vertices[v].p_P).x() < (R * vertices[left].p_P).x()) left = v;
    if ((R * vertices[v].p_P).x() > (R * vertices[right].p_P).x()) right = v;
  }
  const Eigen::Isometry3d X = MakePose(R, Vector3d(30, 40, 40));
  EXPECT_EQ(VerifiedDof(pair,
                        ContactFormation({Pc(ElementRef::Vertex(VertexIndex(left)), LeftWall()),
                                          Pc(ElementRef::Vertex(VertexIndex(right)), RightWall())}),
                        X),
            Dof(4, 2, 2));
}

TEST_F(OnU, CollinearLinesHaveFourDof) {
  // The bar rolled 45 degrees about its long axis lies on both wall tops along one line.
  const ContactPair pair(testing::LoadModel("paper/bar.obj"), B_);
  const ElementRef edge =
      EdgeBetween(pair.moving(), Vector3d(-50, -10, -10), Vector3d(50, -10, -10));
  const Eigen::Isometry3d X =
      MakePose(Rotation(45 * kDeg, Vector3d::UnitX()), Vector3d(30, 40, 60 + 10 * std::sqrt(2.0)));
  EXPECT_EQ(VerifiedDof(pair, ContactFormation({Pc(edge, LeftTop()), Pc(edge, RightTop())}), X),
            Dof(4, 2, 2));
}

TEST_F(OnU, OppositePlanesHaveThreeDof) {
  const ContactPair pair(testing::LoadModel("paper/cube.obj"), B_);
  const ElementRef left = FaceAt(pair.moving(), -Vector3d::UnitX(), Vector3d(-10, 0, 0));
  const ElementRef right = FaceAt(pair.moving(), Vector3d::UnitX(), Vector3d(10, 0, 0));
  const Eigen::Isometry3d X = MakePose(Matrix3d::Identity(), Vector3d(30, 40, 40));
  EXPECT_EQ(VerifiedDof(pair, ContactFormation({Pc(left, LeftWall()), Pc(right, RightWall())}), X),
            Dof(3, 2, 1));
}

TEST_F(OnU, CoplanarPlanesHaveThreeDof) {
  // The bar lying flat across both wall tops.
  const ContactPair pair(testing::LoadModel("paper/bar.obj"), B_);
  const ElementRef bottom = FaceAt(pair.moving(), -Vector3d::UnitZ(), Vector3d(0, 0, -10));
  const Eigen::Isometry3d X = MakePose(Matrix3d::Identity(), Vector3d(30, 40, 70));
  EXPECT_EQ(VerifiedDof(pair, ContactFormation({Pc(bottom, LeftTop()), Pc(bottom, RightTop())}), X),
            Dof(3, 2, 1));
}

TEST_F(OnU, PointAndPlaneHaveThreeDof) {
  // Tetrahedron: its face x = 0 on the left wall, its apex (20 away) on the right wall.
  const ContactPair pair(testing::LoadModel("paper/dof_tetra_apex.obj"), B_);
  const ElementRef face = FaceAt(pair.moving(), -Vector3d::UnitX(), Vector3d(0, 0, 0));
  const ElementRef apex = VertexAt(pair.moving(), Vector3d(20, 5, 5));
  const Eigen::Isometry3d X = MakePose(Matrix3d::Identity(), Vector3d(20, 30, 30));
  EXPECT_EQ(VerifiedDof(pair, ContactFormation({Pc(face, LeftWall()), Pc(apex, RightWall())}), X),
            Dof(3, 2, 1));
}

// ---- The Jacobian itself. ----

TEST_F(OnL, JacobianRowsArePointConstraints) {
  const ContactPair pair = With("paper/cube.obj");
  const Vector3d corner(-10, -10, -10);
  const Matrix3d R =
      Eigen::Quaterniond::FromTwoVectors(corner, -Vector3d::UnitZ()).toRotationMatrix();
  const Vector3d p(50, 40, 20);
  const Eigen::Isometry3d X = MakePose(R, p - R * corner);
  const ContactFormation cf({Pc(VertexAt(pair.moving(), corner), FloorTop())});
  const auto J = ConstraintJacobian(pair, cf, X);
  ASSERT_EQ(J.rows(), 1);
  Eigen::Matrix<double, 1, 6> expected;
  const Vector3d n = Vector3d::UnitZ();
  expected << n.transpose(), p.cross(n).transpose() / pair.tolerances().scale;
  EXPECT_TRUE(testing::MatricesNear(J, expected, 1e-9));

  // A plane PC gives three rows, for three spanning corners of A's face on B's plane
  // (contact_constraints.h).
  const ElementRef bottom = FaceAt(pair.moving(), -Vector3d::UnitZ(), Vector3d(0, 0, -10));
  const auto J_plane = ConstraintJacobian(pair, ContactFormation({Pc(bottom, FloorTop())}),
                                          MakePose(Matrix3d::Identity(), Vector3d(50, 40, 30)));
  EXPECT_EQ(J_plane.rows(), 3);
  // Each row annihilates the twists that keep the contact: a translation along x, a rotation
  // about the floor normal through B's origin.
  Eigen::Matrix<double, 6, 1> slide, spin;
  slide << 1, 0, 0, 0, 0, 0;
  spin << 0, 0, 0, 0, 0, 1;
  EXPECT_LT((J_plane * slide).norm(), 1e-12);
  EXPECT_LT((J_plane * spin).norm(), 1e-12);
}

TEST_F(OnL, EmptyCfHasSixDof) {
  const ContactPair pair = With("paper/cube.obj");
  const Eigen::Isometry3d X = MakePose(Matrix3d::Identity(), Vector3d(50, 40, 100));
  EXPECT_EQ(ComputeDof(pair, ContactFormation(), X), Dof(6, 3, 3));
  EXPECT_EQ(ConstraintJacobian(pair, ContactFormation(), X).rows(), 0);
}

TEST_F(OnL, ThrowsWhenAPcDoesNotTouch) {
  const ContactPair pair = With("paper/cube.obj");
  const ElementRef bottom = FaceAt(pair.moving(), -Vector3d::UnitZ(), Vector3d(0, 0, -10));
  const ContactFormation cf({Pc(bottom, FloorTop())});
  const Eigen::Isometry3d X = MakePose(Matrix3d::Identity(), Vector3d(50, 40, 100));
  CFPLAN_EXPECT_THROWS_MESSAGE(ComputeDof(pair, cf, X), "does not touch");
  CFPLAN_EXPECT_THROWS_MESSAGE(ConstraintJacobian(pair, cf, X), cf.ToString());
}

}  // namespace
}  // namespace cfplan
