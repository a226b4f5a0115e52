#include "triangle_bvh.h"

#include <algorithm>
#include <limits>
#include <numeric>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

namespace cfplan::internal {
namespace {

using Triangles = std::vector<std::array<Eigen::Vector3d, 3>>;

Eigen::Vector3d Centroid(const std::array<Eigen::Vector3d, 3>& t) {
  return (t[0] + t[1] + t[2]) / 3.0;
}

// A range of TriangleBvh::order_: the triangles of one leaf, all of one face.
struct Chunk {
  int begin = 0;
  int count = 0;
  Eigen::Vector3d centroid;
};

}  // namespace

// Top-down: each face is cut into chunks of at most kLeafTriangles (median cuts of its
// triangles' centroids along their widest axis), then the chunks into a tree, each node's box
// fitted to its corners by principal axes (as Gottschalk et al. 1996) and its chunks cut at the
// median of their centroids along the box's longest axis.
struct TriangleBvh::Builder {
  const Triangles& triangles;
  TriangleBvh& bvh;
  std::vector<Chunk> chunks;

  void CutFace(int begin, int count) {
    if (count <= kLeafTriangles) {
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      for (int k = begin; k < begin + count; ++k) sum += Centroid(triangles[bvh.order_[k]]);
      chunks.push_back({begin, count, sum / count});
      return;
    }
    Eigen::AlignedBox3d box;
    for (int k = begin; k < begin + count; ++k) box.extend(Centroid(triangles[bvh.order_[k]]));
    int axis = 0;
    box.sizes().maxCoeff(&axis);
    const auto first = bvh.order_.begin() + begin;
    const int half = count / 2;
    std::nth_element(first, first + half, first + count, [&](int a, int b) {
      return Centroid(triangles[a])[axis] < Centroid(triangles[b])[axis];
    });
    CutFace(begin, half);
    CutFace(begin + half, count - half);
  }

  OrientedBox FitBox(int lo, int hi) const {
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    int n = 0;
    ForEachCorner(lo, hi, [&](const Eigen::Vector3d& p) {
      mean += p;
      ++n;
    });
    mean /= n;
    Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
    ForEachCorner(lo, hi, [&](const Eigen::Vector3d& p) {
      covariance += (p - mean) * (p - mean).transpose();
    });
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance);
    OrientedBox box;
    box.axes = solver.eigenvectors();
    Eigen::Vector3d low = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
    Eigen::Vector3d high = -low;
    ForEachCorner(lo, hi, [&](const Eigen::Vector3d& p) {
      const Eigen::Vector3d q = box.axes.transpose() * p;
      low = low.cwiseMin(q);
      high = high.cwiseMax(q);
    });
    box.center = box.axes * ((low + high) / 2.0);
    // A margin of a few roundings of the coordinates, so that every corner is inside.
    const double margin = 8.0 * std::numeric_limits<double>::epsilon() *
                          std::max(low.cwiseAbs().maxCoeff(), high.cwiseAbs().maxCoeff());
    box.extent = (high - low) / 2.0 + Eigen::Vector3d::Constant(margin);
    return box;
  }

  template <typename F>
  void ForEachCorner(int lo, int hi, F f) const {
    for (int c = lo; c < hi; ++c) {
      for (int k = chunks[c].begin; k < chunks[c].begin + chunks[c].count; ++k) {
        for (const Eigen::Vector3d& p : triangles[bvh.order_[k]]) f(p);
      }
    }
  }

  // Builds the subtree over chunks [lo, hi) and returns its root's index.
  int Build(int lo, int hi) {
    const int index = bvh.num_nodes();
    BvhNode& node = bvh.nodes_.emplace_back();
    node.box = FitBox(lo, hi);
    node.size = node.box.extent.squaredNorm();
    if (hi - lo == 1) {
      node.begin = chunks[lo].begin;
      node.count = chunks[lo].count;
      return index;
    }
    int axis = 0;
    node.box.extent.maxCoeff(&axis);
    const Eigen::Vector3d direction = node.box.axes.col(axis);
    const int mid = lo + (hi - lo) / 2;
    std::nth_element(chunks.begin() + lo, chunks.begin() + mid, chunks.begin() + hi,
                     [&](const Chunk& a, const Chunk& b) {
                       return a.centroid.dot(direction) < b.centroid.dot(direction);
                     });
    Build(lo, mid);  // the next node: `node` may have moved
    const int right = Build(mid, hi);
    bvh.nodes_[static_cast<std::size_t>(index)].right = right;
    return index;
  }
};

TriangleBvh::TriangleBvh(const Triangles& triangles, const std::vector<FaceIndex>& triangle_face) {
  if (triangles.empty()) return;
  order_.resize(triangles.size());
  std::iota(order_.begin(), order_.end(), 0);
  std::stable_sort(order_.begin(), order_.end(),
                   [&](int a, int b) { return triangle_face[a] < triangle_face[b]; });
  Builder builder{triangles, *this, {}};
  for (std::size_t begin = 0; begin < order_.size();) {
    std::size_t end = begin + 1;
    while (end < order_.size() && triangle_face[order_[end]] == triangle_face[order_[begin]]) {
      ++end;
    }
    builder.CutFace(static_cast<int>(begin), static_cast<int>(end - begin));
    begin = end;
  }
  nodes_.reserve(2 * builder.chunks.size());
  builder.Build(0, static_cast<int>(builder.chunks.size()));
}

}  // namespace cfplan::internal
