#pragma once
/// @file
/// Simple solids built exactly from their faces (no mesh file needed): boxes and prisms.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "cfplan/core/polyhedron.h"

namespace cfplan {

/// An axis-aligned box.
/// @param size edge lengths along x, y, z [model units], each > 0.
/// @param center centre of the box in P.
/// Faces in the order -x, +x, -y, +y, -z, +z.
Polyhedron MakeBox(const Eigen::Vector3d& size, const Eigen::Vector3d& center,
                   const std::string& name = "box");

/// A prism: a simple polygon in the xz-plane extruded over y in [0, depth].
/// @param profile_xz the profile's vertices (x, z), counter-clockwise seen from -y; may be
///        non-convex.
/// @param depth extrusion length along +y [model units], > 0.
/// Faces: the front (y = 0), the back (y = depth), then one side per profile edge i -> i + 1.
/// @throws InputError (via Polyhedron::FromPolygons) for a degenerate profile.
Polyhedron MakePrism(const std::vector<Eigen::Vector2d>& profile_xz, double depth,
                     const std::string& name);

}  // namespace cfplan
