#pragma once
/// @file
/// A convex polytope given by its vertices only; its faces and edges are found by brute force
/// (supporting planes through vertex triples), independently of `Polyhedron`'s construction. The
/// constructed-contact generator places these shapes against B by reasoning on this description.

#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "cfplan/core/polyhedron.h"

namespace cfplan::testing {

/// A convex polytope in its own frame.
struct ConvexShape {
  /// One face: outward unit normal, plane offset (n . x = offset) and its vertices,
  /// counter-clockwise about n.
  struct Facet {
    Eigen::Vector3d n;
    double offset = 0.0;
    std::vector<int> loop;
  };
  std::string name;
  std::vector<Eigen::Vector3d> points;
  std::vector<Facet> faces;
  /// edges[i]: the two vertices of edge i; edge_faces[i]: its two faces.
  std::vector<std::array<int, 2>> edges;
  std::vector<std::array<int, 2>> edge_faces;

  /// The convex hull of `points`, each of which must be a corner of it.
  static ConvexShape FromPoints(std::string name, std::vector<Eigen::Vector3d> points);
  /// The faces containing vertex v.
  std::vector<int> FacesOfVertex(int v) const;
  /// The edge joining vertices a and b, or -1.
  int EdgeBetween(int a, int b) const;
  /// The face whose vertices are exactly `vertices` (any order), or -1.
  int FaceWith(std::vector<int> vertices) const;
  /// Largest distance between two vertices.
  double Size() const;
  /// The same polytope as a Polyhedron (through Polyhedron::FromPolygons).
  Polyhedron ToPolyhedron() const;
};

}  // namespace cfplan::testing
