#include "cfplan/core/contact_geometry.h"

#include <cmath>

#include <gtest/gtest.h>

#include "cfplan/core/constants.h"
#include "cfplan/core/identification.h"
#include "cfplan/core/predicates.h"
#include "test_utilities/contact_fixtures.h"
#include "test_utilities/expect.h"
#include "test_utilities/model_fixtures.h"

namespace cfplan {
namespace {

using testing::MatricesNear;
using V = Eigen::Vector3d;

class TouchingRegionTest : public ::testing::Test {
 protected:
  TouchingRegionTest() : pair_(testing::CubeLShapePair()) {
    cases_ = testing::CubeLShapeCases(pair_.moving(), pair_.fixed());
  }
  const testing::ContactCase& Case(const std::string& name) const {
    for (const auto& c : cases_) {
      if (c.name == name) return c;
    }
    ADD_FAILURE() << "no case " << name;
    return cases_.front();
  }
  ContactRegion Region(const std::string& name, int pc = 0) const {
    const auto& c = Case(name);
    const auto region = TouchingRegion(pair_, c.cf[pc], c.X_BA);
    EXPECT_TRUE(region.has_value()) << name;
    if (!region) return ContactRegion{V::Zero(), V::Zero(), {}};
    return *region;
  }

  ContactPair pair_;
  std::vector<testing::ContactCase> cases_;
};

// Area of a planar polygon in 3-D, counter-clockwise about n.
double AreaAbout(const std::vector<V>& points, const V& n) {
  V twice = V::Zero();
  for (std::size_t i = 0; i < points.size(); ++i) {
    twice += points[i].cross(points[(i + 1) % points.size()]);
  }
  return 0.5 * twice.dot(n);
}

TEST_F(TouchingRegionTest, FaceFaceOverlapRectangle) {
  const ContactRegion r = Region("f-f floor");
  EXPECT_TRUE(MatricesNear(r.n_B, V::UnitZ(), 1e-12));
  ASSERT_EQ(r.points_B.size(), 4u);
  for (const V& p : r.points_B) {
    EXPECT_NEAR(p.z(), 20.0, 1e-12);
    EXPECT_NEAR(std::abs(p.x() - 50.0), 10.0, 1e-12);
    EXPECT_NEAR(std::abs(p.y() - 40.0), 10.0, 1e-12);
  }
  EXPECT_NEAR(AreaAbout(r.points_B, r.n_B), 400.0, 1e-9);  // counter-clockwise about n_B
}

TEST_F(TouchingRegionTest, FaceFaceOverhangingTheFloorEdge) {
  // Cube centred at x = 75: a quarter of it overhangs the floor's outer edge x = 80.
  const auto& c = Case("f-f floor");
  const Eigen::Isometry3d X = testing::Shifted(c.X_BA, V(25, 0, 0));
  const auto r = TouchingRegion(pair_, c.cf[0], X);
  ASSERT_TRUE(r.has_value());
  EXPECT_NEAR(AreaAbout(r->points_B, r->n_B), 15.0 * 20.0, 1e-9);
  for (const V& p : r->points_B) EXPECT_LE(p.x(), 80.0 + 1e-12);
  // Rotated 45 degrees about the normal, half over the edge: still an overlap polygon.
  Eigen::Isometry3d turned = X;
  turned.linear() = Eigen::AngleAxisd(kPi / 4, V::UnitZ()).toRotationMatrix();
  turned.translation() = V(80, 40, 30);
  const auto t = TouchingRegion(pair_, c.cf[0], turned);
  ASSERT_TRUE(t.has_value());
  EXPECT_NEAR(AreaAbout(t->points_B, t->n_B), 200.0, 1e-9);
  // Only a sliver of width 0.5 tol left on the floor: not a plane contact.
  const double tol = pair_.tolerances().length;
  const Eigen::Isometry3d sliver = testing::Shifted(c.X_BA, V(40 - 0.5 * tol, 0, 0));
  EXPECT_FALSE(TouchingRegion(pair_, c.cf[0], sliver).has_value());
}

TEST_F(TouchingRegionTest, FaceFaceNonConvexOverlapAtTheReflexCorner) {
  // The cube's +y face against the L-shaped end cap y = 0, over its reflex corner (20, 0, 20):
  // the overlap [15,35]^2 minus the notch is an L of area 20 * 5 + 5 * 15 = 175 with 6 corners.
  const Polyhedron& A = pair_.moving();
  const Polyhedron& B = pair_.fixed();
  const PrincipalContact pc{testing::FaceAt(A, V::UnitY(), V(0, 10, 0)),
                            testing::FaceAt(B, -V::UnitY(), V(10, 0, 10))};
  const Eigen::Isometry3d X =
      testing::PoseTaking(Eigen::Matrix3d::Identity(), V(0, 10, 0), V(25, 0, 25));
  const auto r = TouchingRegion(pair_, pc, X);
  ASSERT_TRUE(r.has_value());
  EXPECT_TRUE(MatricesNear(r->n_B, -V::UnitY(), 1e-12));
  EXPECT_EQ(r->points_B.size(), 6u);
  EXPECT_NEAR(AreaAbout(r->points_B, r->n_B), 175.0, 1e-9);
  // In the notch entirely: no contact.
  EXPECT_FALSE(TouchingRegion(pair_, pc, testing::Shifted(X, V(20, 0, 20))).has_value());
}

TEST_F(TouchingRegionTest, FaceFaceNeedsAntiparallelCoincidentPlanes) {
  const auto& c = Case("f-f floor");
  // Tilted by 1e-3 rad about the x axis through the face centre: one side leaves the plane.
  Eigen::Isometry3d X = c.X_BA;
  X.linear() = Eigen::AngleAxisd(1e-3, V::UnitX()).toRotationMatrix();
  X.translation() = V(50, 40, 20) - X.linear() * V(0, 0, -10);
  EXPECT_FALSE(TouchingRegion(pair_, c.cf[0], X).has_value());
}

TEST_F(TouchingRegionTest, EdgeFaceSegment) {
  const ContactRegion r = Region("e-f");
  EXPECT_TRUE(MatricesNear(r.n_B, V::UnitZ(), 1e-12));
  ASSERT_EQ(r.points_B.size(), 2u);
  EXPECT_NEAR((r.points_B[0] - r.points_B[1]).norm(), 20.0, 1e-9);
  for (const V& p : r.points_B) {
    EXPECT_NEAR(p.x(), 50.0, 1e-9);
    EXPECT_NEAR(p.z(), 20.0, 1e-12);
  }
}

TEST_F(TouchingRegionTest, EdgeFaceClippedByTheFaceBoundary) {
  // The e-f edge moved so that it sticks out over the floor's y = 0 side by 5.
  const auto& c = Case("e-f");
  const auto r = TouchingRegion(pair_, c.cf[0], testing::Shifted(c.X_BA, V(0, -35, 0)));
  ASSERT_TRUE(r.has_value());
  EXPECT_NEAR((r->points_B[0] - r->points_B[1]).norm(), 15.0, 1e-9);
  // Entirely off the floor: no contact.
  EXPECT_FALSE(TouchingRegion(pair_, c.cf[0], testing::Shifted(c.X_BA, V(0, -60, 0))));
}

TEST(TouchingRegion, EdgeFaceAcrossAHole) {
  // The bar's lower edge lies across the hole block's top face (hole x in [30, 50]), sticking
  // out on both sides: the part inside the face is two pieces, the region spans them.
  const ContactPair pair(testing::LoadModel("paper/bar.obj"), testing::MakeHoleBlock());
  const ElementRef edge = testing::EdgeAt(pair.moving(), V(-50, -10, -10), V(50, -10, -10));
  const ElementRef top = testing::FaceAt(pair.fixed(), V::UnitZ(), V(10, 10, 20));
  const Eigen::Isometry3d X = testing::PoseTaking(
      Eigen::AngleAxisd(0.4, V::UnitX()).toRotationMatrix(), V(0, -10, -10), V(45, 40, 20));
  const auto r = TouchingRegion(pair, {edge, top}, X);
  ASSERT_TRUE(r.has_value());
  ASSERT_EQ(r->points_B.size(), 2u);
  const V lo = r->points_B[0].x() < r->points_B[1].x() ? r->points_B[0] : r->points_B[1];
  const V hi = r->points_B[0].x() < r->points_B[1].x() ? r->points_B[1] : r->points_B[0];
  EXPECT_TRUE(MatricesNear(lo, V(0, 40, 20), 1e-9));
  EXPECT_TRUE(MatricesNear(hi, V(80, 40, 20), 1e-9));
  const Identification id = Identify(pair, X);
  EXPECT_EQ(id.cf, ContactFormation({{edge, top}}));
  EXPECT_TRUE(id.degenerate.empty());
  // Lifted by 2 tol: no contact.
  EXPECT_FALSE(TouchingRegion(pair, {edge, top},
                              testing::Shifted(X, V(0, 0, 2 * pair.tolerances().length))));
}

TEST_F(TouchingRegionTest, VertexFacePoint) {
  const ContactRegion r = Region("v-f");
  EXPECT_TRUE(MatricesNear(r.n_B, V::UnitZ(), 1e-12));
  ASSERT_EQ(r.points_B.size(), 1u);
  EXPECT_TRUE(MatricesNear(r.points_B[0], V(50, 40, 20), 1e-9));
  EXPECT_TRUE(MatricesNear(r.p_B, V(50, 40, 20), 1e-9));
}

TEST_F(TouchingRegionTest, EdgeEdgeCrossingPointAndNormal) {
  const ContactRegion r = Region("e-e-c");
  EXPECT_TRUE(MatricesNear(r.n_B, V(1, 0, 1).normalized(), 1e-9));
  ASSERT_EQ(r.points_B.size(), 1u);
  EXPECT_TRUE(MatricesNear(r.points_B[0], V(80, 40, 20), 1e-9));
}

TEST_F(TouchingRegionTest, EdgeEdgeCrossNeedsInteriorPoints) {
  // Slide the cube along its edge until the crossing is within 0.5 tol of the edge's end.
  const auto& c = Case("e-e-c");
  const Polyhedron& A = pair_.moving();
  const Edge& e = A.edge(c.cf[0].a.edge());
  const V d_B = c.X_BA.linear() * e.direction_P;
  // The crossing is at the cube point (-10, -10, 2); the edge's ends are at z = -10 and 10.
  const double tol = pair_.tolerances().length;
  const double to_end = (e.direction_P.z() > 0 ? 8.0 : 12.0);
  EXPECT_TRUE(TouchingRegion(pair_, c.cf[0], testing::Shifted(c.X_BA, -(to_end - 2 * tol) * d_B)));
  EXPECT_FALSE(
      TouchingRegion(pair_, c.cf[0], testing::Shifted(c.X_BA, -(to_end - 0.5 * tol) * d_B)));
}

TEST_F(TouchingRegionTest, FaceEdgeSegmentAcrossTheFace) {
  const ContactRegion r = Region("f-e");
  EXPECT_TRUE(MatricesNear(r.n_B, V(1, 0, 1).normalized(), 1e-9));
  ASSERT_EQ(r.points_B.size(), 2u);
  for (const V& p : r.points_B) {
    EXPECT_NEAR(p.x(), 80.0, 1e-9);
    EXPECT_NEAR(p.z(), 20.0, 1e-9);
  }
  // The L's edge crosses the 20 x 20 face from side to side: at least 20 long, at most the
  // diagonal.
  const double length = (r.points_B[0] - r.points_B[1]).norm();
  EXPECT_GE(length, 20.0 - 1e-9);
  EXPECT_LE(length, 20.0 * std::sqrt(2.0) + 1e-9);
}

TEST_F(TouchingRegionTest, FaceVertexPoint) {
  const ContactRegion r = Region("f-v");
  EXPECT_TRUE(MatricesNear(r.n_B, V(1, -1, 1).normalized(), 1e-9));
  EXPECT_TRUE(MatricesNear(r.points_B[0], V(80, 0, 20), 1e-12));
}

TEST_F(TouchingRegionTest, TwoPlaneContactsHaveTheirOwnNormals) {
  const auto& c = Case("f-f floor + f-f wall");
  ASSERT_EQ(c.cf.size(), 2);
  std::vector<V> normals;
  for (const PrincipalContact& pc : c.cf.pcs()) {
    const auto r = TouchingRegion(pair_, pc, c.X_BA);
    ASSERT_TRUE(r.has_value()) << pc.ToString();
    EXPECT_NEAR(AreaAbout(r->points_B, r->n_B), 400.0, 1e-9);
    normals.push_back(r->n_B);
  }
  EXPECT_NEAR(std::abs(normals[0].dot(normals[1])), 0.0, 1e-12);
}

TEST_F(TouchingRegionTest, RejectsDegenerateKindsAndBadIndices) {
  const Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  EXPECT_THROW(TouchingRegion(
                   pair_, {ElementRef::Vertex(VertexIndex(0)), ElementRef::Edge(EdgeIndex(0))}, X),
               InputError);
  CFPLAN_EXPECT_THROWS_MESSAGE(
      TouchingRegion(pair_, {ElementRef::Edge(EdgeIndex(12)), ElementRef::Face(FaceIndex(0))}, X),
      "A.e12");
  CFPLAN_EXPECT_THROWS_MESSAGE(
      TouchingRegion(pair_, {ElementRef::Face(FaceIndex(0)), ElementRef::Vertex(VertexIndex(12))},
                     X),
      "B.v12");
}

TEST_F(TouchingRegionTest, ClassifyTouchCoversDegenerateTypes) {
  for (const std::string name : {"v-v", "v-e", "e-v", "e-e-t"}) {
    SCOPED_TRACE(name);
    const auto& c = Case(name);
    ASSERT_EQ(c.degenerate.size(), 1u);
    const Contact expected = c.degenerate[0];
    const auto found = ClassifyTouch(pair_, expected.a, expected.b, c.X_BA);
    ASSERT_TRUE(found.has_value());
    EXPECT_EQ(found->type, expected.type);
  }
  // e-e-c through ClassifyTouch, and a non-touching pair.
  const auto& c = Case("e-e-c");
  const auto found = ClassifyTouch(pair_, c.cf[0].a, c.cf[0].b, c.X_BA);
  ASSERT_TRUE(found.has_value());
  EXPECT_EQ(found->type, ContactType::kEdgeEdgeCross);
  EXPECT_FALSE(ClassifyTouch(pair_, c.cf[0].a, c.cf[0].b, Case("none").X_BA).has_value());
}

TEST_F(TouchingRegionTest, EdgeEdgeTouchNeedsPositiveOverlap) {
  // Slide the e-e-t cube along y until its edge only meets the L's edge at the L's end y = 0.
  const auto& c = Case("e-e-t");
  const Contact expected = c.degenerate[0];
  const double tol = pair_.tolerances().length;
  EXPECT_TRUE(ClassifyTouch(pair_, expected.a, expected.b,
                            testing::Shifted(c.X_BA, V(0, -50 + 2 * tol, 0))));
  EXPECT_FALSE(ClassifyTouch(pair_, expected.a, expected.b,
                             testing::Shifted(c.X_BA, V(0, -50 + 0.5 * tol, 0))));
}

}  // namespace
}  // namespace cfplan
