#include "cfplan/graph/relaxation.h"

#include <set>

#include <gtest/gtest.h>

#include "cfplan/core/error.h"
#include "test_utilities/contact_fixtures.h"
#include "test_utilities/expect.h"

namespace cfplan {
namespace {

using V = Eigen::Vector3d;

class RelaxationTest : public ::testing::Test {
 protected:
  RelaxationTest() : pair_(testing::CubeLShapePair()) {}
  const Polyhedron& A() const { return pair_.moving(); }
  const Polyhedron& B() const { return pair_.fixed(); }
  ElementRef CubeBottom() const { return testing::FaceAt(A(), -V::UnitZ(), V(0, 0, -10)); }
  ElementRef CubeLeft() const { return testing::FaceAt(A(), -V::UnitX(), V(-10, 0, 0)); }
  ElementRef Floor() const { return testing::FaceAt(B(), V::UnitZ(), V(50, 40, 20)); }
  ElementRef Wall() const { return testing::FaceAt(B(), V::UnitX(), V(20, 40, 50)); }
  bool OnFace(const Polyhedron& P, ElementRef edge, ElementRef face) const {
    const Edge& e = P.edge(edge.edge());
    return e.left == face.face() || e.right == face.face();
  }
  // Convex boundary edges of a face.
  static int ConvexEdgesOf(const Polyhedron& P, ElementRef face) {
    int n = 0;
    for (EdgeIndex e : P.face(face.face()).edges) n += P.edge(e).convex;
    return n;
  }
  ContactPair pair_;
};

// f-f: each boundary edge of A's face on B's face (e-f), and A's face on each boundary edge of
// B's face (f-e); a single PC is never dropped (free space is not a neighbour).
TEST_F(RelaxationTest, FaceFaceBecomesEdgeFaceAndFaceEdge) {
  const PrincipalContact ff{CubeBottom(), Floor()};
  const std::vector<Relaxation> n = LessConstrainedNeighbours(A(), B(), ContactFormation({ff}));
  int ef = 0, fe = 0;
  for (const Relaxation& r : n) {
    EXPECT_EQ(r.kind, RelaxationKind::kReplacePc);
    EXPECT_EQ(r.from, ff);
    ASSERT_EQ(r.cf.size(), 1);
    EXPECT_EQ(r.cf[0], r.to);
    if (r.to.type() == ContactType::kEdgeFace) {
      ++ef;
      EXPECT_EQ(r.to.b, Floor());
      EXPECT_TRUE(OnFace(A(), r.to.a, CubeBottom())) << r.cf.ToString();
    } else {
      ASSERT_EQ(r.to.type(), ContactType::kFaceEdge) << r.cf.ToString();
      ++fe;
      EXPECT_EQ(r.to.a, CubeBottom());
      EXPECT_TRUE(OnFace(B(), r.to.b, Floor())) << r.cf.ToString();
    }
  }
  EXPECT_EQ(ef, 4);  // the cube's bottom is a square
  // The floor's edge at the foot of the wall is reflex: no face rests on it alone.
  EXPECT_EQ(fe, ConvexEdgesOf(B(), Floor()));
  EXPECT_EQ(fe, static_cast<int>(B().face(Floor().face()).edges.size()) - 1);
}

// e-f: each end of the edge on the face (v-f), and the edge across each boundary edge of the
// face (e-e-c).
TEST_F(RelaxationTest, EdgeFaceBecomesVertexFaceAndEdgeEdgeCross) {
  const ElementRef ea = testing::EdgeAt(A(), V(-10, -10, -10), V(10, -10, -10));
  const PrincipalContact ef{ea, Floor()};
  const std::vector<PrincipalContact> n = TopologicalNeighbours(A(), B(), ef);
  std::set<ElementRef> ends;
  int eec = 0;
  for (const PrincipalContact& pc : n) {
    if (pc.type() == ContactType::kVertexFace) {
      EXPECT_EQ(pc.b, Floor());
      ends.insert(pc.a);
    } else {
      ASSERT_EQ(pc.type(), ContactType::kEdgeEdgeCross) << pc.ToString();
      EXPECT_EQ(pc.a, ea);
      EXPECT_TRUE(OnFace(B(), pc.b, Floor()));
      ++eec;
    }
  }
  EXPECT_EQ(ends, (std::set<ElementRef>{testing::VertexAt(A(), V(-10, -10, -10)),
                                        testing::VertexAt(A(), V(10, -10, -10))}));
  EXPECT_EQ(eec, ConvexEdgesOf(B(), Floor()));
}

// Point PCs have no principal neighbour of lower dimension; a lone point PC has no neighbour.
TEST_F(RelaxationTest, PointContactsOnlyDrop) {
  const PrincipalContact vf{testing::VertexAt(A(), V(-10, -10, -10)), Floor()};
  const PrincipalContact eec{testing::EdgeAt(A(), V(-10, -10, -10), V(10, -10, -10)),
                             testing::EdgeAt(B(), V(80, 0, 20), V(80, 80, 20))};
  EXPECT_TRUE(TopologicalNeighbours(A(), B(), vf).empty());
  EXPECT_TRUE(TopologicalNeighbours(A(), B(), eec).empty());
  EXPECT_TRUE(LessConstrainedNeighbours(A(), B(), ContactFormation({vf})).empty());
  const std::vector<Relaxation> n =
      LessConstrainedNeighbours(A(), B(), ContactFormation({vf, eec}));
  ASSERT_EQ(n.size(), 2u);
  for (const Relaxation& r : n) EXPECT_EQ(r.kind, RelaxationKind::kDropPc);
}

// Two PCs (the cube in the L's corner): each PC dropped, each replaced while the other stays;
// every neighbour is distinct, differs from the parent and keeps the untouched PC.
TEST_F(RelaxationTest, CornerNeighboursKeepTheOtherPc) {
  const PrincipalContact floor{CubeBottom(), Floor()}, wall{CubeLeft(), Wall()};
  const ContactFormation corner({floor, wall});
  const std::vector<Relaxation> n = LessConstrainedNeighbours(A(), B(), corner);
  std::set<ContactFormation> seen;
  int drops = 0;
  for (const Relaxation& r : n) {
    EXPECT_TRUE(seen.insert(r.cf).second) << "repeated " << r.cf.ToString();
    EXPECT_NE(r.cf, corner);
    const PrincipalContact& kept = r.from == floor ? wall : floor;
    EXPECT_TRUE(r.cf.Contains(kept)) << r.cf.ToString();
    EXPECT_FALSE(r.cf.Contains(r.from)) << r.cf.ToString();
    if (r.kind == RelaxationKind::kDropPc) {
      ++drops;
      EXPECT_EQ(r.cf.size(), 1);
    } else {
      EXPECT_EQ(r.cf.size(), 2);
      EXPECT_TRUE(r.cf.Contains(r.to));
    }
  }
  EXPECT_EQ(drops, 2);
  const size_t replacements =
      TopologicalNeighbours(A(), B(), floor).size() + TopologicalNeighbours(A(), B(), wall).size();
  EXPECT_EQ(n.size(), 2 + replacements);
}

// A replacement that is already a PC of the CF is not a neighbour (the CF would lose a PC
// without being a drop).
TEST_F(RelaxationTest, ReplacementAlreadyPresentIsSkipped) {
  const ElementRef ea = testing::EdgeAt(A(), V(-10, -10, -10), V(10, -10, -10));
  const PrincipalContact ef{ea, Floor()};
  const PrincipalContact vf{testing::VertexAt(A(), V(-10, -10, -10)), Floor()};
  const ContactFormation cf({ef, vf});
  int to_vertex_face = 0;
  for (const Relaxation& r : LessConstrainedNeighbours(A(), B(), cf)) {
    if (r.kind != RelaxationKind::kReplacePc) continue;
    EXPECT_NE(r.to, vf) << r.cf.ToString();
    if (r.from == ef && r.to.type() == ContactType::kVertexFace) ++to_vertex_face;
  }
  EXPECT_EQ(to_vertex_face, 1);  // only the edge's other end
}

TEST_F(RelaxationTest, MissingElementIsAnInputError) {
  const PrincipalContact bad{ElementRef::Face(FaceIndex(A().num_faces())), Floor()};
  CFPLAN_EXPECT_THROWS_MESSAGE(TopologicalNeighbours(A(), B(), bad), "A");
  CFPLAN_EXPECT_THROWS_MESSAGE(LessConstrainedNeighbours(A(), B(), ContactFormation({bad})), "A");
}

}  // namespace
}  // namespace cfplan
