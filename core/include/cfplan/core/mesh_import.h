#pragma once
/// @file
/// Mesh import: a triangulated OBJ, STL (ASCII or binary), OFF or PLY file into a Polyhedron with
/// exact planar polygonal faces (DESIGN.md, Vocabulary).

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "cfplan/core/polyhedron.h"
#include "cfplan/core/tolerances.h"

namespace cfplan {

/// Options for mesh import.
struct ImportOptions {
  /// Weld and coplanarity tolerance relative to the mesh's bounding-box diagonal.
  double relative_tolerance = kDefaultRelativeImportTolerance;
  /// Uniform scale applied to every coordinate (unit conversion), > 0.
  double scale = 1.0;
  /// When false (default), a triangle lower than the tolerance is a zero-area error; when true,
  /// such slivers (left by T-junction repair in some exporters) are dropped before merging; the
  /// mesh must still close up without them.
  bool drop_degenerate_triangles = false;
  /// Files larger than this [bytes] are refused before reading (default 256 MiB, about 5 million
  /// triangles of OBJ text): a guard against reading a wrong path (a disk image, a log) whole.
  std::uint64_t max_file_bytes = std::uint64_t{256} << 20;
};
using ImportParams [[deprecated("use ImportOptions")]] = ImportOptions;

/// Loads a mesh file into a Polyhedron: welds vertices, groups triangles by supporting plane,
/// merges each group into faces (non-convex, with holes; T-junctions do not matter), fits one
/// plane per face and moves every vertex onto the intersection of its faces' planes.
///
/// Formats, by extension (.obj, .stl, .off, .ply; confirmed or, without one, guessed from the
/// content): Wavefront OBJ, STL (ASCII or binary), OFF (ASCII) and PLY (ASCII or binary), read
/// with CGAL's polygon-soup readers after cfplan's own check of the file. Text coordinates reach
/// the polyhedron exactly as printed (correctly rounded to double; ASCII PLY `float` properties
/// too); binary STL and PLY store float32 by format. Polygons are triangulated in their own
/// plane. Materials (.mtl), normals and texture coordinates are ignored.
///
/// With `tol = relative_tolerance * diagonal` (bounding box of the referenced, scaled vertices):
/// vertices closer than `tol` are welded (greedily, in file order); a triangle lower than `tol`
/// (height over its longest side) is a zero-area error; triangles coplanar to rounding
/// (`kRelativeImportAtomTolerance`, like the halves of a planar quad) form atoms that always stay
/// together; plane groups are seeded at the largest ungrouped atom and grow over atoms sharing a
/// vertex with the group that face the same way and whose corners all lie within `tol` of the
/// group's refitted plane (compared with that plane, not with a neighbour); a group whose face
/// cannot then be made planar with vertices moved at most `tol` (a curved surface tessellated
/// finer than `tol`) falls back to its atoms. Boundary points within `tol` of the segment
/// between their neighbours are dropped unless they are a corner of another face. The result's
/// indices are deterministic for a given file and follow it: vertices in order of first use,
/// faces in order of their first triangle (faces no triangle centroid fell in by smallest
/// vertex), each loop starting at its smallest vertex; edges as in `Polyhedron::FromPolygons`.
/// For a file with one polygon per face (like `data/models/paper/`), face i is the file's i-th
/// polygon. Never prints; logs at debug/trace.
/// @throws InputError naming the file and the problem (with the line for text formats, the
///         element for binary ones): not a regular file (a directory, FIFO or device), larger
///         than `max_file_bytes`, empty, truncated, of unknown format, malformed (a count, number
///         or index that is wrong or out of range, a non-finite or overflowing coordinate), not
///         closed, not manifold, self-intersecting, zero-area faces, fewer than four vertices.
Polyhedron LoadPolyhedron(const std::string& path, const ImportOptions& options = {});

/// The same from a triangle soup already in memory (`max_file_bytes` does not apply).
/// @param points vertex positions; @param triangles index triples into `points`, each
///        counter-clockwise seen from outside.
/// @param name names the mesh in error messages.
/// @throws InputError naming `name`, as LoadPolyhedron.
Polyhedron PolyhedronFromTriangles(const std::vector<Eigen::Vector3d>& points,
                                   const std::vector<std::array<int, 3>>& triangles,
                                   const std::string& name, const ImportOptions& options = {});

}  // namespace cfplan
