#pragma once
// Private to cfplan_core: the broad phase shared by identification and the penetration tests.
// The parts' TriangleBvh hierarchies (built once per pair, in each part's frame) propose the
// triangle pairs of A and B that come within a distance, so a query's cost follows the few
// elements near the other part.

#include <array>
#include <cmath>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "cfplan/core/stamped_set.h"
#include "collision_data.h"
#include "triangle_bvh.h"

namespace cfplan::internal {

// The box placed by the rigid motion (R, T).
inline OrientedBox Place(const Eigen::Matrix3d& R, const Eigen::Vector3d& T,
                         const OrientedBox& box) {
  return {R * box.axes, R * box.center + T, box.extent};
}

// True unless box_A, swept along the segment [-s, s], and box_B (all in one frame) are farther
// apart than `reach`: A's box grown by `reach` on every side is tested for overlap with B's by
// the fifteen separating axes of the two boxes (Gottschalk et al. 1996; as FCL's obbDisjoint,
// with the same slack on the rotation's entries against rounding), the sweep adding |L . s| to
// A's radius on each axis L. kSwept = false leaves the sweep out (s unused).
template <bool kSwept>
inline bool SweptBoxesWithin(const OrientedBox& box_A, const OrientedBox& box_B, double reach,
                             const Eigen::Vector3d& s) {
  const Eigen::Matrix3d M = box_A.axes.transpose() * box_B.axes;  // B's axes in A's box
  const Eigen::Vector3d t = box_A.axes.transpose() * (box_B.center - box_A.center);
  const Eigen::Vector3d a = box_A.extent.array() + reach;
  const Eigen::Vector3d& b = box_B.extent;
  const Eigen::Matrix3d M_abs = M.cwiseAbs().array() + 1e-6;
  Eigen::Vector3d s_A = Eigen::Vector3d::Zero();  // the sweep in A's box
  if constexpr (kSwept) s_A = box_A.axes.transpose() * s;
  for (int i = 0; i < 3; ++i) {
    double radius = a[i] + M_abs.row(i).dot(b);
    if constexpr (kSwept) radius += std::abs(s_A[i]);
    if (std::abs(t[i]) > radius) return false;
  }
  for (int j = 0; j < 3; ++j) {
    double radius = M_abs.col(j).dot(a) + b[j];
    if constexpr (kSwept) radius += std::abs(M.col(j).dot(s_A));
    if (std::abs(M.col(j).dot(t)) > radius) return false;
  }
  for (int i = 0; i < 3; ++i) {
    const int i1 = (i + 1) % 3, i2 = (i + 2) % 3;
    for (int j = 0; j < 3; ++j) {
      const int j1 = (j + 1) % 3, j2 = (j + 2) % 3;
      const double distance = std::abs(t[i2] * M(i1, j) - t[i1] * M(i2, j));
      double radius =
          a[i1] * M_abs(i2, j) + a[i2] * M_abs(i1, j) + b[j1] * M_abs(i, j2) + b[j2] * M_abs(i, j1);
      if constexpr (kSwept) radius += std::abs(s_A[i2] * M(i1, j) - s_A[i1] * M(i2, j));
      if (distance > radius) return false;
    }
  }
  return true;
}

// True unless box_A and box_B (in one frame) are farther apart than `reach`.
inline bool BoxesWithin(const OrientedBox& box_A, const OrientedBox& box_B, double reach) {
  return SweptBoxesWithin<false>(box_A, box_B, reach, Eigen::Vector3d::Zero());
}

// True unless the triangle (corners in the box's frame) lies wholly beyond `reach` of one of
// the box's faces: the box's three axes as separating axes.
inline bool TriangleNearBox(const std::array<Eigen::Vector3d, 3>& corners, const OrientedBox& box,
                            double reach) {
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d axis = box.axes.col(k);
    const double c = axis.dot(box.center), e = box.extent[k] + reach;
    const double d0 = axis.dot(corners[0]) - c, d1 = axis.dot(corners[1]) - c,
                 d2 = axis.dot(corners[2]) - c;
    if ((d0 > e && d1 > e && d2 > e) || (d0 < -e && d1 < -e && d2 < -e)) return false;
  }
  return true;
}

// True unless the root boxes of the parts' hierarchies (A at X_BA) are farther apart than
// `reach`.
inline bool BvhRootsWithin(const TriangleMesh& mesh_A, const Eigen::Isometry3d& X_BA,
                           const TriangleMesh& mesh_B, double reach) {
  if (mesh_A.bvh.empty() || mesh_B.bvh.empty()) return false;
  const Eigen::Isometry3d X_AB = X_BA.inverse(Eigen::Isometry);
  return BoxesWithin(mesh_A.bvh.node(0).box,
                     Place(X_AB.linear(), X_AB.translation(), mesh_B.bvh.node(0).box), reach);
}

// The simultaneous descent of A's and B's hierarchies (A at X_BA): a pair of nodes goes on while
// within(index of A's node, A's node, index of B's node, B's node's box placed in A's frame)
// holds; for each pair of leaves it reaches,
// leaves(leaf of A, leaf of B, B's leaf box in A's frame) is called. Stops and returns true as
// soon as that does. Each node of B the descent meets is placed in A's frame once.
template <typename Within, typename Leaves>
bool DescendBoth(const TriangleBvh& bvh_A, const Eigen::Isometry3d& X_BA, const TriangleBvh& bvh_B,
                 Within within, Leaves leaves) {
  if (bvh_A.empty() || bvh_B.empty()) return false;
  const Eigen::Isometry3d X_AB = X_BA.inverse(Eigen::Isometry);
  const Eigen::Matrix3d R = X_AB.linear();
  const Eigen::Vector3d T = X_AB.translation();
  // Per-thread buffers kept between calls (identification runs in the samplers' inner loops),
  // moved out for the call, so that a nested call gets its own: the descent's stack, and B's
  // nodes placed in A's frame (those in `is_placed`).
  struct Buffers {
    std::vector<std::pair<int, int>> stack;
    std::vector<OrientedBox> placed;
    StampedSet is_placed;
  };
  thread_local Buffers spare;
  Buffers buffers = std::move(spare);
  struct GiveBack {
    Buffers& buffers;
    ~GiveBack() { spare = std::move(buffers); }
  } give_back{buffers};
  const std::size_t nodes_B = static_cast<std::size_t>(bvh_B.num_nodes());
  if (buffers.placed.size() < nodes_B) buffers.placed.resize(nodes_B);
  buffers.is_placed.Clear(nodes_B);
  auto placed = [&](int j) -> const OrientedBox& {
    if (buffers.is_placed.Insert(j)) buffers.placed[j] = Place(R, T, bvh_B.node(j).box);
    return buffers.placed[j];
  };
  std::vector<std::pair<int, int>>& stack = buffers.stack;
  stack.assign(1, {0, 0});
  while (!stack.empty()) {
    const auto [i, j] = stack.back();
    stack.pop_back();
    const BvhNode& node_A = bvh_A.node(i);
    const BvhNode& node_B = bvh_B.node(j);
    const OrientedBox& box_B = placed(j);
    if (!within(i, node_A, j, box_B)) continue;
    if (node_A.is_leaf() && node_B.is_leaf()) {
      if (leaves(node_A, node_B, box_B)) return true;
      continue;
    }
    if (!node_A.is_leaf() && (node_B.is_leaf() || node_A.size >= node_B.size)) {
      stack.emplace_back(node_A.right, j);
      stack.emplace_back(i + 1, j);
    } else {
      stack.emplace_back(i, node_B.right);
      stack.emplace_back(i, j + 1);
    }
  }
  return false;
}

// Calls visit(triangle of A, triangle of B) for the triangle pairs of every pair of leaves whose
// boxes come within `reach` (BoxesWithin); of a leaf of several triangles, only those near the
// other leaf's box (TriangleNearBox). Stops and returns true as soon as visit does.
template <typename Visit>
bool VisitNearTrianglePairs(const TriangleMesh& mesh_A, const Eigen::Isometry3d& X_BA,
                            const TriangleMesh& mesh_B, double reach, Visit visit) {
  const TriangleBvh& bvh_A = mesh_A.bvh;
  const TriangleBvh& bvh_B = mesh_B.bvh;
  auto within = [reach](int, const BvhNode& node_A, int, const OrientedBox& box_B) {
    return BoxesWithin(node_A.box, box_B, reach);
  };
  auto leaves = [&](const BvhNode& leaf_A, const BvhNode& leaf_B, const OrientedBox& box_B) {
    const int* const begin_A = bvh_A.triangles().data() + leaf_A.begin;
    const int* const begin_B = bvh_B.triangles().data() + leaf_B.begin;
    if (leaf_A.count == 1 && leaf_B.count == 1) return visit(*begin_A, *begin_B);
    std::array<int, TriangleBvh::kLeafTriangles> near_A{}, near_B{};
    int num_A = 0, num_B = 0;
    for (const int* ta = begin_A; ta != begin_A + leaf_A.count; ++ta) {
      if (leaf_A.count == 1 || TriangleNearBox(mesh_A.part_triangles[*ta].p_F, box_B, reach)) {
        near_A[num_A++] = *ta;
      }
    }
    if (num_A == 0) return false;
    const OrientedBox box_A = Place(X_BA.linear(), X_BA.translation(), leaf_A.box);
    for (const int* tb = begin_B; tb != begin_B + leaf_B.count; ++tb) {
      if (leaf_B.count == 1 || TriangleNearBox(mesh_B.part_triangles[*tb].p_F, box_A, reach)) {
        near_B[num_B++] = *tb;
      }
    }
    for (int a = 0; a < num_A; ++a) {
      for (int b = 0; b < num_B; ++b) {
        if (visit(near_A[a], near_B[b])) return true;
      }
    }
    return false;
  };
  return DescendBoth(bvh_A, X_BA, bvh_B, within, leaves);
}

}  // namespace cfplan::internal
