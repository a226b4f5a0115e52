#pragma once
/// @file
/// Private helper of mesh import: self-intersection test on a built polyhedron.

#include "cfplan/core/polyhedron.h"

namespace cfplan {
namespace internal {

/// Throws InputError naming `P.name()` and the two faces when an edge of one face crosses the
/// interior of another face that shares no vertex with it (brute force over face pairs with
/// overlapping bounding boxes).
/// @param tolerance length [model units]: crossings within this of a boundary or plane are
///        touching, not crossing.
void ThrowIfSelfIntersecting(const Polyhedron& P, double tolerance);

}  // namespace internal
}  // namespace cfplan
