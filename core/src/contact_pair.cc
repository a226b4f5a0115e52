#include "cfplan/core/contact_pair.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "cfplan/core/element_topology.h"
#include "cfplan/core/error.h"
#include "collision_data.h"

namespace cfplan {

namespace {

bool IsLoopEdge(const Face& face, VertexIndex u, VertexIndex v) {
  for (const auto& loop : face.loops) {
    const int n = static_cast<int>(loop.size());
    for (int i = 0; i < n; ++i) {
      const VertexIndex p = loop[i];
      const VertexIndex q = loop[(i + 1) % n];
      if ((p == u && q == v) || (p == v && q == u)) return true;
    }
  }
  return false;
}

// Triangle sides' polyhedron edges and the pseudonormals of vertices and sides.
void AddPseudonormals(const Polyhedron& P, TriangleMesh& mesh) {
  const int n = static_cast<int>(mesh.triangles.size());
  std::map<std::pair<int, int>, Eigen::Vector3d> side_sum;
  mesh.vertex_pseudonormals.assign(P.num_vertices(), Eigen::Vector3d::Zero());
  for (int i = 0; i < n; ++i) {
    const OrientedTriangle& t = mesh.part_triangles[i];
    const Eigen::Vector3d& normal = mesh.triangle_normals[i];
    for (int k = 0; k < 3; ++k) {
      const int a = mesh.triangles[i][k].value(), b = mesh.triangles[i][(k + 1) % 3].value();
      Eigen::Vector3d& sum =
          side_sum.try_emplace({std::min(a, b), std::max(a, b)}, Eigen::Vector3d::Zero())
              .first->second;
      sum += normal;
      const Eigen::Vector3d u = t.p_F[(k + 1) % 3] - t.p_F[k];
      const Eigen::Vector3d w = t.p_F[(k + 2) % 3] - t.p_F[k];
      const double angle = std::atan2(u.cross(w).norm(), u.dot(w));
      mesh.vertex_pseudonormals[a] += angle * normal;
    }
  }
  for (Eigen::Vector3d& v : mesh.vertex_pseudonormals) v.normalize();
  mesh.triangle_edges.resize(n);
  mesh.side_pseudonormals.resize(n);
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < 3; ++k) {
      const VertexIndex a = mesh.triangles[i][k], b = mesh.triangles[i][(k + 1) % 3];
      mesh.side_pseudonormals[i][k] =
          side_sum[{std::min(a.value(), b.value()), std::max(a.value(), b.value())}].normalized();
      const EdgeIndex e = mesh.on_face_boundary[i][k] ? P.FindEdge(a, b) : EdgeIndex();
      mesh.triangle_edges[i][k] = e.is_valid() ? e : EdgeIndex();
    }
  }
}

}  // namespace

TriangleMesh BuildTriangleMesh(const Polyhedron& P) {
  TriangleMesh mesh;
  mesh.first_triangle.reserve(P.num_faces() + 1);
  for (int f = 0; f < P.num_faces(); ++f) {
    mesh.first_triangle.push_back(static_cast<int>(mesh.triangles.size()));
    const Face& face = P.face(FaceIndex(f));
    FacePlanePolygon& fp = mesh.face_polygons.emplace_back();
    fp.basis = PlaneBasis(face.n_P);
    for (const auto& loop : face.loops) {
      fp.polygon.emplace_back();
      for (VertexIndex v : loop)
        fp.polygon.back().push_back(ProjectOntoBasis(fp.basis, P.vertex(v).p_P));
    }
    for (const Eigen::Vector2d& q : fp.polygon.front()) fp.box.extend(q);
    for (const auto& t : face.triangles) {
      mesh.triangles.push_back(t);
      mesh.on_face_boundary.push_back({IsLoopEdge(face, t[0], t[1]), IsLoopEdge(face, t[1], t[2]),
                                       IsLoopEdge(face, t[2], t[0])});
      mesh.triangle_face.push_back(FaceIndex(f));
    }
  }
  mesh.first_triangle.push_back(static_cast<int>(mesh.triangles.size()));
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
    OrientedTriangle& t = mesh.part_triangles.emplace_back();
    Eigen::AlignedBox3d& box = mesh.part_boxes.emplace_back();
    for (int k = 0; k < 3; ++k) {
      t.p_F[k] = P.vertex(mesh.triangles[i][k]).p_P;
      box.extend(t.p_F[k]);
    }
    t.on_face_boundary = mesh.on_face_boundary[i];
    mesh.triangle_normals.push_back(TriangleUnitNormal(t.p_F));
  }
  AddPseudonormals(P, mesh);
  for (FaceIndex f(0); f < P.num_faces(); ++f) {
    Eigen::AlignedBox3d& box = mesh.face_boxes.emplace_back();
    for (const auto& loop : P.face(f).loops) {
      for (VertexIndex v : loop) box.extend(P.vertex(v).p_P);
    }
    mesh.face_stars.push_back(StarFaces(P, ElementRef::Face(f)));
  }
  for (const Edge& e : P.edges()) {
    mesh.edge_boxes.emplace_back(P.vertex(e.v0).p_P.cwiseMin(P.vertex(e.v1).p_P),
                                 P.vertex(e.v0).p_P.cwiseMax(P.vertex(e.v1).p_P));
    mesh.edge_stars.push_back(
        StarFaces(P, ElementRef::Edge(EdgeIndex(static_cast<int>(mesh.edge_stars.size())))));
  }
  for (VertexIndex v(0); v < P.num_vertices(); ++v) {
    mesh.vertex_stars.push_back(StarFaces(P, ElementRef::Vertex(v)));
  }
  std::vector<std::array<Eigen::Vector3d, 3>> corners;
  corners.reserve(mesh.part_triangles.size());
  for (const OrientedTriangle& t : mesh.part_triangles) corners.push_back(t.p_F);
  mesh.bvh = internal::TriangleBvh(corners, mesh.triangle_face);
  return mesh;
}

ContactPair::ContactPair(Polyhedron moving, Polyhedron fixed, const ContactPairOptions& options)
    : moving_(std::move(moving)), fixed_(std::move(fixed)) {
  CFPLAN_THROW_UNLESS(
      options.relative_contact_tolerance > 0.0 && options.relative_contact_tolerance < 1e-2,
      "contact tolerance ", options.relative_contact_tolerance,
      " must be in (0, 0.01) (relative to the bounding-box diagonal)");
  CFPLAN_THROW_UNLESS(options.angular_tolerance > 0.0 && options.angular_tolerance < 1e-2,
                      "angular tolerance ", options.angular_tolerance, " must be in (0, 0.01) rad");
  CFPLAN_THROW_UNLESS(moving_.num_faces() > 0 && fixed_.num_faces() > 0,
                      "a contact pair needs two non-empty polyhedra");
  const double scale = std::max(moving_.diagonal(), fixed_.diagonal());
  tolerances_ =
      Tolerances::ForScale(scale, options.relative_contact_tolerance, options.angular_tolerance);
  collision_ = std::make_unique<CollisionData>();
  collision_->moving = BuildTriangleMesh(moving_);
  collision_->fixed = BuildTriangleMesh(fixed_);
}

ContactPair::~ContactPair() = default;
ContactPair::ContactPair(ContactPair&&) noexcept = default;
ContactPair& ContactPair::operator=(ContactPair&&) noexcept = default;

}  // namespace cfplan
