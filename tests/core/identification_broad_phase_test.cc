// Identification classifies only the elements of the triangle pairs its broad phase (the parts'
// triangle hierarchies) finds near the other part. Judged here against the definition: every
// element pair of A and B classified (ClassifyTouch), the dominated ones removed — on curved
// parts of many faces, at poses where elements of every kind touch, crossing or not.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "cfplan/core/contact_geometry.h"
#include "cfplan/core/element_topology.h"
#include "cfplan/core/identification.h"
#include "cfplan/core/mesh_generators.h"
#include "cfplan/core/mesh_import.h"
#include "cfplan/core/primitives.h"
#include "cfplan/core/random.h"
#include "test_utilities/model_fixtures.h"
#include "test_utilities/sanitizer.h"

namespace cfplan {
namespace {

std::vector<ElementRef> AllElements(const Polyhedron& P) {
  std::vector<ElementRef> out;
  for (VertexIndex i(0); i < P.num_vertices(); ++i) out.push_back(ElementRef::Vertex(i));
  for (EdgeIndex i(0); i < P.num_edges(); ++i) out.push_back(ElementRef::Edge(i));
  for (FaceIndex i(0); i < P.num_faces(); ++i) out.push_back(ElementRef::Face(i));
  return out;
}

// Identification by its definition: the touching pairs not dominated by another touching pair,
// as text (principal contacts, then degenerate ones).
std::string IdentifyByDefinition(const ContactPair& pair, const Eigen::Isometry3d& X_BA) {
  std::vector<Contact> touching;
  for (ElementRef a : AllElements(pair.moving())) {
    for (ElementRef b : AllElements(pair.fixed())) {
      if (auto c = ClassifyTouch(pair, a, b, X_BA)) touching.push_back(*c);
    }
  }
  std::vector<PrincipalContact> principal;
  std::vector<Contact> degenerate;
  for (const Contact& c : touching) {
    bool dominated = false;
    for (const Contact& d : touching) {
      dominated = dominated || (!(d.a == c.a && d.b == c.b) && InClosure(pair.moving(), c.a, d.a) &&
                                InClosure(pair.fixed(), c.b, d.b));
    }
    if (dominated) continue;
    if (IsPrincipalType(c.type)) {
      principal.push_back(PrincipalContact{c.a, c.b});
    } else {
      degenerate.push_back(c);
    }
  }
  std::sort(degenerate.begin(), degenerate.end());
  std::string text = ContactFormation(std::move(principal)).ToString() + " |";
  for (const Contact& c : degenerate) text += " " + c.ToString();
  return text;
}

std::string IdentifyText(const ContactPair& pair, const Eigen::Isometry3d& X_BA) {
  const Identification id = Identify(pair, X_BA);
  std::string text = id.cf.ToString() + " |";
  for (const Contact& c : id.degenerate) text += " " + c.ToString();
  return text;
}

// A point of element u of P: a vertex, a point along an edge, a point inside a face's triangle.
Eigen::Vector3d PointOf(const Polyhedron& P, ElementRef u, RandomGenerator& random) {
  switch (u.kind) {
    case ElementKind::kVertex: return P.vertex(u.vertex()).p_P;
    case ElementKind::kEdge: {
      const Edge& e = P.edge(u.edge());
      return P.vertex(e.v0).p_P +
             random.Uniform(0.1, 0.9) * (P.vertex(e.v1).p_P - P.vertex(e.v0).p_P);
    }
    case ElementKind::kFace: break;
  }
  const Face& f = P.face(u.face());
  const auto& t = f.triangles[random.UniformIndex(f.triangles.size())];
  double s = random.Uniform01(), r = random.Uniform01();
  if (s + r > 1.0) s = 1.0 - s, r = 1.0 - r;
  return P.vertex(t[0]).p_P + s * (P.vertex(t[1]).p_P - P.vertex(t[0]).p_P) +
         r * (P.vertex(t[2]).p_P - P.vertex(t[0]).p_P);
}

// Poses where a random element of A meets a random element of B at a point, at a random
// orientation (the parts may cross elsewhere: every touching pair counts).
void ExpectIdentifyMatchesDefinition(const ContactPair& pair, int poses, std::uint64_t seed) {
  RandomGenerator random(seed);
  const std::vector<ElementRef> elements_A = AllElements(pair.moving());
  const std::vector<ElementRef> elements_B = AllElements(pair.fixed());
  for (int k = 0; k < poses; ++k) {
    const ElementRef a = elements_A[random.UniformIndex(elements_A.size())];
    const ElementRef b = elements_B[random.UniformIndex(elements_B.size())];
    Eigen::Isometry3d X_BA = Eigen::Isometry3d::Identity();
    X_BA.linear() =
        Eigen::Quaterniond(random.Normal(), random.Normal(), random.Normal(), random.Normal())
            .normalized()
            .toRotationMatrix();
    X_BA.translation() =
        PointOf(pair.fixed(), b, random) - X_BA.linear() * PointOf(pair.moving(), a, random);
    SCOPED_TRACE("pose " + std::to_string(k) + ": " + a.ToString() + " at " + b.ToString());
    const std::string by_definition = IdentifyByDefinition(pair, X_BA);
    // A vertex at a point of b, or two edges through one point, touch; an edge or a face
    // crossing a face at a point need not.
    const bool must_touch = a.kind == ElementKind::kVertex || b.kind == ElementKind::kVertex ||
                            (a.kind == ElementKind::kEdge && b.kind == ElementKind::kEdge);
    if (must_touch) {
      EXPECT_NE(by_definition, " |") << "a meets b by construction";
    }
    EXPECT_EQ(IdentifyText(pair, X_BA), by_definition);
  }
}

using testing::Icosphere;
using testing::Torus;

TEST(IdentificationBroadPhase, IcosphereAgainstTorusMatchesTheDefinition) {
  const ContactPair pair(Icosphere(2, 2.5), Torus(10, 6, 3.0, 1.2));
  ExpectIdentifyMatchesDefinition(pair, testing::SweepCount(40, 8), 1);
}

TEST(IdentificationBroadPhase, TorusAgainstBoxMatchesTheDefinition) {
  const ContactPair pair(Torus(8, 6, 3.0, 1.2), MakeBox({6.2, 4.8, 1.25}, {0.0, 0.0, -0.625}));
  ExpectIdentifyMatchesDefinition(pair, testing::SweepCount(40, 8), 2);
}

// A part resting on one vertex, one edge or one face on a slab: the pose computed from the
// element's own coordinates, so the contact is exact; the CF names that element.
TEST(IdentificationBroadPhase, IcosphereRestingOnASlabTouchesWithTheLowestElement) {
  const ContactPair pair(Icosphere(7, 2.5), MakeBox({12.0, 12.0, 0.5}, {0.0, 0.0, -0.25}));
  const Polyhedron& A = pair.moving();
  for (const ElementRef u : {ElementRef::Vertex(VertexIndex(0)), ElementRef::Edge(EdgeIndex(0)),
                             ElementRef::Face(FaceIndex(0))}) {
    // A face's normal, or the direction from the centre to a vertex or an edge's middle (at
    // right angles to the edge: its ends are on the sphere), turned to -z.
    const ElementClosure closure = ClosureOf(A, u);
    Eigen::Vector3d middle = Eigen::Vector3d::Zero();
    for (int v : closure.vertices) middle += A.vertex(VertexIndex(v)).p_P;
    middle /= static_cast<double>(closure.vertices.size());
    const Eigen::Vector3d down = u.kind == ElementKind::kFace ? A.face(u.face()).n_P : middle;
    Eigen::Isometry3d X_BA = Eigen::Isometry3d::Identity();
    X_BA.linear() = Eigen::Quaterniond::FromTwoVectors(down, -Eigen::Vector3d::UnitZ()).matrix();
    X_BA.translation() = -(X_BA.linear() * A.vertex(VertexIndex(closure.vertices.front())).p_P);
    const ContactFormation cf = Identify(pair, X_BA).cf;
    ASSERT_EQ(cf.size(), 1u) << u.ToString() << ": " << cf.ToString();
    EXPECT_EQ(cf.pcs()[0].a, u) << cf.ToString();
    EXPECT_EQ(cf.pcs()[0].b, ElementRef::Face(FaceIndex(5)))
        << cf.ToString();  // the slab's +z face
    EXPECT_EQ(IdentifyText(pair, X_BA), IdentifyByDefinition(pair, X_BA));
    // Lifted by twice the tolerance, nothing touches.
    X_BA.translation().z() += 2.0 * pair.tolerances().length;
    EXPECT_TRUE(Identify(pair, X_BA).cf.empty());
  }
}

}  // namespace
}  // namespace cfplan
