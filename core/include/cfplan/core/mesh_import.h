#pragma once
/// @file
/// Mesh import: a triangulated OBJ, STL (ASCII or binary), OFF or PLY file into a Polyhedron with
/// exact planar polygonal faces (DESIGN.md, Vocabulary).

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "cfplan/core/polyhedron.h"
#include "cfplan/core/tolerances.h"

namespace cfplan {

/// Options for mesh import.
struct ImportParams {
  /// Weld and coplanarity tolerance relative to the mesh's bounding-box diagonal.
  double relative_tolerance = kDefaultRelativeImportTolerance;
  /// Uniform scale applied to every coordinate (unit conversion), > 0.
  double scale = 1.0;
  /// When false (default), a triangle lower than the tolerance is a zero-area error; when true,
  /// such slivers (left by T-junction repair in some exporters) are dropped before merging; the
  /// mesh must still close up without them.
  bool drop_degenerate_triangles = false;
  /// Largest mesh file accepted [bytes] (bounded resources); a larger file is an error.
  std::uint64_t max_file_bytes = std::uint64_t{1} << 30;
};

/// Loads a mesh file (format from its content/extension, via assimp) into a Polyhedron: welds
/// vertices, groups triangles by supporting plane, merges each group into faces (non-convex,
/// with holes; T-junctions do not matter), fits one plane per face and moves every vertex onto
/// the intersection of its faces' planes.
///
/// With `tol = relative_tolerance * diagonal` (bounding box of the referenced, scaled vertices):
/// vertices closer than `tol` are welded (greedily, in file order); a triangle lower than `tol`
/// (height over its longest side) is a zero-area error; planes are seeded at the largest
/// ungrouped triangle and take every triangle facing the same way whose three corners lie within
/// `tol` of the refitted plane; boundary points within `tol` of the segment between their
/// neighbours are dropped unless they are a corner of another face. The result's indices are
/// deterministic for a given file and follow it: vertices in order of first use, faces in order
/// of their first triangle (coplanar faces of one plane by smallest vertex), each loop starting at
/// its smallest vertex; edges as in `Polyhedron::FromPolygons`. For a file with one polygon per
/// face (like `data/models/paper/`), face i is the file's i-th polygon.
/// Materials (.mtl) are not needed. Never prints; logs at debug/trace.
/// @throws InputError naming the file and the problem: unreadable, not closed, not manifold,
///         self-intersecting, zero-area faces, fewer than four vertices, non-finite numbers.
Polyhedron LoadPolyhedron(const std::string& path, const ImportParams& params = {});

/// The same from a triangle soup already in memory.
/// @param points vertex positions; @param triangles index triples into `points`.
/// @param name names the mesh in error messages.
Polyhedron PolyhedronFromTriangles(const std::vector<Eigen::Vector3d>& points,
                                   const std::vector<std::array<int, 3>>& triangles,
                                   const std::string& name, const ImportParams& params = {});

}  // namespace cfplan
