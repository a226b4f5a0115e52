#pragma once
// Private to cfplan_core: the broad phase shared by identification and the penetration tests.
// FCL's BVHs (built once per pair, in each part's frame) propose the triangle pairs of A and B
// that come within a distance, so a query's cost follows the few elements near the other part.

#include <utility>
#include <vector>

#include <Eigen/Geometry>
#include <fcl/fcl.h>

namespace cfplan::internal {

// True unless the oriented boxes (the OBB part of FCL's OBBRSS) of a node of A and a node of B
// are farther apart than `reach`: A's box grown by `reach` on every side is tested for overlap
// with B's (separating axes). (R, T): B's frame in A's.
inline bool BoxesWithin(const Eigen::Matrix3d& R, const Eigen::Vector3d& T, const fcl::OBBd& box_A,
                        const fcl::OBBd& box_B, double reach) {
  const Eigen::Matrix3d R_ab = box_A.axis.transpose() * (R * box_B.axis);
  const Eigen::Vector3d T_ab = box_A.axis.transpose() * (R * box_B.To + T - box_A.To);
  const Eigen::Vector3d grown = box_A.extent.array() + reach;
  return !fcl::obbDisjoint(R_ab, T_ab, grown, box_B.extent);
}

// True unless the root boxes of the parts' BVHs (A at X_BA) are farther apart than `reach`.
inline bool BvhRootsWithin(const fcl::BVHModel<fcl::OBBRSSd>& bvh_A, const Eigen::Isometry3d& X_BA,
                           const fcl::BVHModel<fcl::OBBRSSd>& bvh_B, double reach) {
  if (bvh_A.getNumBVs() == 0 || bvh_B.getNumBVs() == 0) return false;
  const Eigen::Isometry3d X_AB = X_BA.inverse();
  return BoxesWithin(X_AB.linear(), X_AB.translation(), bvh_A.getBV(0).bv.obb,
                     bvh_B.getBV(0).bv.obb, reach);
}

// Calls visit(triangle of A, triangle of B) for every pair of BVH leaves whose bounding volumes
// come within tol (BoxesWithin), by a simultaneous descent of both trees. Stops and returns
// true as soon as visit does.
template <typename Visit>
bool VisitNearTrianglePairs(const fcl::BVHModel<fcl::OBBRSSd>& bvh_A,
                            const Eigen::Isometry3d& X_BA,
                            const fcl::BVHModel<fcl::OBBRSSd>& bvh_B, double tol, Visit visit) {
  if (bvh_A.getNumBVs() == 0 || bvh_B.getNumBVs() == 0) return false;
  // B's frame in A's, as FCL's own traversal nodes take it (relativeTransform).
  const Eigen::Isometry3d X_AB = X_BA.inverse();
  const Eigen::Matrix3d R = X_AB.linear();
  const Eigen::Vector3d T = X_AB.translation();
  // The descent's stack, kept per thread between calls (identification runs in the samplers'
  // inner loops); moved out for the call, so a nested call gets its own.
  thread_local std::vector<std::pair<int, int>> spare_stack;
  std::vector<std::pair<int, int>> stack = std::move(spare_stack);
  stack.assign(1, {0, 0});
  struct GiveBack {
    std::vector<std::pair<int, int>>& stack;
    ~GiveBack() { spare_stack = std::move(stack); }
  } give_back{stack};
  while (!stack.empty()) {
    const auto [i, j] = stack.back();
    stack.pop_back();
    const fcl::BVNode<fcl::OBBRSSd>& node_A = bvh_A.getBV(i);
    const fcl::BVNode<fcl::OBBRSSd>& node_B = bvh_B.getBV(j);
    if (!BoxesWithin(R, T, node_A.bv.obb, node_B.bv.obb, tol)) continue;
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
