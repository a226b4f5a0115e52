#include "cfplan/core/mesh_import.h"

#include <gtest/gtest.h>

#include "test_utilities/expect.h"
#include "test_utilities/model_fixtures.h"

namespace cfplan {
namespace {

using testing::LoadModel;

struct Counts {
  const char* name;
  int vertices, edges, faces, genus;
};

TEST(LoadPolyhedron, PaperModelCounts) {
  const Counts expected[] = {{"paper/cube.obj", 8, 12, 6, 0},
                             {"paper/bar.obj", 8, 12, 6, 0},
                             {"paper/l_shape.obj", 12, 18, 8, 0},
                             {"paper/u_channel.obj", 16, 24, 10, 0}};
  for (const Counts& c : expected) {
    const Polyhedron p = LoadModel(c.name);
    EXPECT_EQ(p.num_vertices(), c.vertices) << c.name;
    EXPECT_EQ(p.num_edges(), c.edges) << c.name;
    EXPECT_EQ(p.num_faces(), c.faces) << c.name;
    EXPECT_EQ(p.genus(), c.genus) << c.name;
  }
}

TEST(LoadPolyhedron, PaperModelGeometry) {
  const Polyhedron cube = LoadModel("paper/cube.obj");
  EXPECT_NEAR(cube.volume(), 8000.0, 1e-9);
  EXPECT_TRUE(cube.bounding_box().min().isApprox(Eigen::Vector3d(-10, -10, -10)));
  const Polyhedron bar = LoadModel("paper/bar.obj");
  EXPECT_NEAR(bar.volume(), 100.0 * 20 * 20, 1e-9);
  const Polyhedron u = LoadModel("paper/u_channel.obj");
  EXPECT_NEAR(u.volume(), (60.0 * 20 + 2 * 20.0 * 40) * 80, 1e-9);
  int concave = 0;
  for (const Edge& e : u.edges()) concave += e.convex ? 0 : 1;
  EXPECT_EQ(concave, 2);
  const Polyhedron l = LoadModel("paper/l_shape.obj");
  concave = 0;
  for (const Edge& e : l.edges()) concave += e.convex ? 0 : 1;
  EXPECT_EQ(concave, 1);
}

TEST(LoadPolyhedron, UnreadableFileNamesPath) {
  CFPLAN_EXPECT_THROWS_MESSAGE(LoadPolyhedron("/nonexistent/dir/missing.obj"),
                               "/nonexistent/dir/missing.obj");
}

}  // namespace
}  // namespace cfplan
