#pragma once
/// @file
/// Triangulation of planar polygons with holes.

#include <array>
#include <vector>

#include <Eigen/Core>

namespace cfplan {

/// Triangulates a simple polygon with holes in the plane.
/// @param loops loops[0] the outer boundary (counter-clockwise), loops[1..] holes (clockwise);
///        no loop self-intersects and holes lie strictly inside the outer loop, disjoint.
/// @returns triangles as indices into the concatenation of the loops, each counter-clockwise;
///          together they cover the polygon exactly (total area equals the polygon's area).
/// @throws InputError when the polygon cannot be triangulated (self-intersecting loops).
std::vector<std::array<int, 3>> TriangulatePolygon(
    const std::vector<std::vector<Eigen::Vector2d>>& loops);

}  // namespace cfplan
