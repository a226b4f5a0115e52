#pragma once
/// @file
/// Topological neighbourhoods of an element of a polyhedron, in one place for every module: its
/// closure (the element and its boundary elements), its cofaces (the elements whose closure
/// contains it) and its star faces (paper §3: the faces "directly connected" to it).

#include <vector>

#include "cfplan/core/contact.h"
#include "cfplan/core/polyhedron.h"

namespace cfplan {

/// An element and its boundary elements (indices into the polyhedron), each list sorted.
struct ElementClosure {
  std::vector<int> vertices, edges, faces;
  bool HasVertex(int v) const;
  bool HasEdge(int e) const;
  bool HasFace(int f) const;
};

/// The closure of `e`: a vertex; an edge and its two vertices; a face, its boundary edges and
/// their vertices (holes included).
ElementClosure ClosureOf(const Polyhedron& P, ElementRef e);

/// True when x lies in the closure of y (x == y, or x is a boundary element of y).
bool InClosure(const Polyhedron& P, ElementRef x, ElementRef y);

/// The elements whose closure contains `x` (x itself, then its incident edges and faces), sorted.
std::vector<ElementRef> Cofaces(const Polyhedron& P, ElementRef x);

/// The star of `e` (paper §3, "directly connected"): every face incident to a vertex of e's
/// closure, and e itself when it is a face; sorted.
std::vector<FaceIndex> StarFaces(const Polyhedron& P, ElementRef e);

}  // namespace cfplan
