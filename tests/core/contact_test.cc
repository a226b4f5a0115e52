#include "cfplan/core/contact.h"

#include <type_traits>
#include <unordered_set>
#include <utility>

#include <gtest/gtest.h>

#include "cfplan/core/polyhedron.h"
#include "test_utilities/expect.h"

namespace cfplan {
namespace {

// ElementRef::Face takes a FaceIndex; an edge's or a vertex's index does not compile (detected
// here without compiling it), and neither does a conversion through int.
template <typename Index, typename = void>
struct FaceTakes : std::false_type {};
template <typename Index>
struct FaceTakes<Index, std::void_t<decltype(ElementRef::Face(std::declval<Index>()))>>
    : std::true_type {};
static_assert(FaceTakes<FaceIndex>::value);
static_assert(!FaceTakes<EdgeIndex>::value && !FaceTakes<VertexIndex>::value);

TEST(ElementRef, GivesBackTheTypedIndexOfItsKind) {
  const ElementRef v = ElementRef::Vertex(VertexIndex(3));
  EXPECT_EQ(v.kind, ElementKind::kVertex);
  EXPECT_EQ(v.vertex(), VertexIndex(3));
  EXPECT_EQ(v.raw_index(), 3);
  EXPECT_EQ(ElementRef::Edge(EdgeIndex(7)).edge(), EdgeIndex(7));
  EXPECT_EQ(ElementRef::Face(FaceIndex(1)).face(), FaceIndex(1));
  EXPECT_EQ(ElementRef::Face(FaceIndex(1)).ToString(), "f1");
  EXPECT_EQ(ContactFormation::Parse("A.e7-B.f1")[0].a, ElementRef::Edge(EdgeIndex(7)));
  EXPECT_TRUE(v.is_valid());
  EXPECT_FALSE(ElementRef().is_valid());
  EXPECT_FALSE(ElementRef::Face(FaceIndex()).is_valid());
  // Same index, other kind: another element, ordered by kind first.
  EXPECT_NE(ElementRef::Vertex(VertexIndex(1)), ElementRef::Face(FaceIndex(1)));
  EXPECT_LT(ElementRef::Vertex(VertexIndex(9)), ElementRef::Edge(EdgeIndex(0)));
}

TEST(ContactFormation, ParsePrintRoundTripIsCanonical) {
  const ContactFormation cf = ContactFormation::Parse("A.e7-B.f1 + A.v3-B.f1");
  // Canonical order: by A element (vertex < edge < face, then index), then B element.
  EXPECT_EQ(cf.ToString(), "A.v3-B.f1+A.e7-B.f1");
  EXPECT_EQ(ContactFormation::Parse(cf.ToString()), cf);
  ASSERT_EQ(cf.size(), 2);
  EXPECT_EQ(cf[0].type(), ContactType::kVertexFace);
  EXPECT_EQ(cf[1].type(), ContactType::kEdgeFace);
}

TEST(ContactFormation, DuplicatesCollapseAndOrderDoesNotMatter) {
  const ContactFormation a = ContactFormation::Parse("A.f0-B.f2+A.f1-B.f3+A.f0-B.f2");
  const ContactFormation b = ContactFormation::Parse("A.f1-B.f3+A.f0-B.f2");
  EXPECT_EQ(a, b);
  EXPECT_EQ(a.size(), 2);
  EXPECT_EQ(std::hash<ContactFormation>()(a), std::hash<ContactFormation>()(b));
}

TEST(ContactFormation, EmptyTextIsTheEmptyCf) {
  EXPECT_TRUE(ContactFormation::Parse("").empty());
  EXPECT_TRUE(ContactFormation::Parse("  ").empty());
  EXPECT_EQ(ContactFormation().ToString(), "");
}

TEST(ContactFormation, EveryPrincipalTypeRoundTrips) {
  const char* texts[] = {"A.f0-B.f1", "A.f2-B.e3", "A.e4-B.f5",
                         "A.f6-B.v7", "A.v8-B.f9", "A.e10-B.e11"};
  const ContactType types[] = {ContactType::kFaceFace,   ContactType::kFaceEdge,
                               ContactType::kEdgeFace,   ContactType::kFaceVertex,
                               ContactType::kVertexFace, ContactType::kEdgeEdgeCross};
  const int dofs[] = {3, 4, 4, 5, 5, 5};
  for (int i = 0; i < 6; ++i) {
    const ContactFormation cf = ContactFormation::Parse(texts[i]);
    ASSERT_EQ(cf.size(), 1);
    EXPECT_EQ(cf.ToString(), texts[i]);
    EXPECT_EQ(cf[0].type(), types[i]);
    EXPECT_EQ(cf[0].dof(), dofs[i]) << texts[i];
  }
}

TEST(ContactFormation, BadTextNamesTheOffendingPc) {
  CFPLAN_EXPECT_THROWS_MESSAGE(ContactFormation::Parse("A.v3-B.f1+A.x2-B.f1"), "A.x2-B.f1");
  CFPLAN_EXPECT_THROWS_MESSAGE(ContactFormation::Parse("A.v3-B.f1+A.x2-B.f1"),
                               "unknown element kind 'x'");
  CFPLAN_EXPECT_THROWS_MESSAGE(ContactFormation::Parse("A.v3-B.f1+"), "empty PC");
  CFPLAN_EXPECT_THROWS_MESSAGE(ContactFormation::Parse("A.v3B.f1"), "not of the form");
  CFPLAN_EXPECT_THROWS_MESSAGE(ContactFormation::Parse("A.v-B.f1"), "A.v-B.f1");
  CFPLAN_EXPECT_THROWS_MESSAGE(ContactFormation::Parse("A.v1x-B.f1"), "not an element index");
  CFPLAN_EXPECT_THROWS_MESSAGE(ContactFormation::Parse("B.v1-A.f1"), "not of the form");
}

TEST(ContactFormation, DegeneratePairsAreNotPrincipal) {
  CFPLAN_EXPECT_THROWS_MESSAGE(ContactFormation::Parse("A.v1-B.v2"), "degenerate v-v");
  CFPLAN_EXPECT_THROWS_MESSAGE(ContactFormation::Parse("A.e1-B.v2"), "degenerate e-v");
  CFPLAN_EXPECT_THROWS_MESSAGE(ContactFormation::Parse("A.v1-B.e2"), "degenerate v-e");
  CFPLAN_EXPECT_THROWS_MESSAGE(
      ContactFormation({PrincipalContact{ElementRef::Vertex(VertexIndex(0)),
                                         ElementRef::Vertex(VertexIndex(1))}}),
      "degenerate");
}

TEST(ContactFormation, WithAndWithoutKeepCanonicalOrder) {
  const ContactFormation cf = ContactFormation::Parse("A.f1-B.f0");
  const PrincipalContact pc{ElementRef::Vertex(VertexIndex(2)), ElementRef::Face(FaceIndex(3))};
  const ContactFormation more = cf.With(pc);
  EXPECT_EQ(more.ToString(), "A.v2-B.f3+A.f1-B.f0");
  EXPECT_TRUE(more.Contains(pc));
  EXPECT_EQ(more.Without(pc), cf);
  EXPECT_EQ(cf.Without(pc), cf);
}

TEST(ContactTypes, NamesAndClasses) {
  EXPECT_STREQ(ContactTypeName(ContactType::kEdgeEdgeCross), "e-e-c");
  EXPECT_STREQ(ContactTypeName(ContactType::kEdgeEdgeTouch), "e-e-t");
  EXPECT_FALSE(IsPrincipalType(ContactType::kEdgeEdgeTouch));
  EXPECT_EQ(ClassOf(ContactType::kFaceEdge), ContactClass::kLine);
  EXPECT_EQ(ClassOf(ContactType::kEdgeEdgeCross), ContactClass::kPoint);
  EXPECT_EQ(ConstraintCount(ContactClass::kPlane), 3);
  EXPECT_EQ(ContactTypeOf(ElementKind::kEdge, ElementKind::kVertex), ContactType::kEdgeVertex);
}

}  // namespace
}  // namespace cfplan

namespace cfplan {
namespace {

TEST(ContactFormation, TypeSummaryListsSortedTypes) {
  EXPECT_EQ(ContactFormation::Parse("A.f0-B.f2+A.e3-B.f1+A.v1-B.f0").TypeSummary(), "e-f+f-f+v-f");
  EXPECT_EQ(ContactFormation::Parse("A.e1-B.e2").TypeSummary(), "e-e-c");
  EXPECT_EQ(ContactFormation().TypeSummary(), "");
}

}  // namespace
}  // namespace cfplan
