#pragma once
// Private to cfplan_core: a bounding-volume hierarchy of oriented boxes over one part's face
// triangles, in the part's own frame, built once per ContactPair. Its leaves hold a few triangles
// of one face, so a large planar face is a few flat leaves rather than a subtree per triangle:
// a query against it descends one level where it would descend one per triangle.

#include <array>
#include <vector>

#include <Eigen/Core>

#include "cfplan/core/typed_index.h"

namespace cfplan::internal {

// An oriented box: its axes (orthonormal columns), its centre and half extents along the axes.
struct OrientedBox {
  Eigen::Matrix3d axes;
  Eigen::Vector3d center;
  Eigen::Vector3d extent;
};

// A node of TriangleBvh. The left child of an inner node is the next node; `right` is the other.
struct BvhNode {
  OrientedBox box;
  // extent.squaredNorm(): which of two nodes a descent splits (the larger).
  double size = 0.0;
  // Leaf: its triangles are TriangleBvh::triangles()[begin, begin + count). Inner: count == 0.
  int begin = 0;
  int count = 0;
  int right = -1;
  bool is_leaf() const { return count > 0; }
};

class TriangleBvh {
 public:
  // The most triangles a leaf holds (all of one face).
  static constexpr int kLeafTriangles = 4;

  TriangleBvh() = default;
  // triangles[i]: triangle i's corners in the part's frame; triangle_face[i]: its face.
  TriangleBvh(const std::vector<std::array<Eigen::Vector3d, 3>>& triangles,
              const std::vector<FaceIndex>& triangle_face);

  bool empty() const { return nodes_.empty(); }
  int num_nodes() const { return static_cast<int>(nodes_.size()); }
  const BvhNode& node(int i) const { return nodes_[static_cast<std::size_t>(i)]; }
  // Triangle indices in leaf order (each leaf's a contiguous range).
  const std::vector<int>& triangles() const { return order_; }

 private:
  struct Builder;
  std::vector<BvhNode> nodes_;
  std::vector<int> order_;
};

}  // namespace cfplan::internal
