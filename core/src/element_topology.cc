#include "cfplan/core/element_topology.h"

#include <algorithm>

namespace cfplan {
namespace {

bool Holds(const std::vector<int>& sorted, int x) {
  return std::binary_search(sorted.begin(), sorted.end(), x);
}

void SortUnique(std::vector<int>& v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
}

}  // namespace

bool ElementClosure::HasVertex(int v) const { return Holds(vertices, v); }
bool ElementClosure::HasEdge(int e) const { return Holds(edges, e); }
bool ElementClosure::HasFace(int f) const { return Holds(faces, f); }

ElementClosure ClosureOf(const Polyhedron& P, ElementRef e) {
  ElementClosure c;
  switch (e.kind) {
    case ElementKind::kVertex: c.vertices.push_back(e.vertex()); break;
    case ElementKind::kEdge: {
      const Edge& edge = P.edge(e.edge());
      c.edges.push_back(e.edge());
      c.vertices = {edge.v0.value(), edge.v1.value()};
      break;
    }
    case ElementKind::kFace: {
      const Face& face = P.face(e.face());
      c.faces.push_back(e.face());
      for (EdgeIndex ei : face.edges) c.edges.push_back(ei.value());
      for (const auto& loop : face.loops) {
        for (VertexIndex v : loop) c.vertices.push_back(v.value());
      }
      break;
    }
  }
  SortUnique(c.vertices);
  SortUnique(c.edges);
  return c;
}

bool InClosure(const Polyhedron& P, ElementRef x, ElementRef y) {
  if (x == y) return true;
  if (y.kind == ElementKind::kEdge && x.kind == ElementKind::kVertex) {
    const Edge& e = P.edge(y.edge());
    return e.v0 == x.vertex() || e.v1 == x.vertex();
  }
  if (y.kind == ElementKind::kFace) {
    if (x.kind == ElementKind::kEdge) {
      const Edge& e = P.edge(x.edge());
      return e.left == y.face() || e.right == y.face();
    }
    if (x.kind == ElementKind::kVertex) {
      const auto& faces = P.vertex(x.vertex()).faces;
      return std::find(faces.begin(), faces.end(), y.face()) != faces.end();
    }
  }
  return false;
}

std::vector<ElementRef> Cofaces(const Polyhedron& P, ElementRef x) {
  std::vector<ElementRef> out = {x};
  if (x.kind == ElementKind::kVertex) {
    const Vertex& v = P.vertex(x.vertex());
    for (EdgeIndex e : v.edges) out.push_back(ElementRef::Edge(e));
    for (FaceIndex f : v.faces) out.push_back(ElementRef::Face(f));
  } else if (x.kind == ElementKind::kEdge) {
    const Edge& e = P.edge(x.edge());
    out.push_back(ElementRef::Face(e.left));
    out.push_back(ElementRef::Face(e.right));
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::vector<FaceIndex> StarFaces(const Polyhedron& P, ElementRef e) {
  std::vector<FaceIndex> faces;
  if (e.kind == ElementKind::kFace) faces.push_back(e.face());
  for (int v : ClosureOf(P, e).vertices) {
    const std::vector<FaceIndex>& incident = P.vertex(VertexIndex(v)).faces;
    faces.insert(faces.end(), incident.begin(), incident.end());
  }
  std::sort(faces.begin(), faces.end());
  faces.erase(std::unique(faces.begin(), faces.end()), faces.end());
  return faces;
}

}  // namespace cfplan
