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

TEST(LoadPolyhedron, ThirdPartyModelCounts) {
  const std::string agh = "third_party/agh-scene-props/";
  const std::string factory = "third_party/isaacgymenvs-factory/factory_rectangular_";
  std::vector<Counts> expected;
  std::vector<std::string> names;
  for (int n : {4, 6, 8, 12}) {
    names.push_back(agh + "pegs/" + std::to_string(n) + "gon_peg.stl");
    expected.push_back({nullptr, 2 * n, 3 * n, n + 2, 0});
    names.push_back(agh + "holes/" + std::to_string(n) + "gon_box_t5mm.stl");
    expected.push_back({nullptr, 2 * n + 8, 3 * n + 12, n + 6, 1});
  }
  for (const char* peg : {"peg_8mm_loose", "peg_8mm_tight", "peg_16mm_loose"}) {
    names.push_back(factory + peg + "_subdiv_3x.obj");
    expected.push_back({nullptr, 16, 24, 10, 0});
  }
  for (const char* hole : {"hole_8mm", "hole_16mm"}) {
    names.push_back(factory + hole + "_subdiv_3x.obj");
    expected.push_back({nullptr, 16, 24, 10, 1});
  }
  for (std::size_t i = 0; i < names.size(); ++i) {
    SCOPED_TRACE(names[i]);
    const Polyhedron p = LoadModel(names[i]);
    EXPECT_EQ(p.num_vertices(), expected[i].vertices);
    EXPECT_EQ(p.num_edges(), expected[i].edges);
    EXPECT_EQ(p.num_faces(), expected[i].faces);
    EXPECT_EQ(p.genus(), expected[i].genus);
    EXPECT_EQ(p.num_hole_loops(), 2 * expected[i].genus);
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
