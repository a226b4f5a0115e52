#pragma once
/// @file
/// Triangle soups of finely tessellated curved solids, generated in memory: test and benchmark
/// input for mesh import at any size (`cfplan bench core`, tests/core/mesh_import_test.cc).

#include <array>
#include <vector>

#include <Eigen/Core>

namespace cfplan {

/// A triangle soup: positions and index triples, each counter-clockwise seen from outside.
struct TriangleSoup {
  /// Vertex positions [model units].
  std::vector<Eigen::Vector3d> points;
  /// Triangles as indices into `points`.
  std::vector<std::array<int, 3>> triangles;
};

/// A geodesic sphere: each face of the icosahedron split into frequency^2 triangles, the
/// vertices pushed onto the sphere. 20 f^2 triangles, 10 f^2 + 2 vertices (shared).
/// @param frequency subdivisions per icosahedron edge, >= 1; @param radius [model units], > 0.
TriangleSoup GenerateIcosphere(int frequency, double radius);

/// A torus of revolution about z (genus 1): `major` segments around the axis, `minor` around
/// the tube; every quad is planar (an isosceles trapezoid) and split into two triangles.
/// 2 major minor triangles, major minor vertices.
/// @param major, minor >= 3; @param major_radius > minor_radius > 0 [model units].
TriangleSoup GenerateTorus(int major, int minor, double major_radius, double minor_radius);

}  // namespace cfplan
