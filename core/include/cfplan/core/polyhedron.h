#pragma once
/// @file
/// A closed, oriented 2-manifold polyhedron with planar polygonal faces (DESIGN.md, Vocabulary):
/// faces may be non-convex and have holes; edges are only the boundaries between two different
/// faces; vertices are only the corners of those edges. Element frames follow Section 2.2 of
/// Ji & Xiao (2000).

#include <array>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "cfplan/core/typed_index.h"

namespace cfplan {

namespace internal {
class PolyhedronBuilder;
}  // namespace internal

/// A vertex: a corner where three or more faces meet.
struct Vertex {
  /// Position in the polyhedron's frame P.
  Eigen::Vector3d p_P;
  /// Unit outward normal: the normalised sum of the outward normals of its faces (paper, fn. 2).
  Eigen::Vector3d n_P;
  /// Incident edges, sorted by index.
  std::vector<EdgeIndex> edges;
  /// Incident faces, sorted by index.
  std::vector<FaceIndex> faces;
};

/// An edge: the straight boundary between two different faces.
struct Edge {
  /// Start and end vertex. The face `left` traverses the edge from `v0` to `v1` in its boundary
  /// loop (counter-clockwise seen from outside), the face `right` from `v1` to `v0`.
  VertexIndex v0, v1;
  FaceIndex left, right;
  /// True when the dihedral angle inside the solid is < pi.
  bool convex = true;
  /// Unit outward normal: the normalised sum of the two faces' outward normals, with its tiny
  /// component along the edge (faces are planar to a tolerance) removed, so n_P ⟂ direction_P.
  Eigen::Vector3d n_P;
  /// Unit direction from v0 to v1.
  Eigen::Vector3d direction_P;
  /// Length [model units].
  double length = 0.0;
};

/// A planar polygonal face, possibly non-convex, possibly with holes.
struct Face {
  /// Boundary loops of vertex indices: `loops[0]` is the outer boundary, counter-clockwise seen
  /// from outside (right-handed about the outward normal); `loops[1..]` are holes, clockwise.
  std::vector<std::vector<VertexIndex>> loops;
  /// Boundary edges, in loop order (outer loop first, then each hole).
  std::vector<EdgeIndex> edges;
  /// Unit outward normal.
  Eigen::Vector3d n_P;
  /// Plane offset: points x of the face satisfy n_P.dot(x) == offset.
  double offset = 0.0;
  /// Triangulation of the face (vertex indices, counter-clockwise about n_P); covers the face
  /// exactly, used for area-uniform point sampling and triangle-level geometry queries.
  std::vector<std::array<VertexIndex, 3>> triangles;
  /// Area [model units^2].
  double area = 0.0;
};

/// A closed polyhedron. A plain value: copyable; element indices are deterministic.
class Polyhedron {
 public:
  Polyhedron() = default;

  /// Builds a polyhedron from polygonal faces.
  ///
  /// Element indices are deterministic: vertices are the kept points in input order (a point
  /// used by exactly two faces, lying on the segment between the same two neighbours in both, is
  /// a collinear mid-edge point and is dropped); faces keep the input order, each loop keeps its
  /// input order and starting point (minus dropped points); edges are numbered in order of first
  /// traversal, scanning faces, loops and loop positions in order, and `v0 -> v1` is the
  /// direction of that first traversal (so `left` is the first face that uses the edge).
  /// Each face's plane has the Newell normal of its loops and the mean offset of its vertices;
  /// the tolerance for planarity and collinearity is `kRelativePolyhedronTolerance` times the
  /// bounding-box diagonal.
  /// @param points vertex positions in frame P; every point must be used by some face.
  /// @param faces per face, its loops of indices into `points`: outer loop counter-clockwise seen
  ///        from outside, then holes clockwise. Collinear mid-edge points are dropped.
  /// @param name names the model in error messages (usually the file path).
  /// @throws InputError naming `name` and the element when the faces do not form a closed,
  ///         oriented 2-manifold (an edge used once or more than twice, a vertex whose faces do
  ///         not form a single fan, a face visiting a point twice), a face is degenerate (zero
  ///         area) or non-planar, two faces sharing an edge are coplanar (they must be one face),
  ///         the surface has more than one connected component, the volume is not positive
  ///         (faces oriented inward), there are fewer than four vertices, or a number is not
  ///         finite.
  static Polyhedron FromPolygons(const std::vector<Eigen::Vector3d>& points,
                                 const std::vector<std::vector<std::vector<int>>>& faces,
                                 const std::string& name);

  /// Name given at construction (file path for imported meshes).
  const std::string& name() const { return name_; }

  int num_vertices() const { return static_cast<int>(vertices_.size()); }
  int num_edges() const { return static_cast<int>(edges_.size()); }
  int num_faces() const { return static_cast<int>(faces_.size()); }

  const Vertex& vertex(VertexIndex v) const { return vertices_[v.value()]; }
  const Edge& edge(EdgeIndex e) const { return edges_[e.value()]; }
  const Face& face(FaceIndex f) const { return faces_[f.value()]; }
  const std::vector<Vertex>& vertices() const { return vertices_; }
  const std::vector<Edge>& edges() const { return edges_; }
  const std::vector<Face>& faces() const { return faces_; }

  /// The edge joining vertices a and b, or an invalid index.
  EdgeIndex FindEdge(VertexIndex a, VertexIndex b) const;

  /// Frame of vertex v in P (paper §2.2): origin at the vertex, orientation of P.
  Eigen::Isometry3d VertexFrame(VertexIndex v) const;
  /// Frame of edge e in P (paper §2.2): origin at v0, +X toward v1, +Z the edge's outward normal,
  /// +Y = Z × X.
  Eigen::Isometry3d EdgeFrame(EdgeIndex e) const;
  /// Frame of face f in P (paper §2.2): origin at loops[0][0], +X toward loops[0][1], +Z the
  /// outward normal, +Y = Z × X.
  Eigen::Isometry3d FaceFrame(FaceIndex f) const;

  /// Axis-aligned bounding box in P.
  const Eigen::AlignedBox3d& bounding_box() const { return bounding_box_; }
  /// Length of the bounding-box diagonal [model units].
  double diagonal() const { return bounding_box_.diagonal().norm(); }
  /// Enclosed volume [model units^3], > 0.
  double volume() const { return volume_; }
  /// Number of hole loops over all faces.
  int num_hole_loops() const;
  /// Genus from the Euler-Poincaré formula V - E + F - H = 2 (1 - g).
  int genus() const;

 private:
  friend class internal::PolyhedronBuilder;

  std::string name_;
  std::vector<Vertex> vertices_;
  std::vector<Edge> edges_;
  std::vector<Face> faces_;
  Eigen::AlignedBox3d bounding_box_;
  double volume_ = 0.0;
};

}  // namespace cfplan
