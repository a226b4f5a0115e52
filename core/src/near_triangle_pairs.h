#pragma once
// Private to cfplan_core: the broad phase shared by identification and the penetration tests.
// FCL's BVHs (built once per pair, in each part's frame) propose the triangle pairs of A and B
// that come within a distance, so a query's cost follows the few elements near the other part.

#include <cmath>
#include <utility>
#include <vector>

#include <Eigen/Geometry>
#include <fcl/fcl.h>

#include "stamped_set.h"

namespace cfplan::internal {

// An oriented box of B placed in A's frame: its axes (columns) and centre, its half extents.
struct PlacedBox {
  Eigen::Matrix3d axes;
  Eigen::Vector3d center;
  Eigen::Vector3d extent;
};

inline PlacedBox Place(const Eigen::Matrix3d& R, const Eigen::Vector3d& T, const fcl::OBBd& box) {
  return {R * box.axis, R * box.To + T, box.extent};
}

// True unless the oriented box of A (the OBB part of FCL's OBBRSS) and B's placed box are
// farther apart than `reach`: A's box grown by `reach` on every side is tested for overlap with
// B's by the fifteen separating axes (Gottschalk et al. 1996; as FCL's obbDisjoint, with the
// same slack on the rotation's entries against rounding).
inline bool BoxesWithin(const fcl::OBBd& box_A, const PlacedBox& box_B, double reach) {
  const Eigen::Matrix3d M = box_A.axis.transpose() * box_B.axes;  // B's axes in A's box
  const Eigen::Vector3d t = box_A.axis.transpose() * (box_B.center - box_A.To);
  const Eigen::Vector3d a = box_A.extent.array() + reach;
  const Eigen::Vector3d& b = box_B.extent;
  const Eigen::Matrix3d M_abs = M.cwiseAbs().array() + 1e-6;
  for (int i = 0; i < 3; ++i) {
    if (std::abs(t[i]) > a[i] + M_abs.row(i).dot(b)) return false;
  }
  for (int j = 0; j < 3; ++j) {
    if (std::abs(M.col(j).dot(t)) > M_abs.col(j).dot(a) + b[j]) return false;
  }
  for (int i = 0; i < 3; ++i) {
    const int i1 = (i + 1) % 3, i2 = (i + 2) % 3;
    for (int j = 0; j < 3; ++j) {
      const int j1 = (j + 1) % 3, j2 = (j + 2) % 3;
      const double distance = std::abs(t[i2] * M(i1, j) - t[i1] * M(i2, j));
      const double radius = a[i1] * M_abs(i2, j) + a[i2] * M_abs(i1, j) + b[j1] * M_abs(i, j2) +
                            b[j2] * M_abs(i, j1);
      if (distance > radius) return false;
    }
  }
  return true;
}

// True unless the root boxes of the parts' BVHs (A at X_BA) are farther apart than `reach`.
inline bool BvhRootsWithin(const fcl::BVHModel<fcl::OBBRSSd>& bvh_A, const Eigen::Isometry3d& X_BA,
                           const fcl::BVHModel<fcl::OBBRSSd>& bvh_B, double reach) {
  if (bvh_A.getNumBVs() == 0 || bvh_B.getNumBVs() == 0) return false;
  const Eigen::Isometry3d X_AB = X_BA.inverse();
  return BoxesWithin(bvh_A.getBV(0).bv.obb,
                     Place(X_AB.linear(), X_AB.translation(), bvh_B.getBV(0).bv.obb), reach);
}

// Calls visit(triangle of A, triangle of B) for every pair of BVH leaves whose bounding volumes
// come within `reach` (BoxesWithin), by a simultaneous descent of both trees. Stops and returns
// true as soon as visit does. Each node of B the descent meets is placed in A's frame once.
template <typename Visit>
bool VisitNearTrianglePairs(const fcl::BVHModel<fcl::OBBRSSd>& bvh_A,
                            const Eigen::Isometry3d& X_BA,
                            const fcl::BVHModel<fcl::OBBRSSd>& bvh_B, double reach, Visit visit) {
  if (bvh_A.getNumBVs() == 0 || bvh_B.getNumBVs() == 0) return false;
  const Eigen::Isometry3d X_AB = X_BA.inverse();
  const Eigen::Matrix3d R = X_AB.linear();
  const Eigen::Vector3d T = X_AB.translation();
  // Per-thread buffers kept between calls (identification runs in the samplers' inner loops),
  // moved out for the call, so that a nested call gets its own: the descent's stack, and B's
  // nodes placed in A's frame (those in `is_placed`).
  struct Buffers {
    std::vector<std::pair<int, int>> stack;
    std::vector<PlacedBox> placed;
    StampedSet is_placed;
  };
  thread_local Buffers spare;
  Buffers buffers = std::move(spare);
  struct GiveBack {
    Buffers& buffers;
    ~GiveBack() { spare = std::move(buffers); }
  } give_back{buffers};
  const std::size_t nodes_B = static_cast<std::size_t>(bvh_B.getNumBVs());
  if (buffers.placed.size() < nodes_B) buffers.placed.resize(nodes_B);
  buffers.is_placed.Clear(nodes_B);
  auto placed = [&](int j) -> const PlacedBox& {
    if (buffers.is_placed.Insert(j)) buffers.placed[j] = Place(R, T, bvh_B.getBV(j).bv.obb);
    return buffers.placed[j];
  };
  std::vector<std::pair<int, int>>& stack = buffers.stack;
  stack.assign(1, {0, 0});
  while (!stack.empty()) {
    const auto [i, j] = stack.back();
    stack.pop_back();
    const fcl::BVNode<fcl::OBBRSSd>& node_A = bvh_A.getBV(i);
    const fcl::BVNode<fcl::OBBRSSd>& node_B = bvh_B.getBV(j);
    if (!BoxesWithin(node_A.bv.obb, placed(j), reach)) continue;
    if (node_A.isLeaf() && node_B.isLeaf()) {
      if (visit(node_A.primitiveId(), node_B.primitiveId())) return true;
      continue;
    }
    if (!node_A.isLeaf() && (node_B.isLeaf() || node_A.bv.size() >= node_B.bv.size())) {
      stack.emplace_back(node_A.leftChild(), j);
      stack.emplace_back(node_A.rightChild(), j);
    } else {
      stack.emplace_back(i, node_B.leftChild());
      stack.emplace_back(i, node_B.rightChild());
    }
  }
  return false;
}

}  // namespace cfplan::internal
