#include "test_utilities/contact_fixtures.h"

#include <cmath>

#include <gtest/gtest.h>

namespace cfplan::testing {

Polyhedron MakePrism(const std::vector<std::vector<Eigen::Vector2d>>& loops, double z0, double z1,
                     const std::string& name) {
  std::vector<Eigen::Vector3d> points;
  std::vector<std::vector<int>> bottom_ids, top_ids;
  for (const auto& loop : loops) {
    bottom_ids.emplace_back();
    top_ids.emplace_back();
    for (const Eigen::Vector2d& q : loop) {
      bottom_ids.back().push_back(static_cast<int>(points.size()));
      points.emplace_back(q.x(), q.y(), z0);
      top_ids.back().push_back(static_cast<int>(points.size()));
      points.emplace_back(q.x(), q.y(), z1);
    }
  }
  std::vector<std::vector<std::vector<int>>> faces;
  // Top (normal +z): loops as given. Bottom (normal -z): every loop reversed.
  faces.push_back(top_ids);
  std::vector<std::vector<int>> bottom;
  for (const auto& loop : bottom_ids) bottom.emplace_back(loop.rbegin(), loop.rend());
  faces.push_back(bottom);
  // Sides: the right side of each loop's direction is outside the solid.
  for (std::size_t l = 0; l < loops.size(); ++l) {
    const std::size_t n = loops[l].size();
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t k = (i + 1) % n;
      faces.push_back({{bottom_ids[l][i], bottom_ids[l][k], top_ids[l][k], top_ids[l][i]}});
    }
  }
  return Polyhedron::FromPolygons(points, faces, name);
}

Polyhedron MakeUnitCube() {
  return MakePrism({{{0, 0}, {1, 0}, {1, 1}, {0, 1}}}, 0.0, 1.0, "unit_cube");
}

Polyhedron MakeLBlock() {
  return MakePrism({{{0, 0}, {3, 0}, {3, 1}, {1, 1}, {1, 3}, {0, 3}}}, 0.0, 2.0, "l_block");
}

Polyhedron MakeHoleBlock() {
  return MakePrism({{{0, 0}, {4, 0}, {4, 4}, {0, 4}},
                    {{1.5, 1.5}, {1.5, 2.5}, {2.5, 2.5}, {2.5, 1.5}}},
                   0.0, 1.0, "hole_block");
}

int FindFace(const Polyhedron& P, const Eigen::Vector3d& n, const Eigen::Vector3d& point) {
  for (int f = 0; f < P.num_faces(); ++f) {
    const Face& face = P.face(FaceIndex(f));
    if ((face.n_P - n).norm() <= 1e-9 && std::abs(face.n_P.dot(point) - face.offset) <= 1e-9) {
      return f;
    }
  }
  ADD_FAILURE() << "no face of " << P.name() << " with normal " << n.transpose()
                << " through " << point.transpose();
  return -1;
}

int FindVertex(const Polyhedron& P, const Eigen::Vector3d& point) {
  for (int v = 0; v < P.num_vertices(); ++v) {
    if ((P.vertex(VertexIndex(v)).p_P - point).norm() <= 1e-9) return v;
  }
  ADD_FAILURE() << "no vertex of " << P.name() << " at " << point.transpose();
  return -1;
}

int FindEdge(const Polyhedron& P, const Eigen::Vector3d& p, const Eigen::Vector3d& q) {
  const int a = FindVertex(P, p);
  const int b = FindVertex(P, q);
  if (a < 0 || b < 0) return -1;
  const EdgeIndex e = P.FindEdge(VertexIndex(a), VertexIndex(b));
  if (!e.is_valid()) ADD_FAILURE() << "no edge of " << P.name() << " between " << a << " " << b;
  return e.value();
}

Eigen::Matrix3d RotationTaking(const Eigen::Vector3d& from, const Eigen::Vector3d& to,
                               double spin) {
  const Eigen::Matrix3d R = Eigen::Quaterniond::FromTwoVectors(from, to).toRotationMatrix();
  return Eigen::AngleAxisd(spin, to.normalized()).toRotationMatrix() * R;
}

Eigen::Isometry3d PoseTaking(const Eigen::Matrix3d& R, const Eigen::Vector3d& p_A,
                             const Eigen::Vector3d& p_B) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = R;
  X.translation() = p_B - R * p_A;
  return X;
}

}  // namespace cfplan::testing
