#include "cfplan/core/contact.h"

#include <algorithm>
#include <cctype>

#include "cfplan/core/error.h"
#include "cfplan/core/polyhedron.h"

namespace cfplan {
namespace {

char KindLetter(ElementKind kind) {
  switch (kind) {
    case ElementKind::kVertex: return 'v';
    case ElementKind::kEdge: return 'e';
    case ElementKind::kFace: return 'f';
  }
  return '?';
}

const char* KindWord(ElementKind kind) {
  switch (kind) {
    case ElementKind::kVertex: return "vertices";
    case ElementKind::kEdge: return "edges";
    case ElementKind::kFace: return "faces";
  }
  return "?";
}

std::string Trim(std::string_view s) {
  std::size_t b = 0, e = s.size();
  while (b < e && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1]))) --e;
  return std::string(s.substr(b, e - b));
}

// The element of `kind` whose index is the text form's number `index`.
ElementRef ElementOf(ElementKind kind, int index) {
  switch (kind) {
    case ElementKind::kVertex: return ElementRef::Vertex(VertexIndex(index));
    case ElementKind::kEdge: return ElementRef::Edge(EdgeIndex(index));
    case ElementKind::kFace: return ElementRef::Face(FaceIndex(index));
  }
  return {};
}

// Parses "A.v3" (part 'A') into an element; `pc_text` and `cf_text` name the context in errors.
ElementRef ParseElement(const std::string& token, char part, const Polyhedron* P,
                        const std::string& pc_text, std::string_view cf_text) {
  // Built only for a message: copying the whole CF text for every element was quadratic.
  const auto context = [&] { return internal::StrCat("CF '", cf_text, "': PC '", pc_text, "'"); };
  CFPLAN_THROW_UNLESS(token.size() >= 4 && token[0] == part && token[1] == '.', context(),
                      ": expected '", part, ".<v|e|f><index>', got '", token, "'");
  ElementKind kind = ElementKind::kVertex;
  switch (token[2]) {
    case 'v': kind = ElementKind::kVertex; break;
    case 'e': kind = ElementKind::kEdge; break;
    case 'f': kind = ElementKind::kFace; break;
    default:
      CFPLAN_THROW_UNLESS(false, context(), ": unknown element kind '", token[2], "' in '", token,
                          "' (use v, e or f)");
  }
  const std::string digits = token.substr(3);
  CFPLAN_THROW_UNLESS(
      !digits.empty() && digits.size() <= 9 &&
          std::all_of(digits.begin(), digits.end(),
                      [](char c) { return std::isdigit(static_cast<unsigned char>(c)); }),
      context(), ": '", digits, "' in '", token, "' is not an element index");
  const int index = std::stoi(digits);
  if (P != nullptr) {
    const int n = ElementCount(*P, kind);
    CFPLAN_THROW_UNLESS(
        index < n, context(), ": ", token, " is out of range: part ", part, " has ", n, " ",
        KindWord(kind),
        (n > 0 ? internal::StrCat(" (", KindLetter(kind), "0..", KindLetter(kind), n - 1, ")")
               : std::string()));
  }
  return ElementOf(kind, index);
}

}  // namespace

int ElementCount(const Polyhedron& P, ElementKind kind) {
  switch (kind) {
    case ElementKind::kVertex: return P.num_vertices();
    case ElementKind::kEdge: return P.num_edges();
    case ElementKind::kFace: return P.num_faces();
  }
  return 0;
}

void CheckElementExists(const Polyhedron& P, const ElementRef& element, const char* part) {
  const int count = ElementCount(P, element.kind);
  CFPLAN_THROW_UNLESS(element.is_valid() && element.raw_index() < count, "element ", part, ".",
                      element.ToString(), " does not exist in '", P.name(), "' (", count, " ",
                      KindWord(element.kind), ", valid indices 0..", count - 1, ")");
}

std::string ElementRef::ToString() const { return internal::StrCat(KindLetter(kind), index_); }

const char* ContactTypeName(ContactType type) {
  switch (type) {
    case ContactType::kFaceFace: return "f-f";
    case ContactType::kFaceEdge: return "f-e";
    case ContactType::kEdgeFace: return "e-f";
    case ContactType::kFaceVertex: return "f-v";
    case ContactType::kVertexFace: return "v-f";
    case ContactType::kEdgeEdgeCross: return "e-e-c";
    case ContactType::kEdgeEdgeTouch: return "e-e-t";
    case ContactType::kEdgeVertex: return "e-v";
    case ContactType::kVertexEdge: return "v-e";
    case ContactType::kVertexVertex: return "v-v";
  }
  return "?";
}

bool IsPrincipalType(ContactType type) {
  switch (type) {
    case ContactType::kFaceFace:
    case ContactType::kFaceEdge:
    case ContactType::kEdgeFace:
    case ContactType::kFaceVertex:
    case ContactType::kVertexFace:
    case ContactType::kEdgeEdgeCross: return true;
    default: return false;
  }
}

ContactClass ClassOf(ContactType type) {
  switch (type) {
    case ContactType::kFaceFace: return ContactClass::kPlane;
    case ContactType::kFaceEdge:
    case ContactType::kEdgeFace: return ContactClass::kLine;
    case ContactType::kFaceVertex:
    case ContactType::kVertexFace:
    case ContactType::kEdgeEdgeCross: return ContactClass::kPoint;
    default: break;
  }
  CFPLAN_DEMAND(false, "ClassOf called on degenerate contact type ", ContactTypeName(type));
}

ContactType ContactTypeOf(ElementKind a, ElementKind b) {
  using K = ElementKind;
  if (a == K::kFace && b == K::kFace) return ContactType::kFaceFace;
  if (a == K::kFace && b == K::kEdge) return ContactType::kFaceEdge;
  if (a == K::kEdge && b == K::kFace) return ContactType::kEdgeFace;
  if (a == K::kFace && b == K::kVertex) return ContactType::kFaceVertex;
  if (a == K::kVertex && b == K::kFace) return ContactType::kVertexFace;
  if (a == K::kEdge && b == K::kEdge) return ContactType::kEdgeEdgeCross;
  if (a == K::kEdge && b == K::kVertex) return ContactType::kEdgeVertex;
  if (a == K::kVertex && b == K::kEdge) return ContactType::kVertexEdge;
  return ContactType::kVertexVertex;
}

int ConstraintCount(ContactClass c) {
  switch (c) {
    case ContactClass::kPlane: return 3;
    case ContactClass::kLine: return 2;
    case ContactClass::kPoint: return 1;
  }
  return 0;
}

std::string Contact::ToString() const {
  return internal::StrCat("A.", a.ToString(), "-B.", b.ToString());
}

ContactType PrincipalContact::type() const {
  const ContactType t = ContactTypeOf(a.kind, b.kind);
  CFPLAN_THROW_UNLESS(IsPrincipalType(t), "PC '", ToString(), "' is a degenerate ",
                      ContactTypeName(t), " contact, not a principal contact");
  return t;
}

std::string PrincipalContact::ToString() const {
  return internal::StrCat("A.", a.ToString(), "-B.", b.ToString());
}

ContactFormation::ContactFormation(std::vector<PrincipalContact> pcs) : pcs_(std::move(pcs)) {
  for (const PrincipalContact& pc : pcs_) (void)pc.type();  // Rejects degenerate pairs.
  std::sort(pcs_.begin(), pcs_.end());
  pcs_.erase(std::unique(pcs_.begin(), pcs_.end()), pcs_.end());
}

ContactFormation ContactFormation::Parse(std::string_view text, const Polyhedron* A,
                                         const Polyhedron* B) {
  std::vector<PrincipalContact> pcs;
  const std::string all = Trim(text);
  if (all.empty()) return ContactFormation();
  std::size_t start = 0;
  while (start <= all.size()) {
    const std::size_t plus = all.find('+', start);
    const std::string pc_text = Trim(std::string_view(all).substr(
        start, plus == std::string::npos ? std::string::npos : plus - start));
    CFPLAN_THROW_UNLESS(!pc_text.empty(), "CF '", text, "': empty PC at position ", start,
                        " (PCs are joined by '+', e.g. A.v3-B.f1+A.e7-B.f1)");
    const std::size_t dash = pc_text.find("-B.");
    CFPLAN_THROW_UNLESS(dash != std::string::npos, "CF '", text, "': PC '", pc_text,
                        "' is not of the form A.<kind><index>-B.<kind><index>");
    PrincipalContact pc;
    pc.a = ParseElement(Trim(pc_text.substr(0, dash)), 'A', A, pc_text, text);
    pc.b = ParseElement(Trim(pc_text.substr(dash + 1)), 'B', B, pc_text, text);
    const ContactType t = ContactTypeOf(pc.a.kind, pc.b.kind);
    CFPLAN_THROW_UNLESS(IsPrincipalType(t), "CF '", text, "': PC '", pc_text, "' is a degenerate ",
                        ContactTypeName(t),
                        " contact; a CF holds only f-f, f-e, e-f, f-v, v-f and e-e-c PCs");
    pcs.push_back(pc);
    if (plus == std::string::npos) break;
    start = plus + 1;
  }
  return ContactFormation(std::move(pcs));
}

std::string ContactFormation::ToString() const {
  std::string out;
  for (std::size_t i = 0; i < pcs_.size(); ++i) {
    if (i > 0) out += '+';
    out += pcs_[i].ToString();
  }
  return out;
}

std::string ContactFormation::TypeSummary() const {
  std::vector<std::string> types;
  for (const PrincipalContact& pc : pcs_) types.emplace_back(ContactTypeName(pc.type()));
  std::sort(types.begin(), types.end());
  std::string out;
  for (const std::string& t : types) out += (out.empty() ? "" : "+") + t;
  return out;
}

bool ContactFormation::Contains(const PrincipalContact& pc) const {
  return std::binary_search(pcs_.begin(), pcs_.end(), pc);
}

ContactFormation ContactFormation::With(const PrincipalContact& pc) const {
  std::vector<PrincipalContact> pcs = pcs_;
  pcs.push_back(pc);
  return ContactFormation(std::move(pcs));
}

ContactFormation ContactFormation::Without(const PrincipalContact& pc) const {
  ContactFormation out;
  for (const PrincipalContact& p : pcs_) {
    if (p != pc) out.pcs_.push_back(p);
  }
  return out;
}

}  // namespace cfplan

std::size_t std::hash<cfplan::ContactFormation>::operator()(
    const cfplan::ContactFormation& cf) const noexcept {
  std::size_t h = 0x9e3779b97f4a7c15ull;
  for (const cfplan::PrincipalContact& pc : cf.pcs()) {
    const std::size_t parts[4] = {
        static_cast<std::size_t>(pc.a.kind), static_cast<std::size_t>(pc.a.raw_index()),
        static_cast<std::size_t>(pc.b.kind), static_cast<std::size_t>(pc.b.raw_index())};
    for (std::size_t p : parts) h ^= p + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
  }
  return h;
}
