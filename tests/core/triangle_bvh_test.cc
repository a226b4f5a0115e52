// The hierarchy over a part's triangles (core/src/triangle_bvh.h, private to cfplan_core) and the
// broad phase over two of them (core/src/near_triangle_pairs.h), tested white-box: the tree's
// invariants, and the triangle pairs the descent proposes against every pair's exact distance.

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "cfplan/core/mesh_generators.h"
#include "cfplan/core/mesh_import.h"
#include "cfplan/core/predicates.h"
#include "cfplan/core/primitives.h"
#include "cfplan/core/random.h"
#include "collision_data.h"
#include "near_triangle_pairs.h"
#include "test_utilities/model_fixtures.h"
#include "test_utilities/sanitizer.h"
#include "triangle_bvh.h"

namespace cfplan {
namespace {

using internal::BvhNode;
using internal::TriangleBvh;
using Corners = std::array<Eigen::Vector3d, 3>;
using testing::LoadModel;

const char* const kRoundPeg = "third_party/isaacgymenvs-factory/factory_round_peg_8mm_loose.obj";
const char* const kRoundHole =
    "third_party/isaacgymenvs-factory/factory_round_hole_8mm_subdiv_3x.obj";

using testing::Icosphere;
using testing::Torus;

std::vector<std::pair<std::string, Polyhedron>> Parts() {
  std::vector<std::pair<std::string, Polyhedron>> parts;
  parts.emplace_back("icosphere", Icosphere(7, 2.5));
  parts.emplace_back("torus", Torus(32, 16, 3.0, 1.2));
  parts.emplace_back("round peg", LoadModel(kRoundPeg));
  parts.emplace_back("round hole plate", LoadModel(kRoundHole));
  return parts;
}

// The leaves under node i (depth first), checking the links on the way.
void CollectLeaves(const TriangleBvh& bvh, int i, std::vector<int>* leaves) {
  const BvhNode& node = bvh.node(i);
  if (node.is_leaf()) {
    leaves->push_back(i);
    return;
  }
  ASSERT_GT(node.right, i + 1) << "node " << i;
  ASSERT_LT(node.right, bvh.num_nodes()) << "node " << i;
  CollectLeaves(bvh, i + 1, leaves);
  CollectLeaves(bvh, node.right, leaves);
}

TEST(TriangleBvh, EachTriangleIsInOneLeafOfAFewTrianglesOfOneFace) {
  for (const auto& [name, part] : Parts()) {
    SCOPED_TRACE(name);
    const TriangleMesh mesh = BuildTriangleMesh(part);
    std::vector<int> leaves;
    CollectLeaves(mesh.bvh, 0, &leaves);
    std::vector<int> seen(mesh.triangles.size(), 0);
    for (const int leaf : leaves) {
      const BvhNode& node = mesh.bvh.node(leaf);
      ASSERT_GE(node.count, 1);
      ASSERT_LE(node.count, TriangleBvh::kLeafTriangles);
      const int first = mesh.bvh.triangles()[node.begin];
      for (int k = node.begin; k < node.begin + node.count; ++k) {
        const int t = mesh.bvh.triangles()[k];
        ++seen[t];
        EXPECT_EQ(mesh.triangle_face[t], mesh.triangle_face[first]) << "leaf " << leaf;
      }
    }
    EXPECT_TRUE(std::all_of(seen.begin(), seen.end(), [](int n) { return n == 1; }));
    // A face of at most kLeafTriangles triangles is one leaf; a larger face is cut in halves
    // until they fit, so each of its leaves holds at least two.
    std::size_t most_leaves = 0;
    for (int f = 0; f < part.num_faces(); ++f) {
      const int n = mesh.first_triangle[f + 1] - mesh.first_triangle[f];
      most_leaves += n <= TriangleBvh::kLeafTriangles ? 1 : n / 2;
    }
    EXPECT_GE(leaves.size(), static_cast<std::size_t>(part.num_faces()));
    EXPECT_LE(leaves.size(), most_leaves);
  }
}

// Every corner of every triangle under node i lies in the node's box.
// Appends them to `subtree`.
void ExpectBoxesHoldTheirCorners(const TriangleMesh& mesh, int i, std::vector<int>* subtree) {
  const BvhNode& node = mesh.bvh.node(i);
  std::vector<int> triangles;
  if (node.is_leaf()) {
    for (int k = node.begin; k < node.begin + node.count; ++k) {
      triangles.push_back(mesh.bvh.triangles()[k]);
    }
  } else {
    ExpectBoxesHoldTheirCorners(mesh, i + 1, &triangles);
    ExpectBoxesHoldTheirCorners(mesh, node.right, &triangles);
  }
  subtree->insert(subtree->end(), triangles.begin(), triangles.end());
  EXPECT_NEAR((node.box.axes.transpose() * node.box.axes - Eigen::Matrix3d::Identity()).norm(), 0.0,
              1e-12);
  EXPECT_DOUBLE_EQ(node.size, node.box.extent.squaredNorm());
  for (const int t : triangles) {
    for (const Eigen::Vector3d& p : mesh.part_triangles[t].p_F) {
      const Eigen::Vector3d q = node.box.axes.transpose() * (p - node.box.center);
      ASSERT_TRUE((q.cwiseAbs().array() <= node.box.extent.array()).all())
          << "node " << i << ", triangle " << t << ": " << q.transpose() << " outside "
          << node.box.extent.transpose();
    }
  }
}

TEST(TriangleBvh, EveryBoxHoldsItsSubtreesTriangles) {
  for (const auto& [name, part] : Parts()) {
    SCOPED_TRACE(name);
    const TriangleMesh mesh = BuildTriangleMesh(part);
    std::vector<int> triangles;
    ExpectBoxesHoldTheirCorners(mesh, 0, &triangles);
    EXPECT_EQ(triangles.size(), mesh.triangles.size());
  }
}

// Exact distances, for the reference: point to triangle, and triangle to triangle (zero when an
// edge of one crosses the other).
double PointTriangleDistance(const Eigen::Vector3d& p, const Corners& t) {
  const Eigen::Vector3d n = (t[1] - t[0]).cross(t[2] - t[0]).normalized();
  const Eigen::Vector3d q = p - n.dot(p - t[0]) * n;
  bool inside = true;
  for (int k = 0; k < 3; ++k) {
    inside = inside && n.dot((t[(k + 1) % 3] - t[k]).cross(q - t[k])) >= 0.0;
  }
  if (inside) return std::abs(n.dot(p - t[0]));
  double d = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3; ++k) d = std::min(d, DistanceToSegment(p, t[k], t[(k + 1) % 3]));
  return d;
}

bool SegmentCrossesTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& q, const Corners& t) {
  const Eigen::Vector3d n = (t[1] - t[0]).cross(t[2] - t[0]).normalized();
  const double dp = n.dot(p - t[0]), dq = n.dot(q - t[0]);
  if ((dp > 0.0 && dq > 0.0) || (dp < 0.0 && dq < 0.0) || dp == dq) return false;
  const Eigen::Vector3d x = p + (dp / (dp - dq)) * (q - p);
  for (int k = 0; k < 3; ++k) {
    if (n.dot((t[(k + 1) % 3] - t[k]).cross(x - t[k])) < 0.0) return false;
  }
  return true;
}

double TriangleDistance(const Corners& a, const Corners& b) {
  double d = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 3; ++i) {
    if (SegmentCrossesTriangle(a[i], a[(i + 1) % 3], b) ||
        SegmentCrossesTriangle(b[i], b[(i + 1) % 3], a)) {
      return 0.0;
    }
    d = std::min({d, PointTriangleDistance(a[i], b), PointTriangleDistance(b[i], a)});
    for (int j = 0; j < 3; ++j) {
      d = std::min(d, ClosestPointsOfSegments(a[i], a[(i + 1) % 3], b[j], b[(j + 1) % 3]).distance);
    }
  }
  return d;
}

// At poses where a random vertex of A is put on a random triangle of B (and A turned at random),
// the descent proposes every triangle pair within reach and few others.
void ExpectNearPairsFound(const Polyhedron& A, const Polyhedron& B, double reach, int poses,
                          std::uint64_t seed) {
  const TriangleMesh mesh_A = BuildTriangleMesh(A);
  const TriangleMesh mesh_B = BuildTriangleMesh(B);
  RandomGenerator random(seed);
  std::size_t proposed_in_all = 0, near_in_all = 0;
  for (int k = 0; k < poses; ++k) {
    const int v = static_cast<int>(random.UniformIndex(static_cast<std::size_t>(A.num_vertices())));
    const Corners& target = mesh_B.part_triangles[random.UniformIndex(mesh_B.triangles.size())].p_F;
    Eigen::Isometry3d X_BA = Eigen::Isometry3d::Identity();
    X_BA.linear() =
        Eigen::Quaterniond(random.Normal(), random.Normal(), random.Normal(), random.Normal())
            .normalized()
            .toRotationMatrix();
    const Eigen::Vector3d on_B = (target[0] + target[1] + target[2]) / 3.0;
    X_BA.translation() = on_B - X_BA.linear() * A.vertex(VertexIndex(v)).p_P;
    std::set<std::pair<int, int>> proposed;
    internal::VisitNearTrianglePairs(mesh_A, X_BA, mesh_B, reach, [&](int ta, int tb) {
      EXPECT_TRUE(proposed.emplace(ta, tb).second) << "pair proposed twice";
      return false;
    });
    std::size_t near = 0;
    for (std::size_t ta = 0; ta < mesh_A.triangles.size(); ++ta) {
      Corners a = mesh_A.part_triangles[ta].p_F;
      Eigen::AlignedBox3d box_a;
      for (Eigen::Vector3d& p : a) box_a.extend(p = X_BA * p);
      box_a.min().array() -= reach;
      box_a.max().array() += reach;
      for (std::size_t tb = 0; tb < mesh_B.triangles.size(); ++tb) {
        // (Boxes apart by more than reach: so are the triangles.)
        if (!box_a.intersects(mesh_B.part_boxes[tb]) ||
            TriangleDistance(a, mesh_B.part_triangles[tb].p_F) > reach) {
          continue;
        }
        ++near;
        EXPECT_EQ(proposed.count({static_cast<int>(ta), static_cast<int>(tb)}), 1u)
            << "pose " << k << ": A's triangle " << ta << " is within reach of B's " << tb;
      }
    }
    EXPECT_GE(near, 1u) << "pose " << k << ": the vertex is on B by construction";
    near_in_all += near;
    proposed_in_all += proposed.size();
  }
  // The descent is a broad phase, not the whole product: few more pairs than are near.
  EXPECT_LT(proposed_in_all, 20 * near_in_all + 100) << proposed_in_all << " vs " << near_in_all;
}

TEST(NearTrianglePairs, TheDescentFindsEveryPairWithinReach) {
  const int poses = testing::SweepCount(12, 4);
  ExpectNearPairsFound(Icosphere(5, 2.5), Torus(16, 12, 3.0, 1.2), 0.01, poses, 1);
  ExpectNearPairsFound(LoadModel(kRoundPeg), LoadModel(kRoundHole), 1e-6, poses, 2);
  ExpectNearPairsFound(Torus(12, 8, 3.0, 1.2), MakeBox({6.2, 4.8, 1.25}, {0.0, 0.0, -0.625}), 0.05,
                       poses, 3);
}

}  // namespace
}  // namespace cfplan
