#include "cfplan/core/identification.h"

#include <gtest/gtest.h>

#include "cfplan/core/constants.h"
#include "cfplan/core/contact_geometry.h"
#include "cfplan/core/predicates.h"
#include "cfplan/core/random.h"
#include "test_utilities/contact_fixtures.h"
#include "test_utilities/expect.h"
#include "test_utilities/model_fixtures.h"

namespace cfplan {
namespace {

using testing::ContactCase;

std::string DegenerateText(const std::vector<Contact>& contacts) {
  std::string out;
  for (const Contact& c : contacts) {
    out += std::string(out.empty() ? "" : " ") + c.ToString() + "(" +
           std::string(ContactTypeName(c.type)) + ")";
  }
  return out;
}

class CubeLShape : public ::testing::Test {
 protected:
  CubeLShape() : pair_(testing::CubeLShapePair()) {
    cases_ = testing::CubeLShapeCases(pair_.moving(), pair_.fixed());
  }
  const ContactCase& Case(const std::string& name) const {
    for (const ContactCase& c : cases_) {
      if (c.name == name) return c;
    }
    ADD_FAILURE() << "no case " << name;
    return cases_.front();
  }
  double tol() const { return pair_.tolerances().length; }

  ContactPair pair_;
  std::vector<ContactCase> cases_;
};

TEST_F(CubeLShape, IdentifiesTheContactFormationEachPoseWasBuiltFor) {
  ASSERT_EQ(cases_.size(), 13u);
  for (const ContactCase& c : cases_) {
    SCOPED_TRACE(c.name);
    const Identification id = Identify(pair_, c.X_BA);
    EXPECT_EQ(id.cf.ToString(), c.cf.ToString());
    EXPECT_EQ(DegenerateText(id.degenerate), DegenerateText(c.degenerate));
  }
}

TEST_F(CubeLShape, EveryIdentifiedContactHoldsAndIsPrincipal) {
  for (const ContactCase& c : cases_) {
    SCOPED_TRACE(c.name);
    const Identification id = Identify(pair_, c.X_BA);
    EXPECT_EQ(id.cf.size(), c.cf.size());
    for (const PrincipalContact& pc : id.cf.pcs()) {
      EXPECT_TRUE(TouchingRegion(pair_, pc, c.X_BA).has_value()) << pc.ToString();
      EXPECT_TRUE(PrincipalContactHolds(pair_, pc, c.X_BA)) << pc.ToString();
    }
  }
}

TEST_F(CubeLShape, BoundaryElementsOfAPlaneContactTouchButAreNotPrincipal) {
  const ContactCase& c = Case("f-f floor");
  const PrincipalContact ff = c.cf[0];
  const Polyhedron& A = pair_.moving();
  // The bottom face's edges and vertices touch the floor face but are dominated by f-f.
  const Face& bottom = A.face(ff.a.face());
  for (EdgeIndex e : bottom.edges) {
    const PrincipalContact ef{ElementRef::Edge(e), ff.b};
    EXPECT_TRUE(TouchingRegion(pair_, ef, c.X_BA).has_value()) << ef.ToString();
    EXPECT_FALSE(PrincipalContactHolds(pair_, ef, c.X_BA)) << ef.ToString();
  }
  for (VertexIndex v : bottom.loops[0]) {
    const PrincipalContact vf{ElementRef::Vertex(v), ff.b};
    EXPECT_TRUE(TouchingRegion(pair_, vf, c.X_BA).has_value()) << vf.ToString();
    EXPECT_FALSE(PrincipalContactHolds(pair_, vf, c.X_BA)) << vf.ToString();
  }
  EXPECT_TRUE(PrincipalContactHolds(pair_, ff, c.X_BA));
}

TEST_F(CubeLShape, ToleranceBoundary) {
  for (const std::string name : {"f-f floor", "v-f", "e-f"}) {
    SCOPED_TRACE(name);
    const ContactCase& c = Case(name);
    const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
    EXPECT_EQ(Identify(pair_, testing::Shifted(c.X_BA, 0.5 * tol() * up)).cf, c.cf);
    EXPECT_EQ(Identify(pair_, testing::Shifted(c.X_BA, -0.5 * tol() * up)).cf, c.cf);
    EXPECT_TRUE(Identify(pair_, testing::Shifted(c.X_BA, 2.0 * tol() * up)).cf.empty());
    // Lifted by 10 tol: no contact; pushed in by 10 tol: the pair is not touching either.
    const Identification lifted = Identify(pair_, testing::Shifted(c.X_BA, 10.0 * tol() * up));
    EXPECT_TRUE(lifted.cf.empty());
    EXPECT_TRUE(lifted.degenerate.empty());
    const Eigen::Isometry3d pushed = testing::Shifted(c.X_BA, -10.0 * tol() * up);
    EXPECT_FALSE(Identify(pair_, pushed).cf.Contains(c.cf[0]));
    EXPECT_FALSE(TouchingRegion(pair_, c.cf[0], pushed).has_value());
  }
}

TEST_F(CubeLShape, ToleranceBoundaryAlongEachContactNormal) {
  for (const ContactCase& c : cases_) {
    if (c.cf.size() != 1) continue;
    SCOPED_TRACE(c.name);
    const PrincipalContact pc = c.cf[0];
    const auto region = TouchingRegion(pair_, pc, c.X_BA);
    ASSERT_TRUE(region.has_value());
    const Eigen::Vector3d n = region->n_B;
    for (const double k : {0.5, -0.5}) {
      const Eigen::Isometry3d X = testing::Shifted(c.X_BA, k * tol() * n);
      EXPECT_EQ(Identify(pair_, X).cf, c.cf) << "shift " << k << " tol";
      EXPECT_TRUE(PrincipalContactHolds(pair_, pc, X)) << "shift " << k << " tol";
    }
    for (const double k : {2.0, -10.0}) {
      const Eigen::Isometry3d X = testing::Shifted(c.X_BA, k * tol() * n);
      EXPECT_FALSE(TouchingRegion(pair_, pc, X).has_value()) << "shift " << k << " tol";
      EXPECT_FALSE(PrincipalContactHolds(pair_, pc, X)) << "shift " << k << " tol";
      EXPECT_FALSE(Identify(pair_, X).cf.Contains(pc)) << "shift " << k << " tol";
    }
    EXPECT_TRUE(Identify(pair_, testing::Shifted(c.X_BA, 2.0 * tol() * n)).cf.empty());
  }
}

TEST_F(CubeLShape, NonConvexFaceExcludesItsNotch) {
  const ContactCase& c = Case("v-f non-convex end cap");
  // Move the vertex from (19.9, 0, 19.9) to (20.1, 0, 20.1): outside the L-shaped end cap.
  const Eigen::Isometry3d X = testing::Shifted(c.X_BA, Eigen::Vector3d(0.2, 0, 0.2));
  const Identification id = Identify(pair_, X);
  EXPECT_TRUE(id.cf.empty()) << id.cf.ToString();
  EXPECT_TRUE(id.degenerate.empty());
  EXPECT_FALSE(TouchingRegion(pair_, c.cf[0], X).has_value());
}

TEST_F(CubeLShape, PrincipalContactHoldsRejectsDegeneratePairsOfKinds) {
  CFPLAN_EXPECT_THROWS_MESSAGE(
      PrincipalContactHolds(
          pair_, {ElementRef::Vertex(VertexIndex(0)), ElementRef::Vertex(VertexIndex(0))},
          Eigen::Isometry3d::Identity()),
      "");
  CFPLAN_EXPECT_THROWS_MESSAGE(
      PrincipalContactHolds(pair_,
                            {ElementRef::Vertex(VertexIndex(0)), ElementRef::Face(FaceIndex(99))},
                            Eigen::Isometry3d::Identity()),
      "f99");
}

TEST_F(CubeLShape, RejectsNonRigidPose) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() *= 2.0;
  CFPLAN_EXPECT_THROWS_MESSAGE(Identify(pair_, X), "rigid");
}

Eigen::Matrix3d RandomRotation(RandomGenerator& rng) {
  Eigen::Quaterniond q(rng.Normal(), rng.Normal(), rng.Normal(), rng.Normal());
  return q.normalized().toRotationMatrix();
}

TEST_F(CubeLShape, RandomVertexDownPosesAreVertexFace) {
  // A random orientation has one strictly lowest vertex; put it on the floor.
  RandomGenerator rng(7);
  const Polyhedron& A = pair_.moving();
  const ElementRef floor_top =
      testing::FaceAt(pair_.fixed(), Eigen::Vector3d::UnitZ(), Eigen::Vector3d(50, 40, 20));
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::Matrix3d R = RandomRotation(rng);
    VertexIndex lowest(0);
    for (VertexIndex v(1); v < A.num_vertices(); ++v) {
      if ((R * A.vertex(v).p_P).z() < (R * A.vertex(lowest).p_P).z()) {
        lowest = v;
      }
    }
    const Eigen::Vector3d target(rng.Uniform(50, 75), rng.Uniform(20, 60), 20);
    const Eigen::Isometry3d X = testing::PoseTaking(R, A.vertex(lowest).p_P, target);
    const ContactFormation expected({{ElementRef::Vertex(lowest), floor_top}});
    const Identification id = Identify(pair_, X);
    EXPECT_EQ(id.cf, expected) << "trial " << trial << ": " << id.cf.ToString();
    EXPECT_TRUE(id.degenerate.empty());
    EXPECT_TRUE(PrincipalContactHolds(pair_, expected[0], X));
  }
}

TEST_F(CubeLShape, RandomEdgeDownAndFaceDownPoses) {
  RandomGenerator rng(11);
  using V = Eigen::Vector3d;
  const Polyhedron& A = pair_.moving();
  const ElementRef floor_top = testing::FaceAt(pair_.fixed(), V::UnitZ(), V(50, 40, 20));
  const ElementRef edge_y = testing::EdgeAt(A, V(-10, -10, -10), V(-10, 10, -10));
  const ElementRef bottom = testing::FaceAt(A, -V::UnitZ(), V(0, 0, -10));
  for (int trial = 0; trial < 50; ++trial) {
    const double yaw = rng.Uniform(-kPi, kPi);
    const double tilt = rng.Uniform(0.05, kPi / 2 - 0.05);
    const V target(rng.Uniform(50, 60), rng.Uniform(25, 55), 20);
    // Edge down: tilt about the edge (y axis), then yaw about the floor normal.
    const Eigen::Matrix3d R = Eigen::AngleAxisd(yaw, V::UnitZ()).toRotationMatrix() *
                              Eigen::AngleAxisd(-tilt, V::UnitY()).toRotationMatrix();
    const Eigen::Isometry3d X_edge = testing::PoseTaking(R, V(-10, 0, -10), target);
    EXPECT_EQ(Identify(pair_, X_edge).cf, ContactFormation({{edge_y, floor_top}}))
        << "trial " << trial;
    // Face down, yawed.
    const Eigen::Isometry3d X_face = testing::PoseTaking(
        Eigen::AngleAxisd(yaw, V::UnitZ()).toRotationMatrix(), V(0, 0, -10), target);
    EXPECT_EQ(Identify(pair_, X_face).cf, ContactFormation({{bottom, floor_top}}))
        << "trial " << trial;
  }
}

TEST_F(CubeLShape, RandomEdgeCrossings) {
  // Cube edge crossing the L's outer edge at random spins and crossing points.
  RandomGenerator rng(13);
  using V = Eigen::Vector3d;
  const Polyhedron& A = pair_.moving();
  const ElementRef edge_z = testing::EdgeAt(A, V(-10, -10, -10), V(-10, -10, 10));
  const ElementRef outer = testing::EdgeAt(pair_.fixed(), V(80, 0, 20), V(80, 80, 20));
  const PrincipalContact expected{edge_z, outer};
  int checked = 0;
  for (int trial = 0; trial < 50; ++trial) {
    const double spin = rng.Uniform(-kPi, kPi);
    const Eigen::Matrix3d R =
        testing::RotationTaking(V(-1, -1, 0).normalized(), -V(1, 0, 1).normalized(), spin);
    // Skip spins that make the edges nearly parallel (then the cube meets the L elsewhere).
    if (std::abs((R * V::UnitZ()).dot(V::UnitY())) > 0.9) continue;
    const Eigen::Isometry3d X =
        testing::PoseTaking(R, V(-10, -10, rng.Uniform(-9, 9)), V(80, rng.Uniform(25, 55), 20));
    const Identification id = Identify(pair_, X);
    EXPECT_EQ(id.cf, ContactFormation({expected})) << "trial " << trial << ": " << id.cf.ToString();
    EXPECT_TRUE(PrincipalContactHolds(pair_, expected, X));
    ++checked;
  }
  EXPECT_GT(checked, 30);
}

// A point well inside face f of P: the centroid of the face triangle farthest from the face's
// boundary, and that distance.
std::pair<Eigen::Vector3d, double> InteriorPoint(const Polyhedron& P, int f) {
  const Face& face = P.face(FaceIndex(f));
  const auto basis = PlaneBasis(face.n_P);
  Polygon2d polygon;
  for (const auto& loop : face.loops) {
    polygon.emplace_back();
    for (VertexIndex v : loop) {
      const Eigen::Vector3d& p = P.vertex(v).p_P;
      polygon.back().emplace_back(basis[0].dot(p), basis[1].dot(p));
    }
  }
  Eigen::Vector3d best = Eigen::Vector3d::Zero();
  double best_distance = -1.0;
  for (const auto& t : face.triangles) {
    const Eigen::Vector3d c = (P.vertex(t[0]).p_P + P.vertex(t[1]).p_P + P.vertex(t[2]).p_P) / 3;
    const double d = DistanceToBoundary(polygon, {basis[0].dot(c), basis[1].dot(c)});
    if (d > best_distance) {
      best_distance = d;
      best = c;
    }
  }
  return {best, best_distance};
}

TEST(Identify, TinyCubeOnEveryFaceOfEveryDataModel) {
  // A small cube put vertex-down, edge-down and face-down on a point well inside every face of
  // every data model (non-convex faces, faces with holes, imported meshes) touches that face
  // only: v-f, e-f and f-f.
  RandomGenerator rng(17);
  using V = Eigen::Vector3d;
  int checked = 0;
  for (const std::string& name : testing::AllModelNames()) {
    SCOPED_TRACE(name);
    Polyhedron B = testing::LoadModel(name);
    double margin = 0.01 * B.diagonal();
    std::vector<std::pair<V, double>> points;
    for (int f = 0; f < B.num_faces(); ++f) {
      points.push_back(InteriorPoint(B, f));
      margin = std::min(margin, 0.2 * points.back().second);
    }
    ASSERT_GT(margin, 1e-6 * B.diagonal());
    const double h = 0.5 * margin;  // half side of the cube
    const ContactPair pair(testing::MakeBox(V::Constant(2 * h)), std::move(B));
    const Polyhedron& A = pair.moving();
    const ElementRef corner = testing::VertexAt(A, V(-h, -h, -h));
    const ElementRef edge = testing::EdgeAt(A, V(-h, -h, -h), V(h, -h, -h));
    const ElementRef bottom = testing::FaceAt(A, -V::UnitZ(), V(0, 0, -h));
    for (FaceIndex f(0); f < pair.fixed().num_faces(); ++f) {
      const V n = pair.fixed().face(f).n_P;
      const V c = points[f].first;
      const ElementRef face = ElementRef::Face(f);
      const double spin = rng.Uniform(-kPi, kPi);
      const Eigen::Isometry3d X_vertex = testing::PoseTaking(
          testing::RotationTaking(V(-1, -1, -1).normalized(), -n, spin), V(-h, -h, -h), c);
      const Eigen::Isometry3d X_edge = testing::PoseTaking(
          testing::RotationTaking(V(0, -1, -1).normalized(), -n, spin), V(0, -h, -h), c);
      const Eigen::Isometry3d X_face =
          testing::PoseTaking(testing::RotationTaking(-V::UnitZ(), -n, spin), V(0, 0, -h), c);
      EXPECT_EQ(Identify(pair, X_vertex).cf, ContactFormation({{corner, face}})) << "face " << f;
      EXPECT_EQ(Identify(pair, X_edge).cf, ContactFormation({{edge, face}})) << "face " << f;
      EXPECT_EQ(Identify(pair, X_face).cf, ContactFormation({{bottom, face}})) << "face " << f;
      ++checked;
    }
  }
  EXPECT_GT(checked, 100);
}

TEST(Identify, CubeInUChannelGapTouchesThreeFaces) {
  const ContactPair pair(testing::LoadModel("paper/cube.obj"),
                         testing::LoadModel("paper/u_channel.obj"));
  const Polyhedron& A = pair.moving();
  const Polyhedron& B = pair.fixed();
  using V = Eigen::Vector3d;
  // The gap x in [20, 40] is exactly the cube's side: both walls and the base touch.
  const Eigen::Isometry3d X =
      testing::PoseTaking(Eigen::Matrix3d::Identity(), V::Zero(), V(30, 40, 30));
  const ContactFormation expected({
      {testing::FaceAt(A, -V::UnitZ(), V(0, 0, -10)),
       testing::FaceAt(B, V::UnitZ(), V(30, 40, 20))},
      {testing::FaceAt(A, -V::UnitX(), V(-10, 0, 0)),
       testing::FaceAt(B, V::UnitX(), V(20, 40, 40))},
      {testing::FaceAt(A, V::UnitX(), V(10, 0, 0)), testing::FaceAt(B, -V::UnitX(), V(40, 40, 40))},
  });
  const Identification id = Identify(pair, X);
  EXPECT_EQ(id.cf.ToString(), expected.ToString());
  EXPECT_TRUE(id.degenerate.empty());
}

TEST(Identify, HoleBlockFaceExcludesItsHole) {
  const ContactPair pair(testing::LoadModel("paper/cube.obj"), testing::MakeHoleBlock());
  const Polyhedron& A = pair.moving();
  const Polyhedron& B = pair.fixed();
  using V = Eigen::Vector3d;
  const Eigen::Matrix3d R = testing::RotationTaking(V(-1, -1, -1).normalized(), -V::UnitZ(), 0.3);
  const V corner(-10, -10, -10);
  const ElementRef vertex = testing::VertexAt(A, corner);
  const ElementRef top = testing::FaceAt(B, V::UnitZ(), V(10, 10, 20));
  // On the top face, away from the hole: v-f.
  Identification id = Identify(pair, testing::PoseTaking(R, corner, V(20, 20, 20)));
  EXPECT_EQ(id.cf, ContactFormation({{vertex, top}}));
  // Over the hole: no contact at all (the cube hangs into the hole without touching).
  id = Identify(pair, testing::PoseTaking(R, corner, V(40, 40, 20)));
  EXPECT_TRUE(id.cf.empty()) << id.cf.ToString();
  EXPECT_TRUE(id.degenerate.empty());
  // On the hole's rim edge x = 30: degenerate v-e.
  id = Identify(pair, testing::PoseTaking(R, corner, V(30, 40, 20)));
  EXPECT_TRUE(id.cf.empty()) << id.cf.ToString();
  ASSERT_EQ(id.degenerate.size(), 1u);
  EXPECT_EQ(id.degenerate[0].type, ContactType::kVertexEdge);
  EXPECT_EQ(id.degenerate[0].b, testing::EdgeAt(B, V(30, 30, 20), V(30, 50, 20)));
}

}  // namespace
}  // namespace cfplan
