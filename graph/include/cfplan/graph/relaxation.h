#pragma once
/// @file
/// The less-constrained neighbours of a contact formation (DESIGN.md, "Contact-state graph",
/// step 2): the candidates a divide-and-merge generator grows a CF's relaxation graph from.

#include <string>
#include <vector>

#include "cfplan/core/contact.h"
#include "cfplan/core/polyhedron.h"

namespace cfplan {

/// How a neighbour relaxes its parent CF.
enum class RelaxationKind {
  kDropPc,     ///< one PC removed
  kReplacePc,  ///< one PC replaced by a topological neighbour of lower dimension
};

/// "drop" or "replace".
const char* RelaxationKindName(RelaxationKind kind);

/// A less-constrained neighbour of a CF.
struct Relaxation {
  /// The neighbour, in canonical form.
  ContactFormation cf;
  RelaxationKind kind = RelaxationKind::kDropPc;
  /// The parent's PC that was dropped or replaced.
  PrincipalContact from;
  /// The PC that replaced it (kReplacePc only).
  PrincipalContact to;
};

/// The topological neighbours of one PC, one dimension lower on one side (DESIGN.md):
/// f-f -> e-f (each boundary edge of A's face) and f-e (each boundary edge of B's face);
/// e-f -> v-f (each end of A's edge) and e-e-c (each boundary edge of B's face);
/// f-e -> f-v (each end of B's edge) and e-e-c (each boundary edge of A's face);
/// v-f, f-v and e-e-c have none (a lower one would be a degenerate contact). Only convex edges
/// are proposed: a line or edge-edge PC on a reflex edge always penetrates locally (the part
/// fills more than a half-space about the edge). Sorted, unique.
/// @throws InputError when an element of `pc` does not exist in A or B.
std::vector<PrincipalContact> TopologicalNeighbours(const Polyhedron& A, const Polyhedron& B,
                                                    const PrincipalContact& pc);

/// Every less-constrained neighbour of `cf`: each PC dropped (when `cf` has two or more PCs; the
/// empty CF, free space, is not a neighbour), and each PC replaced by each of its topological
/// neighbours, unless the replacement is already a PC of `cf`. Sorted by CF, unique by CF (the
/// first relaxation that yields a CF is kept). Geometry is not consulted: which neighbours are
/// realisable is decided by finding a seed configuration for them.
/// @throws InputError when an element of `cf` does not exist in A or B.
std::vector<Relaxation> LessConstrainedNeighbours(const Polyhedron& A, const Polyhedron& B,
                                                  const ContactFormation& cf);

}  // namespace cfplan
