#include "cfplan/core/swept_candidates.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "cfplan/core/constants.h"
#include "cfplan/core/stamped_set.h"
#include "collision_data.h"
#include "near_triangle_pairs.h"

namespace cfplan {
namespace {

using internal::BvhNode;
using internal::OrientedBox;

// The axial and radial extent of a box about an axis (unit r through c): no rotation about the
// axis changes them, so two boxes can meet during one only when their bands overlap.
struct BoxBand {
  double h_lo, h_hi, rho_lo, rho_hi;
};

BoxBand BandOf(const OrientedBox& box, const Eigen::Vector3d& r, const Eigen::Vector3d& c) {
  const Eigen::Vector3d x = box.center - c;
  const double h = r.dot(x);
  const double half_height = (box.axes.transpose() * r).cwiseAbs().dot(box.extent);
  const double rho = (x - h * r).norm(), radius = box.extent.norm();
  return {h - half_height, h + half_height, std::max(0.0, rho - radius), rho + radius};
}

bool BandsMeet(const BoxBand& a, const BoxBand& b, double reach) {
  return a.h_lo <= b.h_hi + reach && b.h_lo <= a.h_hi + reach && a.rho_lo <= b.rho_hi + reach &&
         b.rho_lo <= a.rho_hi + reach;
}

// One part's elements found so far, each once.
class ElementLists {
 public:
  void Reset(const TriangleMesh& mesh, int num_vertices, int num_edges, int num_faces,
             std::vector<int>* vertices, std::vector<int>* edges, std::vector<int>* faces) {
    mesh_ = &mesh;
    lists_ = {vertices, edges, faces};
    sets_[0].Clear(static_cast<std::size_t>(num_vertices));
    sets_[1].Clear(static_cast<std::size_t>(num_edges));
    sets_[2].Clear(static_cast<std::size_t>(num_faces));
    triangles_.Clear(mesh.triangles.size());
  }
  // The vertices, polyhedron edges and face of triangle t.
  void AddTriangle(int t) {
    if (!triangles_.Insert(t)) return;
    for (const VertexIndex v : mesh_->triangles[t]) Add(0, v.value());
    for (const EdgeIndex e : mesh_->triangle_edges[t]) {
      if (e.is_valid()) Add(1, e.value());
    }
    Add(2, mesh_->triangle_face[t].value());
  }

 private:
  void Add(int kind, int id) {
    if (sets_[kind].Insert(id)) lists_[kind]->push_back(id);
  }
  const TriangleMesh* mesh_ = nullptr;
  std::array<std::vector<int>*, 3> lists_{};
  std::array<StampedSet, 3> sets_;
  StampedSet triangles_;
};

}  // namespace

void SweptCandidates::Clear() {
  for (std::vector<int>* list :
       {&vertices_A, &edges_A, &faces_A, &vertices_B, &edges_B, &faces_B}) {
    list->clear();
  }
}

bool FindSweptCandidates(const ContactPair& pair, const Eigen::Isometry3d& X_BA,
                         const SweptMotion& motion, double reach, double max_box_tests,
                         SweptCandidates* out) {
  out->Clear();
  const ContactPair::CollisionData& data = pair.collision_data();
  const TriangleMesh& mesh_A = data.moving;
  const TriangleMesh& mesh_B = data.fixed;
  thread_local std::array<ElementLists, 2> found;  // of A, of B
  found[0].Reset(mesh_A, pair.moving().num_vertices(), pair.moving().num_edges(),
                 pair.moving().num_faces(), &out->vertices_A, &out->edges_A, &out->faces_A);
  found[1].Reset(mesh_B, pair.fixed().num_vertices(), pair.fixed().num_edges(),
                 pair.fixed().num_faces(), &out->vertices_B, &out->edges_B, &out->faces_B);
  // The motion in A's frame (A's boxes stay in A's frame; B's are placed there).
  const Eigen::Isometry3d X_AB = X_BA.inverse(Eigen::Isometry);
  const Eigen::Vector3d direction_A = X_AB.linear() * motion.direction_B.normalized();
  const Eigen::Vector3d point_A = X_AB * motion.point_B;
  const bool rotation = motion.kind == SweptMotion::Kind::kRotation;
  // Under a rotation by at most w, a point at distance rho from the axis stays within the chord
  // 2 rho sin(w / 2) of where it started; under a translation, A's box sweeps the segment.
  const double chord_per_radius =
      motion.window >= kPi ? 2.0 : 2.0 * std::sin(0.5 * std::max(0.0, motion.window));
  const Eigen::Vector3d sweep = motion.window * direction_A;
  // Each node's band, computed once per call.
  struct Bands {
    std::vector<BoxBand> band;
    StampedSet known;
  };
  thread_local std::array<Bands, 2> bands;  // of A's nodes, of B's
  for (int k = 0; k < 2; ++k) {
    const int n = (k == 0 ? mesh_A : mesh_B).bvh.num_nodes();
    if (bands[k].band.size() < static_cast<std::size_t>(n)) bands[k].band.resize(n);
    bands[k].known.Clear(static_cast<std::size_t>(n));
  }
  auto band = [&](int k, int i, const OrientedBox& box) -> const BoxBand& {
    if (bands[k].known.Insert(i)) bands[k].band[i] = BandOf(box, direction_A, point_A);
    return bands[k].band[i];
  };
  double tests = 0.0;
  auto within = [&](int i, const BvhNode& node_A, int j, const OrientedBox& box_B) {
    if (++tests > max_box_tests) return false;  // given up: the rest of the descent drains
    if (!rotation) return internal::SweptBoxesWithin<true>(node_A.box, box_B, reach, sweep);
    const BoxBand& band_A = band(0, i, node_A.box);
    return BandsMeet(band_A, band(1, j, box_B), reach) &&
           internal::BoxesWithin(node_A.box, box_B, reach + chord_per_radius * band_A.rho_hi);
  };
  auto leaves = [&](const BvhNode& leaf_A, const BvhNode& leaf_B, const OrientedBox&) {
    for (int k = leaf_A.begin; k < leaf_A.begin + leaf_A.count; ++k) {
      found[0].AddTriangle(mesh_A.bvh.triangles()[k]);
    }
    for (int k = leaf_B.begin; k < leaf_B.begin + leaf_B.count; ++k) {
      found[1].AddTriangle(mesh_B.bvh.triangles()[k]);
    }
    return false;
  };
  internal::DescendBoth(mesh_A.bvh, X_BA, mesh_B.bvh, within, leaves);
  return tests <= max_box_tests;
}

}  // namespace cfplan
