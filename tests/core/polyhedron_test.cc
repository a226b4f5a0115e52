#include "cfplan/core/polyhedron.h"

#include <gtest/gtest.h>

#include "test_utilities/expect.h"
#include "test_utilities/model_fixtures.h"

namespace cfplan {
namespace {

using testing::MakeBox;
using testing::MakePrism;
using Points = std::vector<Eigen::Vector3d>;
using Faces = std::vector<std::vector<std::vector<int>>>;

TEST(PolyhedronFromPolygons, BoxCountsAndGeometry) {
  const Polyhedron box = MakeBox(Eigen::Vector3d(2, 4, 6), Eigen::Vector3d(1, 1, 1));
  EXPECT_EQ(box.num_vertices(), 8);
  EXPECT_EQ(box.num_edges(), 12);
  EXPECT_EQ(box.num_faces(), 6);
  EXPECT_EQ(box.genus(), 0);
  EXPECT_NEAR(box.volume(), 48.0, 1e-12);
  EXPECT_TRUE(box.bounding_box().min().isApprox(Eigen::Vector3d(0, -1, -2)));
  EXPECT_TRUE(box.bounding_box().max().isApprox(Eigen::Vector3d(2, 3, 4)));
  // Faces in input order: -x, +x, -y, +y, -z, +z.
  const Eigen::Vector3d normals[6] = {-Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitX(),
                                      -Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitY(),
                                      -Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitZ()};
  const double areas[6] = {24, 24, 12, 12, 8, 8};
  for (int f = 0; f < 6; ++f) {
    const Face& face = box.face(FaceIndex(f));
    EXPECT_TRUE(face.n_P.isApprox(normals[f])) << f;
    EXPECT_NEAR(face.area, areas[f], 1e-12) << f;
    EXPECT_EQ(face.triangles.size(), 2u);
  }
  for (const Edge& edge : box.edges()) {
    EXPECT_TRUE(edge.convex);
    EXPECT_NEAR(edge.n_P.norm(), 1.0, 1e-15);
    EXPECT_NEAR(edge.n_P.dot(edge.direction_P), 0.0, 1e-15);
  }
  for (const Vertex& vertex : box.vertices()) {
    EXPECT_EQ(vertex.faces.size(), 3u);
    EXPECT_EQ(vertex.edges.size(), 3u);
    // Normalised sum of three axis normals: (±1, ±1, ±1)/sqrt(3), pointing away from the centre.
    const Eigen::Vector3d expected =
        (vertex.p_P - Eigen::Vector3d(1, 1, 1)).cwiseSign() / std::sqrt(3.0);
    EXPECT_TRUE(vertex.n_P.isApprox(expected));
  }
}

TEST(PolyhedronFromPolygons, VerticesKeepInputOrder) {
  const Polyhedron box = MakeBox(Eigen::Vector3d(2, 2, 2));
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d sign((i & 1) ? 1.0 : -1.0, (i & 2) ? 1.0 : -1.0, (i & 4) ? 1.0 : -1.0);
    EXPECT_TRUE(box.vertex(VertexIndex(i)).p_P.isApprox(sign)) << i;
  }
}

TEST(PolyhedronFromPolygons, EdgeLeftRightFollowLoops) {
  const Polyhedron box = MakeBox(Eigen::Vector3d(1, 1, 1));
  for (int e = 0; e < box.num_edges(); ++e) {
    const Edge& edge = box.edge(EdgeIndex(e));
    auto runs = [&](FaceIndex f, VertexIndex a, VertexIndex b) {
      const auto& loop = box.face(f).loops[0];
      for (std::size_t k = 0; k < loop.size(); ++k) {
        if (loop[k] == a && loop[(k + 1) % loop.size()] == b) return true;
      }
      return false;
    };
    EXPECT_TRUE(runs(edge.left, edge.v0, edge.v1)) << e;
    EXPECT_TRUE(runs(edge.right, edge.v1, edge.v0)) << e;
    EXPECT_EQ(box.FindEdge(edge.v0, edge.v1), EdgeIndex(e));
    EXPECT_EQ(box.FindEdge(edge.v1, edge.v0), EdgeIndex(e));
  }
  EXPECT_FALSE(box.FindEdge(VertexIndex(0), VertexIndex(7)).is_valid());
}

TEST(PolyhedronFromPolygons, LShapeHasOneConcaveEdge) {
  const Polyhedron l = MakePrism({{0, 0}, {80, 0}, {80, 20}, {20, 20}, {20, 80}, {0, 80}}, 80);
  EXPECT_EQ(l.num_vertices(), 12);
  EXPECT_EQ(l.num_edges(), 18);
  EXPECT_EQ(l.num_faces(), 8);
  EXPECT_NEAR(l.volume(), (80.0 * 20 + 20.0 * 60) * 80, 1e-9);
  int concave = 0;
  for (const Edge& edge : l.edges()) {
    if (edge.convex) continue;
    ++concave;
    const Eigen::Vector3d p0 = l.vertex(edge.v0).p_P;
    EXPECT_DOUBLE_EQ(p0.x(), 20.0);
    EXPECT_DOUBLE_EQ(p0.z(), 20.0);
    EXPECT_NEAR(std::abs(edge.direction_P.y()), 1.0, 1e-15);
    // The outward normal of a concave edge points out of the solid: (-1, 0, -1)... no: toward
    // +x,+z.
    EXPECT_TRUE(edge.n_P.isApprox(Eigen::Vector3d(1, 0, 1).normalized()));
  }
  EXPECT_EQ(concave, 1);
  // The front face (L-profile) is non-convex; its triangulation covers it exactly.
  EXPECT_NEAR(l.face(FaceIndex(0)).area, 80.0 * 20 + 20.0 * 60, 1e-9);
  EXPECT_EQ(l.face(FaceIndex(0)).triangles.size(), 4u);
}

TEST(PolyhedronFromPolygons, FramesFollowPaperSection22) {
  const Polyhedron box = MakeBox(Eigen::Vector3d(2, 2, 2));
  for (int f = 0; f < box.num_faces(); ++f) {
    const Face& face = box.face(FaceIndex(f));
    const Eigen::Isometry3d X = box.FaceFrame(FaceIndex(f));
    EXPECT_TRUE(X.translation().isApprox(box.vertex(face.loops[0][0]).p_P));
    EXPECT_TRUE(X.linear().col(2).isApprox(face.n_P));
    const Eigen::Vector3d x_expected =
        (box.vertex(face.loops[0][1]).p_P - box.vertex(face.loops[0][0]).p_P).normalized();
    EXPECT_TRUE(X.linear().col(0).isApprox(x_expected));
    EXPECT_NEAR(X.linear().determinant(), 1.0, 1e-14);
    EXPECT_TRUE((X.linear().transpose() * X.linear()).isIdentity(1e-14));
  }
  for (int e = 0; e < box.num_edges(); ++e) {
    const Edge& edge = box.edge(EdgeIndex(e));
    const Eigen::Isometry3d X = box.EdgeFrame(EdgeIndex(e));
    EXPECT_TRUE(X.translation().isApprox(box.vertex(edge.v0).p_P));
    EXPECT_TRUE(X.linear().col(0).isApprox(edge.direction_P));
    EXPECT_TRUE(X.linear().col(2).isApprox(edge.n_P));
    EXPECT_TRUE(X.linear().col(1).isApprox(edge.n_P.cross(edge.direction_P)));
    EXPECT_NEAR(X.linear().determinant(), 1.0, 1e-14);
  }
  const Eigen::Isometry3d X_v = box.VertexFrame(VertexIndex(3));
  EXPECT_TRUE(X_v.linear().isIdentity());
  EXPECT_TRUE(X_v.translation().isApprox(box.vertex(VertexIndex(3)).p_P));
}

TEST(PolyhedronFromPolygons, DropsCollinearMidEdgePoints) {
  // Unit cube whose bottom front edge carries a mid-edge point (index 8), used by both faces.
  const Points points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0},  {0, 0, 1},
                         {1, 0, 1}, {0, 1, 1}, {1, 1, 1}, {0.5, 0, 0}};
  const Faces faces = {{{0, 4, 6, 2}}, {{1, 3, 7, 5}},    {{0, 8, 1, 5, 4}},
                       {{2, 6, 7, 3}}, {{0, 2, 3, 1, 8}}, {{4, 5, 7, 6}}};
  const Polyhedron cube = Polyhedron::FromPolygons(points, faces, "cube with mid-edge point");
  EXPECT_EQ(cube.num_vertices(), 8);
  EXPECT_EQ(cube.num_edges(), 12);
  EXPECT_EQ(cube.face(FaceIndex(2)).loops[0].size(), 4u);
  EXPECT_EQ(cube.face(FaceIndex(4)).loops[0].size(), 4u);
  EXPECT_NEAR(cube.volume(), 1.0, 1e-14);
}

TEST(PolyhedronFromPolygons, FaceWithHoleGivesGenusOne) {
  // A square frame: 4x4 outer, 2x2 through-hole, thickness 1 (z in [0, 1]).
  Points points;
  const double outer[4][2] = {{0, 0}, {4, 0}, {4, 4}, {0, 4}};
  const double inner[4][2] = {{1, 1}, {3, 1}, {3, 3}, {1, 3}};
  for (double z : {0.0, 1.0}) {
    for (const auto& p : outer) points.emplace_back(p[0], p[1], z);
    for (const auto& p : inner) points.emplace_back(p[0], p[1], z);
  }
  // Indices: bottom outer 0-3, bottom inner 4-7, top outer 8-11, top inner 12-15.
  Faces faces;
  faces.push_back({{8, 9, 10, 11}, {12, 15, 14, 13}});  // top, hole clockwise
  faces.push_back({{0, 3, 2, 1}, {4, 5, 6, 7}});        // bottom (normal -z)
  for (int i = 0; i < 4; ++i) {
    const int j = (i + 1) % 4;
    faces.push_back({{i, j, j + 8, i + 8}});            // outer walls
    faces.push_back({{j + 4, i + 4, i + 12, j + 12}});  // hole walls, facing inward
  }
  const Polyhedron frame = Polyhedron::FromPolygons(points, faces, "frame");
  EXPECT_EQ(frame.num_vertices(), 16);
  EXPECT_EQ(frame.num_edges(), 24);
  EXPECT_EQ(frame.num_faces(), 10);
  EXPECT_EQ(frame.num_hole_loops(), 2);
  EXPECT_EQ(frame.genus(), 1);
  EXPECT_NEAR(frame.volume(), 12.0, 1e-12);
  EXPECT_NEAR(frame.face(FaceIndex(0)).area, 12.0, 1e-12);
  int concave = 0;
  for (const Edge& edge : frame.edges()) concave += edge.convex ? 0 : 1;
  EXPECT_EQ(concave, 4);
}

TEST(PolyhedronFromPolygons, RejectsOpenSurface) {
  const Polyhedron box = MakeBox(Eigen::Vector3d(1, 1, 1));
  Points points;
  for (const Vertex& v : box.vertices()) points.push_back(v.p_P);
  Faces faces = {{{0, 4, 6, 2}}, {{1, 3, 7, 5}}, {{0, 1, 5, 4}}, {{2, 6, 7, 3}}, {{0, 2, 3, 1}}};
  CFPLAN_EXPECT_THROWS_MESSAGE(Polyhedron::FromPolygons(points, faces, "open-box"),
                               "open-box: not closed");
}

TEST(PolyhedronFromPolygons, RejectsInwardOrientation) {
  Points points;
  const Polyhedron box = MakeBox(Eigen::Vector3d(1, 1, 1));
  for (const Vertex& v : box.vertices()) points.push_back(v.p_P);
  Faces faces = {{{0, 4, 6, 2}}, {{1, 3, 7, 5}}, {{0, 1, 5, 4}},
                 {{2, 6, 7, 3}}, {{0, 2, 3, 1}}, {{4, 5, 7, 6}}};
  for (auto& face : faces) std::reverse(face[0].begin(), face[0].end());
  CFPLAN_EXPECT_THROWS_MESSAGE(Polyhedron::FromPolygons(points, faces, "inside-out"),
                               "oriented inward");
}

TEST(PolyhedronFromPolygons, RejectsInconsistentOrientation) {
  Points points;
  const Polyhedron box = MakeBox(Eigen::Vector3d(1, 1, 1));
  for (const Vertex& v : box.vertices()) points.push_back(v.p_P);
  Faces faces = {{{0, 4, 6, 2}}, {{1, 3, 7, 5}}, {{0, 1, 5, 4}},
                 {{2, 6, 7, 3}}, {{0, 2, 3, 1}}, {{6, 7, 5, 4}}};
  CFPLAN_EXPECT_THROWS_MESSAGE(Polyhedron::FromPolygons(points, faces, "flipped-top"),
                               "not manifold");
}

TEST(PolyhedronFromPolygons, RejectsNonPlanarFace) {
  Points points;
  const Polyhedron box = MakeBox(Eigen::Vector3d(1, 1, 1));
  for (const Vertex& v : box.vertices()) points.push_back(v.p_P);
  points[7].z() += 0.01;
  const Faces faces = {{{0, 4, 6, 2}}, {{1, 3, 7, 5}}, {{0, 1, 5, 4}},
                       {{2, 6, 7, 3}}, {{0, 2, 3, 1}}, {{4, 5, 7, 6}}};
  CFPLAN_EXPECT_THROWS_MESSAGE(Polyhedron::FromPolygons(points, faces, "warped"),
                               "warped: face 5 is not planar");
}

TEST(PolyhedronFromPolygons, RejectsNonFiniteAndTooFewPoints) {
  Points points;
  const Polyhedron box = MakeBox(Eigen::Vector3d(1, 1, 1));
  for (const Vertex& v : box.vertices()) points.push_back(v.p_P);
  const Faces faces = {{{0, 4, 6, 2}}, {{1, 3, 7, 5}}, {{0, 1, 5, 4}},
                       {{2, 6, 7, 3}}, {{0, 2, 3, 1}}, {{4, 5, 7, 6}}};
  Points bad = points;
  bad[5].y() = std::numeric_limits<double>::quiet_NaN();
  CFPLAN_EXPECT_THROWS_MESSAGE(Polyhedron::FromPolygons(bad, faces, "nan-box"),
                               "nan-box: non-finite coordinate in point 5");
  const Points three = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  CFPLAN_EXPECT_THROWS_MESSAGE(
      Polyhedron::FromPolygons(three, {{{0, 1, 2}}, {{0, 2, 1}}}, "triangle"),
      "at least 4 vertices");
}

TEST(PolyhedronFromPolygons, RejectsZeroAreaFace) {
  // A "tetrahedron" whose four points are coplanar: every face has zero area... or the volume.
  const Points flat = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
  CFPLAN_EXPECT_THROWS_MESSAGE(
      Polyhedron::FromPolygons(flat, {{{0, 1, 2}}, {{0, 3, 1}}, {{1, 3, 2}}, {{0, 2, 3}}}, "flat"),
      "flat: ");
  // A face whose loop has three collinear points.
  const Points points = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  CFPLAN_EXPECT_THROWS_MESSAGE(
      Polyhedron::FromPolygons(points, {{{0, 1, 2}}, {{0, 3, 4}}, {{1, 4, 3}}, {{2, 4, 1}}},
                               "sliver"),
      "zero area");
}

TEST(PolyhedronFromPolygons, RejectsNonManifoldVertex) {
  // Two tetrahedra sharing only one vertex (point 0): the link of point 0 is two disks.
  const Points points = {{0, 0, 0},  {1, 0, 0},  {0, 1, 0}, {0, 0, 1},
                         {-1, 0, 0}, {0, -1, 0}, {0, 0, -1}};
  const Faces faces = {{{0, 2, 1}}, {{0, 1, 3}}, {{0, 3, 2}}, {{1, 2, 3}},
                       {{0, 5, 4}}, {{0, 4, 6}}, {{0, 6, 5}}, {{4, 5, 6}}};
  CFPLAN_EXPECT_THROWS_MESSAGE(Polyhedron::FromPolygons(points, faces, "bowtie"),
                               "bowtie: not manifold at point 0");
}

TEST(PolyhedronFromPolygons, RejectsCoplanarNeighbours) {
  // The top of a box split into two coplanar faces.
  const Points points = {{0, 0, 0}, {2, 0, 0}, {0, 1, 0}, {2, 1, 0}, {0, 0, 1},
                         {2, 0, 1}, {0, 1, 1}, {2, 1, 1}, {1, 0, 1}, {1, 1, 1}};
  const Faces faces = {{{0, 4, 6, 2}}, {{1, 3, 7, 5}}, {{0, 1, 5, 8, 4}}, {{2, 6, 9, 7, 3}},
                       {{0, 2, 3, 1}}, {{4, 8, 9, 6}}, {{8, 5, 7, 9}}};
  CFPLAN_EXPECT_THROWS_MESSAGE(Polyhedron::FromPolygons(points, faces, "split-top"), "coplanar");
}

}  // namespace
}  // namespace cfplan
