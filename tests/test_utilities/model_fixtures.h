#pragma once
/// @file
/// Test access to the data models under `CFPLAN_DATA_DIR/models` and small programmatic models.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "cfplan/core/polyhedron.h"

namespace cfplan {
namespace testing {

/// Absolute path of a model, e.g. `ModelPath("paper/cube.obj")`.
/// @param name path relative to `data/models`.
std::string ModelPath(const std::string& name);

/// Loads a model through the real import path (`LoadPolyhedron`).
/// @param name path relative to `data/models`, e.g. "paper/l_shape.obj".
Polyhedron LoadModel(const std::string& name);

/// Every mesh file (.obj, .stl, .off, .ply) under `data/models`, as names relative to it, sorted.
std::vector<std::string> AllModelNames();

/// An axis-aligned box built with `Polyhedron::FromPolygons`.
/// @param size edge lengths along x, y, z [model units], each > 0.
/// @param center box centre in the polyhedron's frame.
/// Vertex i has coordinate signs (x: bit 0, y: bit 1, z: bit 2; set = +), faces in the order
/// -x, +x, -y, +y, -z, +z.
Polyhedron MakeBox(const Eigen::Vector3d& size,
                   const Eigen::Vector3d& center = Eigen::Vector3d::Zero());

/// A prism: the polygon `profile_xz` (counter-clockwise in the (x, z) plane, i.e. seen from -y)
/// at y = 0 extruded to y = `depth`, built with `Polyhedron::FromPolygons`.
/// Points 0..n-1 are the profile at y = 0, n..2n-1 at y = depth; faces: front (y = 0), back
/// (y = depth), then the side face of profile edge i -> i+1 for each i.
Polyhedron MakePrism(const std::vector<Eigen::Vector2d>& profile_xz, double depth,
                     const std::string& name = "prism");

/// A generated icosphere (GenerateIcosphere: 20 f^2 triangles, each its own face) imported by
/// PolyhedronFromTriangles.
Polyhedron Icosphere(int frequency, double radius);

/// A generated torus (GenerateTorus: major x minor quads) imported by PolyhedronFromTriangles.
Polyhedron Torus(int major, int minor, double major_radius, double minor_radius);

}  // namespace testing
}  // namespace cfplan
