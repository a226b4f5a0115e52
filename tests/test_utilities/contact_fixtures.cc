#include "test_utilities/contact_fixtures.h"

#include <cmath>

#include <gtest/gtest.h>

#include "cfplan/core/constants.h"
#include "test_utilities/model_fixtures.h"

namespace cfplan::testing {

Polyhedron MakeExtrusion(const std::vector<std::vector<Eigen::Vector2d>>& loops, double z0,
                         double z1, const std::string& name) {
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

Polyhedron MakeHoleBlock() {
  return MakeExtrusion(
      {{{0, 0}, {80, 0}, {80, 80}, {0, 80}}, {{30, 30}, {30, 50}, {50, 50}, {50, 30}}}, 0.0, 20.0,
      "hole_block");
}

FaceIndex FindFace(const Polyhedron& P, const Eigen::Vector3d& n, const Eigen::Vector3d& point) {
  for (FaceIndex f(0); f < P.num_faces(); ++f) {
    const Face& face = P.face(f);
    if ((face.n_P - n).norm() <= 1e-9 && std::abs(face.n_P.dot(point) - face.offset) <= 1e-9) {
      return f;
    }
  }
  ADD_FAILURE() << "no face of " << P.name() << " with normal " << n.transpose() << " through "
                << point.transpose();
  return FaceIndex();
}

VertexIndex FindVertex(const Polyhedron& P, const Eigen::Vector3d& point) {
  for (VertexIndex v(0); v < P.num_vertices(); ++v) {
    if ((P.vertex(v).p_P - point).norm() <= 1e-9) return v;
  }
  ADD_FAILURE() << "no vertex of " << P.name() << " at " << point.transpose();
  return VertexIndex();
}

EdgeIndex FindEdge(const Polyhedron& P, const Eigen::Vector3d& p, const Eigen::Vector3d& q) {
  const VertexIndex a = FindVertex(P, p);
  const VertexIndex b = FindVertex(P, q);
  if (!a.is_valid() || !b.is_valid()) return EdgeIndex();
  const EdgeIndex e = P.FindEdge(a, b);
  if (!e.is_valid()) ADD_FAILURE() << "no edge of " << P.name() << " between " << a << " " << b;
  return e;
}

ElementRef FaceAt(const Polyhedron& P, const Eigen::Vector3d& n, const Eigen::Vector3d& point) {
  return ElementRef::Face(FindFace(P, n, point));
}
ElementRef VertexAt(const Polyhedron& P, const Eigen::Vector3d& point) {
  return ElementRef::Vertex(FindVertex(P, point));
}
ElementRef EdgeAt(const Polyhedron& P, const Eigen::Vector3d& p, const Eigen::Vector3d& q) {
  return ElementRef::Edge(FindEdge(P, p, q));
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

Eigen::Isometry3d Shifted(const Eigen::Isometry3d& X_BA, const Eigen::Vector3d& d) {
  Eigen::Isometry3d X = X_BA;
  X.translation() += d;
  return X;
}

Eigen::Isometry3d PoseAt(const Eigen::Vector3d& p_B) {
  return Shifted(Eigen::Isometry3d::Identity(), p_B);
}

ContactPair CubeLShapePair() {
  return ContactPair(LoadModel("paper/cube.obj"), LoadModel("paper/l_shape.obj"));
}

std::vector<ContactCase> CubeLShapeCases(const Polyhedron& A, const Polyhedron& B) {
  using V = Eigen::Vector3d;
  const V x = V::UnitX(), y = V::UnitY(), z = V::UnitZ();
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  // B's elements.
  const ElementRef floor_top = FaceAt(B, z, V(50, 40, 20));
  const ElementRef wall_face = FaceAt(B, x, V(20, 40, 50));
  // The floor's outer convex top edge x = 80, z = 20, and its corner at y = 0.
  const ElementRef outer_edge = EdgeAt(B, V(80, 0, 20), V(80, 80, 20));
  const ElementRef outer_corner = VertexAt(B, V(80, 0, 20));
  const ElementRef end_cap = FaceAt(B, -y, V(10, 0, 10));
  const V n_edge = V(1, 0, 1).normalized();     // outward normal of outer_edge
  const V n_corner = V(1, -1, 1).normalized();  // outward normal of outer_corner
  // A's elements (cube [-10, 10]^3).
  const ElementRef cube_bottom = FaceAt(A, -z, V(0, 0, -10));
  const ElementRef cube_left = FaceAt(A, -x, V(-10, 0, 0));
  const ElementRef edge_y = EdgeAt(A, V(-10, -10, -10), V(-10, 10, -10));  // normal (-1,0,-1)
  const ElementRef edge_z = EdgeAt(A, V(-10, -10, -10), V(-10, -10, 10));  // normal (-1,-1,0)
  const ElementRef corner = VertexAt(A, V(-10, -10, -10));                 // normal -(1,1,1)
  const V n_edge_z = V(-1, -1, 0).normalized();
  const V n_corner_A = V(-1, -1, -1).normalized();
  auto pcs = [](std::vector<PrincipalContact> list) { return ContactFormation(std::move(list)); };

  std::vector<ContactCase> cases;
  cases.push_back({"f-f floor",
                   PoseTaking(I, V(0, 0, -10), V(50, 40, 20)),
                   pcs({{cube_bottom, floor_top}}),
                   {}});
  cases.push_back({"f-f floor + f-f wall",
                   PoseTaking(I, V(-10, 0, -10), V(20, 40, 20)),
                   pcs({{cube_bottom, floor_top}, {cube_left, wall_face}}),
                   {}});
  // Edge on the floor, the cube tilted 30 degrees about the edge.
  cases.push_back(
      {"e-f",
       PoseTaking(Eigen::AngleAxisd(-kPi / 6, y).toRotationMatrix(), V(-10, 0, -10), V(50, 40, 20)),
       pcs({{edge_y, floor_top}}),
       {}});
  cases.push_back({"v-f",
                   PoseTaking(RotationTaking(n_corner_A, -z, 0.3), V(-10, -10, -10), V(50, 40, 20)),
                   pcs({{corner, floor_top}}),
                   {}});
  // Cube edge crossing the outer edge: edge normals opposite, spun in the contact plane.
  cases.push_back(
      {"e-e-c",
       PoseTaking(RotationTaking(n_edge_z, -n_edge, 0.7), V(-10, -10, 2), V(80, 40, 20)),
       pcs({{edge_z, outer_edge}}),
       {}});
  cases.push_back({"f-e",
                   PoseTaking(RotationTaking(-z, -n_edge, 0.2), V(1, -2, -10), V(80, 40, 20)),
                   pcs({{cube_bottom, outer_edge}}),
                   {}});
  cases.push_back({"f-v",
                   PoseTaking(RotationTaking(-z, -n_corner, 0.1), V(2, -3, -10), V(80, 0, 20)),
                   pcs({{cube_bottom, outer_corner}}),
                   {}});
  cases.push_back(
      {"v-v",
       PoseTaking(RotationTaking(n_corner_A, -n_corner, 0.4), V(-10, -10, -10), V(80, 0, 20)),
       {},
       {{corner, outer_corner, ContactType::kVertexVertex}}});
  cases.push_back(
      {"v-e",
       PoseTaking(RotationTaking(n_corner_A, -n_edge, 0.4), V(-10, -10, -10), V(80, 40, 20)),
       {},
       {{corner, outer_edge, ContactType::kVertexEdge}}});
  cases.push_back(
      {"e-v",
       PoseTaking(RotationTaking(n_edge_z, -n_corner, 0.3), V(-10, -10, 3), V(80, 0, 20)),
       {},
       {{edge_z, outer_corner, ContactType::kEdgeVertex}}});
  // Cube edge along the outer edge, cube turned 0.3 rad about it (no face coplanar).
  cases.push_back(
      {"e-e-t",
       PoseTaking(Eigen::AngleAxisd(0.3, y).toRotationMatrix(), V(-10, 0, -10), V(80, 40, 20)),
       {},
       {{edge_y, outer_edge, ContactType::kEdgeEdgeTouch}}});
  // Vertex on the non-convex end cap y = 0, just inside its reflex corner (20, 0, 20).
  cases.push_back(
      {"v-f non-convex end cap",
       PoseTaking(RotationTaking(-n_corner_A, -y, 0.2), V(-10, -10, -10), V(19.9, 0, 19.9)),
       pcs({{corner, end_cap}}),
       {}});
  cases.push_back({"none", PoseTaking(I, V(0, 0, -10), V(50, 40, 25)), {}, {}});
  return cases;
}

}  // namespace cfplan::testing
