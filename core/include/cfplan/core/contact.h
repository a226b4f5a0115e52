#pragma once
/// @file
/// Principal contacts (PCs) and contact formations (CFs) as plain values, with the canonical text
/// form of DESIGN.md: PCs sorted, joined by `+`, each `A.<kind><index>-B.<kind><index>`, e.g.
/// `A.v3-B.f1+A.e7-B.f1`.

#include <cassert>
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "cfplan/core/typed_index.h"

namespace cfplan {

class Polyhedron;

/// Kind of a topological element. The order (vertex < edge < face) is the canonical order.
enum class ElementKind : std::uint8_t { kVertex = 0, kEdge = 1, kFace = 2 };

/// One element of one polyhedron: its kind and its index, typed by the kind (VertexIndex,
/// EdgeIndex or FaceIndex). A default ElementRef has no valid index (e.g. a part as a whole).
class ElementRef {
 public:
  /// The kind (vertex < edge < face is the canonical order).
  ElementKind kind = ElementKind::kVertex;

  /// No element (an invalid vertex index), e.g. a part as a whole.
  constexpr ElementRef() = default;
  /// The vertex, edge or face `i` (an invalid index gives an invalid element of that kind).
  static constexpr ElementRef Vertex(VertexIndex i) { return {ElementKind::kVertex, i.value()}; }
  static constexpr ElementRef Edge(EdgeIndex i) { return {ElementKind::kEdge, i.value()}; }
  static constexpr ElementRef Face(FaceIndex i) { return {ElementKind::kFace, i.value()}; }
  // Another kind's index is a compile error (not a conversion through int).
  template <typename Tag>
  static ElementRef Vertex(TypedIndex<Tag>) = delete;
  template <typename Tag>
  static ElementRef Edge(TypedIndex<Tag>) = delete;
  template <typename Tag>
  static ElementRef Face(TypedIndex<Tag>) = delete;
  /// The raw-int spellings of 0.1.0, kept until 1.0.
  [[deprecated("pass a VertexIndex")]] static constexpr ElementRef Vertex(int i) {
    return Vertex(VertexIndex(i));
  }
  [[deprecated("pass an EdgeIndex")]] static constexpr ElementRef Edge(int i) {
    return Edge(EdgeIndex(i));
  }
  [[deprecated("pass a FaceIndex")]] static constexpr ElementRef Face(int i) {
    return Face(FaceIndex(i));
  }

  /// The vertex's index. @pre kind == kVertex (asserted in debug builds).
  VertexIndex vertex() const {
    assert(kind == ElementKind::kVertex && "ElementRef::vertex() of an edge or a face");
    return VertexIndex(index_);
  }
  /// The edge's index. @pre kind == kEdge (asserted in debug builds).
  EdgeIndex edge() const {
    assert(kind == ElementKind::kEdge && "ElementRef::edge() of a vertex or a face");
    return EdgeIndex(index_);
  }
  /// The face's index. @pre kind == kFace (asserted in debug builds).
  FaceIndex face() const {
    assert(kind == ElementKind::kFace && "ElementRef::face() of a vertex or an edge");
    return FaceIndex(index_);
  }
  /// True when the index is non-negative (an element, not a part as a whole).
  constexpr bool is_valid() const { return index_ >= 0; }
  /// The index as a plain int, whatever the kind: for printing, hashing and serialisation only
  /// (index arrays through vertex(), edge() and face()).
  constexpr int raw_index() const { return index_; }

  /// `v3`, `e7`, `f1`.
  std::string ToString() const;
  constexpr bool operator==(const ElementRef& o) const {
    return kind == o.kind && index_ == o.index_;
  }
  constexpr bool operator!=(const ElementRef& o) const { return !(*this == o); }
  constexpr bool operator<(const ElementRef& o) const {
    return kind != o.kind ? kind < o.kind : index_ < o.index_;
  }

 private:
  constexpr ElementRef(ElementKind k, int index) : kind(k), index_(index) {}

  int index_ = -1;
};

/// Type of a contact between an element of A (first) and one of B (second) (paper Fig. 1).
enum class ContactType : std::uint8_t {
  kFaceFace,       ///< f-f, plane PC
  kFaceEdge,       ///< f-e, line PC
  kEdgeFace,       ///< e-f, line PC
  kFaceVertex,     ///< f-v, point PC
  kVertexFace,     ///< v-f, point PC
  kEdgeEdgeCross,  ///< e-e-c, point PC
  kEdgeEdgeTouch,  ///< e-e-t, degenerate: parallel edges overlapping along a segment
  kEdgeVertex,     ///< e-v, degenerate
  kVertexEdge,     ///< v-e, degenerate
  kVertexVertex,   ///< v-v, degenerate
};

/// Region of contact of a non-degenerate PC (paper §2.1).
enum class ContactClass : std::uint8_t { kPlane, kLine, kPoint };

/// The paper's short name: "f-f", "e-f", "e-e-c", "v-v", ...
const char* ContactTypeName(ContactType type);
/// True for the six non-degenerate types.
bool IsPrincipalType(ContactType type);
/// Plane (f-f), line (e-f, f-e) or point (v-f, f-v, e-e-c). @pre IsPrincipalType(type).
ContactClass ClassOf(ContactType type);
/// The contact type for elements of kinds a (of A) and b (of B); e-e gives kEdgeEdgeCross.
ContactType ContactTypeOf(ElementKind a, ElementKind b);
/// Number of scalar contact constraints of a PC class: point 1, line 2, plane 3.
int ConstraintCount(ContactClass c);

/// Number of elements of `kind` in P.
int ElementCount(const Polyhedron& P, ElementKind kind);

/// Checks that `element` exists in P.
/// @param part "A" or "B", for the message.
/// @throws InputError naming the element, the model and the valid index range.
void CheckElementExists(const Polyhedron& P, const ElementRef& element, const char* part);

/// A contact between element `a` of the moving part A and element `b` of the fixed part B.
struct Contact {
  ElementRef a;
  ElementRef b;
  ContactType type = ContactType::kVertexFace;
  /// `A.v3-B.f1` (the type is implied by the kinds except for e-e, written the same way).
  std::string ToString() const;
  bool operator==(const Contact& o) const { return a == o.a && b == o.b && type == o.type; }
  bool operator<(const Contact& o) const {
    if (a != o.a) return a < o.a;
    if (b != o.b) return b < o.b;
    return type < o.type;
  }
};

/// A non-degenerate principal contact uA-uB. For two edges it is always e-e-c.
struct PrincipalContact {
  ElementRef a;
  ElementRef b;

  /// f-f, f-e, e-f, f-v, v-f or e-e-c. @throws InputError for v-v, v-e and e-v pairs.
  ContactType type() const;
  ContactClass contact_class() const { return ClassOf(type()); }
  /// Degrees of freedom of the PC alone (plane 3, line 4, point 5).
  int dof() const { return 6 - ConstraintCount(contact_class()); }
  /// `A.v3-B.f1`.
  std::string ToString() const;
  bool operator==(const PrincipalContact& o) const { return a == o.a && b == o.b; }
  bool operator!=(const PrincipalContact& o) const { return !(*this == o); }
  bool operator<(const PrincipalContact& o) const { return a != o.a ? a < o.a : b < o.b; }
};

/// A contact formation: a set of PCs, kept sorted and unique (the canonical order).
class ContactFormation {
 public:
  ContactFormation() = default;
  /// @throws InputError when a PC has a degenerate pair of kinds.
  explicit ContactFormation(std::vector<PrincipalContact> pcs);

  /// Parses the canonical text form (order and repeated PCs are normalised).
  /// @param A, B when non-null, element indices are checked against them.
  /// @throws InputError naming the offending PC and, for a bad index, the valid range.
  static ContactFormation Parse(std::string_view text, const Polyhedron* A = nullptr,
                                const Polyhedron* B = nullptr);

  /// The canonical text form; "" for the empty CF (no contact).
  std::string ToString() const;
  /// The PC types, sorted and joined by '+', e.g. "e-f+f-f"; "" for the empty CF.
  std::string TypeSummary() const;

  const std::vector<PrincipalContact>& pcs() const { return pcs_; }
  int size() const { return static_cast<int>(pcs_.size()); }
  bool empty() const { return pcs_.empty(); }
  const PrincipalContact& operator[](int i) const { return pcs_[i]; }
  bool Contains(const PrincipalContact& pc) const;
  /// This CF with `pc` added (no-op when present).
  ContactFormation With(const PrincipalContact& pc) const;
  /// This CF with `pc` removed (no-op when absent).
  ContactFormation Without(const PrincipalContact& pc) const;

  bool operator==(const ContactFormation& o) const { return pcs_ == o.pcs_; }
  bool operator!=(const ContactFormation& o) const { return pcs_ != o.pcs_; }
  bool operator<(const ContactFormation& o) const { return pcs_ < o.pcs_; }

 private:
  std::vector<PrincipalContact> pcs_;
};

}  // namespace cfplan

template <>
struct std::hash<cfplan::ContactFormation> {
  std::size_t operator()(const cfplan::ContactFormation& cf) const noexcept;
};
