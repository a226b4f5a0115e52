// Invariants of every model under data/models, loaded through the real import path.

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include <gtest/gtest.h>

#include "cfplan/core/mesh_import.h"
#include "cfplan/core/polyhedron.h"
#include "test_utilities/model_fixtures.h"

namespace cfplan {
namespace {

using Eigen::Vector3d;

class PolyhedronInvariants : public ::testing::TestWithParam<std::string> {
 protected:
  // Each model is imported once for all the invariant tests (keeps the sanitizer run fast).
  void SetUp() override {
    static std::map<std::string, Polyhedron> cache;
    auto it = cache.find(GetParam());
    if (it == cache.end()) it = cache.emplace(GetParam(), testing::LoadModel(GetParam())).first;
    model_ = it->second;
  }
  Polyhedron model_;
};

// Ray-parity point-in-solid test over the face triangulations.
bool Inside(const Polyhedron& P, const Vector3d& x) {
  const Vector3d dir = Vector3d(0.5773, 0.5571, 0.5969).normalized();
  int crossings = 0;
  for (const Face& face : P.faces()) {
    for (const auto& t : face.triangles) {
      const Vector3d a = P.vertex(t[0]).p_P, b = P.vertex(t[1]).p_P, c = P.vertex(t[2]).p_P;
      // Moller-Trumbore.
      const Vector3d e1 = b - a, e2 = c - a;
      const Vector3d h = dir.cross(e2);
      const double det = e1.dot(h);
      if (std::abs(det) < 1e-300) continue;
      const Vector3d s = x - a;
      const double u = s.dot(h) / det;
      const Vector3d q = s.cross(e1);
      const double v = dir.dot(q) / det;
      const double t_ray = e2.dot(q) / det;
      if (u >= 0 && v >= 0 && u + v <= 1 && t_ray > 0) ++crossings;
    }
  }
  return crossings % 2 == 1;
}

int ExpectedGenus(const std::string& name) {
  // The insertion box has four through-holes, single-hole blocks and plates one; a blind hole
  // and everything else is a ball.
  if (name.find("insertion_box") != std::string::npos) return 4;
  if (name.find("blind") != std::string::npos || name.find("with_floor") != std::string::npos) {
    return 0;
  }
  return (name.find("hole") != std::string::npos || name.find("_box_") != std::string::npos) ? 1
                                                                                             : 0;
}

TEST_P(PolyhedronInvariants, ClosedAndEulerPoincare) {
  const Polyhedron& P = model_;
  EXPECT_EQ(P.genus(), ExpectedGenus(GetParam()));
  EXPECT_EQ(P.num_vertices() - P.num_edges() + P.num_faces() - P.num_hole_loops(),
            2 * (1 - P.genus()));
  std::vector<int> uses(P.num_edges(), 0);
  for (int f = 0; f < P.num_faces(); ++f) {
    const Face& face = P.face(FaceIndex(f));
    std::size_t corners = 0;
    for (const auto& loop : face.loops) corners += loop.size();
    ASSERT_EQ(face.edges.size(), corners);
    for (EdgeIndex e : face.edges) {
      ++uses[e];
      const Edge& edge = P.edge(e);
      EXPECT_TRUE(edge.left == FaceIndex(f) || edge.right == FaceIndex(f));
    }
  }
  for (int e = 0; e < P.num_edges(); ++e) {
    const Edge& edge = P.edge(EdgeIndex(e));
    EXPECT_EQ(uses[e], 2) << "edge " << e;
    EXPECT_NE(edge.left, edge.right);
    EXPECT_TRUE(edge.left.is_valid() && edge.right.is_valid());
  }
}

TEST_P(PolyhedronInvariants, FramesOrthonormalRightHanded) {
  const Polyhedron& P = model_;
  auto check = [](const Eigen::Isometry3d& X) {
    EXPECT_TRUE((X.linear().transpose() * X.linear()).isIdentity(1e-12));
    EXPECT_NEAR(X.linear().determinant(), 1.0, 1e-12);
  };
  for (int v = 0; v < P.num_vertices(); ++v) check(P.VertexFrame(VertexIndex(v)));
  for (int e = 0; e < P.num_edges(); ++e) {
    const Eigen::Isometry3d X = P.EdgeFrame(EdgeIndex(e));
    check(X);
    const Edge& edge = P.edge(EdgeIndex(e));
    EXPECT_TRUE(X.linear().col(0).isApprox(edge.direction_P, 1e-12));
    EXPECT_TRUE(X.linear().col(2).isApprox(edge.n_P, 1e-12));
  }
  for (int f = 0; f < P.num_faces(); ++f) {
    const Eigen::Isometry3d X = P.FaceFrame(FaceIndex(f));
    check(X);
    EXPECT_TRUE(X.linear().col(2).isApprox(P.face(FaceIndex(f)).n_P, 1e-12));
  }
}

TEST_P(PolyhedronInvariants, NormalsPointOutward) {
  const Polyhedron& P = model_;
  EXPECT_GT(P.volume(), 0.0);
  const double eps = 1e-6 * P.diagonal();
  for (int f = 0; f < P.num_faces(); ++f) {
    const Face& face = P.face(FaceIndex(f));
    // Centroid of the face's largest triangle, nudged along the normal both ways.
    double best = -1.0;
    Vector3d centroid = Vector3d::Zero();
    for (const auto& t : face.triangles) {
      const Vector3d a = P.vertex(t[0]).p_P, b = P.vertex(t[1]).p_P, c = P.vertex(t[2]).p_P;
      const double area = (b - a).cross(c - a).norm();
      if (area > best) {
        best = area;
        centroid = (a + b + c) / 3.0;
      }
    }
    EXPECT_FALSE(Inside(P, centroid + eps * face.n_P)) << "face " << f;
    EXPECT_TRUE(Inside(P, centroid - eps * face.n_P)) << "face " << f;
  }
}

TEST_P(PolyhedronInvariants, VerticesExactlyOnTheirFacePlanes) {
  const Polyhedron& P = model_;
  const double tolerance = 1e-12 * P.diagonal();
  for (int v = 0; v < P.num_vertices(); ++v) {
    const Vertex& vertex = P.vertex(VertexIndex(v));
    ASSERT_GE(vertex.faces.size(), 3u);
    EXPECT_TRUE(std::is_sorted(vertex.faces.begin(), vertex.faces.end()));
    EXPECT_TRUE(std::is_sorted(vertex.edges.begin(), vertex.edges.end()));
    EXPECT_EQ(vertex.edges.size(), vertex.faces.size());
    Vector3d sum = Vector3d::Zero();
    for (FaceIndex f : vertex.faces) {
      const Face& face = P.face(f);
      EXPECT_NEAR(face.n_P.dot(vertex.p_P), face.offset, tolerance) << "vertex " << v;
      sum += face.n_P;
    }
    EXPECT_TRUE(vertex.n_P.isApprox(sum.normalized(), 1e-12));
  }
}

TEST_P(PolyhedronInvariants, EdgesConsistentWithFaces) {
  const Polyhedron& P = model_;
  for (int e = 0; e < P.num_edges(); ++e) {
    const Edge& edge = P.edge(EdgeIndex(e));
    const Vector3d d = P.vertex(edge.v1).p_P - P.vertex(edge.v0).p_P;
    EXPECT_NEAR(edge.length, d.norm(), 1e-12 * P.diagonal());
    EXPECT_TRUE(edge.direction_P.isApprox(d.normalized(), 1e-12));
    EXPECT_NEAR(edge.n_P.dot(edge.direction_P), 0.0, 1e-14);
    const Vector3d& n_left = P.face(edge.left).n_P;
    const Vector3d& n_right = P.face(edge.right).n_P;
    const Vector3d sum = n_left + n_right;
    EXPECT_TRUE(edge.n_P.isApprox((sum - sum.dot(edge.direction_P) * edge.direction_P).normalized(),
                                  1e-12));
    // The sum itself is perpendicular to the edge up to the faces' planarity.
    EXPECT_NEAR(sum.normalized().dot(edge.direction_P), 0.0, 1e-9);
    EXPECT_EQ(edge.convex, n_left.cross(n_right).dot(edge.direction_P) > 0.0);
    EXPECT_EQ(P.FindEdge(edge.v0, edge.v1), EdgeIndex(e));
  }
}

TEST_P(PolyhedronInvariants, FaceAreaIsSumOfTriangles) {
  const Polyhedron& P = model_;
  for (int f = 0; f < P.num_faces(); ++f) {
    const Face& face = P.face(FaceIndex(f));
    Vector3d newell = Vector3d::Zero();
    std::set<int> face_vertices;
    for (const auto& loop : face.loops) {
      for (std::size_t k = 0; k < loop.size(); ++k) {
        newell += P.vertex(loop[k]).p_P.cross(P.vertex(loop[(k + 1) % loop.size()]).p_P);
        face_vertices.insert(loop[k]);
      }
    }
    double triangles = 0.0;
    for (const auto& t : face.triangles) {
      const Vector3d a = P.vertex(t[0]).p_P, b = P.vertex(t[1]).p_P, c = P.vertex(t[2]).p_P;
      const Vector3d cross = (b - a).cross(c - a);
      EXPECT_GT(cross.dot(face.n_P), 0.0) << "face " << f << " triangle not counter-clockwise";
      triangles += 0.5 * cross.norm();
      for (VertexIndex v : t) EXPECT_TRUE(face_vertices.count(v)) << "face " << f;
    }
    const double area = 0.5 * newell.dot(face.n_P);
    EXPECT_NEAR(triangles, area, 1e-9 * area) << "face " << f;
    EXPECT_NEAR(face.area, area, 1e-9 * area) << "face " << f;
  }
}

TEST_P(PolyhedronInvariants, LoadingTwiceGivesIdenticalElements) {
  const Polyhedron again = testing::LoadModel(GetParam());
  ASSERT_EQ(again.num_vertices(), model_.num_vertices());
  ASSERT_EQ(again.num_edges(), model_.num_edges());
  ASSERT_EQ(again.num_faces(), model_.num_faces());
  for (int v = 0; v < model_.num_vertices(); ++v) {
    EXPECT_EQ(again.vertex(VertexIndex(v)).p_P, model_.vertex(VertexIndex(v)).p_P);
    EXPECT_EQ(again.vertex(VertexIndex(v)).edges, model_.vertex(VertexIndex(v)).edges);
  }
  for (int e = 0; e < model_.num_edges(); ++e) {
    const Edge &a = again.edge(EdgeIndex(e)), &b = model_.edge(EdgeIndex(e));
    EXPECT_TRUE(a.v0 == b.v0 && a.v1 == b.v1 && a.left == b.left && a.right == b.right);
  }
  for (int f = 0; f < model_.num_faces(); ++f) {
    EXPECT_EQ(again.face(FaceIndex(f)).loops, model_.face(FaceIndex(f)).loops);
    EXPECT_EQ(again.face(FaceIndex(f)).triangles, model_.face(FaceIndex(f)).triangles);
  }
}

std::string TestName(const ::testing::TestParamInfo<std::string>& info) {
  std::string name = info.param;
  for (char& c : name) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  return name;
}

INSTANTIATE_TEST_SUITE_P(AllModels, PolyhedronInvariants,
                         ::testing::ValuesIn(testing::AllModelNames()), TestName);

TEST(AllModelNames, FindsEveryDataModelSorted) {
  const std::vector<std::string> names = testing::AllModelNames();
  EXPECT_TRUE(std::is_sorted(names.begin(), names.end()));
  EXPECT_TRUE(std::adjacent_find(names.begin(), names.end()) == names.end());
  for (const char* expected :
       {"formats/l_shape.off", "formats/l_shape_binary.stl", "paper/cube.obj",
        "paper/u_channel.obj", "third_party/agh-scene-props/holes/4gon_box_t5mm.stl",
        "third_party/agh-scene-props/pegs/12gon_peg.stl",
        "third_party/isaacgymenvs-factory/factory_rectangular_hole_16mm_subdiv_3x.obj"}) {
    EXPECT_NE(std::find(names.begin(), names.end(), expected), names.end()) << expected;
  }
  for (const std::string& name : names) {
    EXPECT_EQ(name.find("README"), std::string::npos);
    EXPECT_EQ(name.find(".txt"), std::string::npos);
  }
  EXPECT_GE(names.size(), 5u + 4u + 9u + 6u);  // formats, paper, AGH, Factory (others may add)
}

}  // namespace
}  // namespace cfplan
