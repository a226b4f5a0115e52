#include "cfplan/core/mesh_import.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include <gtest/gtest.h>

#include "cfplan/core/constants.h"
#include "cfplan/core/mesh_generators.h"
#include "cfplan/core/random.h"
#include "test_utilities/cli_runner.h"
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
  // Optional AGH model: one block with 4-, 6-, 8- and 12-gon through-holes (30 hole walls).
  names.push_back(agh + "holes/insertion_box_t5mm.stl");
  expected.push_back({nullptr, 8 + 2 * 30, 12 + 3 * 30, 6 + 30, 4});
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

TEST(LoadPolyhedron, FacetedRoundPegImports) {
  // Optional acceptance: the faceted cylinder imports (its closedness, orientation and planarity
  // are checked by the invariant tests over every model).
  const Polyhedron peg =
      LoadModel("third_party/isaacgymenvs-factory/factory_round_peg_8mm_loose.obj");
  EXPECT_EQ(peg.genus(), 0);
  EXPECT_GT(peg.num_faces(), 100);
  // Close to a cylinder of diameter 7.986 mm and length 50 mm (the facets cut in a little).
  const Eigen::Vector3d size = peg.bounding_box().sizes();
  EXPECT_NEAR(size.z(), 0.05, 1e-6);
  const double cylinder = kPi * 0.25 * 7.986e-3 * 7.986e-3 * 0.05;
  EXPECT_NEAR(peg.volume(), cylinder, 0.01 * cylinder);
}

TEST(LoadPolyhedron, FacesAndVerticesFollowFileOrder) {
  // cube.obj lists its faces -z, +z, -y, +y, -x, +x; its first face "f 1 4 3 2" uses the corners
  // (-,-,-), (-,+,-), (+,+,-), (+,-,-) first.
  const Polyhedron cube = LoadModel("paper/cube.obj");
  const Eigen::Vector3d normals[6] = {-Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitZ(),
                                      -Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitY(),
                                      -Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitX()};
  for (int f = 0; f < 6; ++f) {
    EXPECT_TRUE(cube.face(FaceIndex(f)).n_P.isApprox(normals[f])) << f;
  }
  const Eigen::Vector3d first_vertices[4] = {
      {-10, -10, -10}, {-10, 10, -10}, {10, 10, -10}, {10, -10, -10}};
  for (int v = 0; v < 4; ++v) {
    EXPECT_TRUE(cube.vertex(VertexIndex(v)).p_P.isApprox(first_vertices[v])) << v;
  }
  // For every paper model (one polygon per face), face i has exactly the corners of the file's
  // i-th polygon, in the same cyclic order. This includes the U-channel's two coplanar wall tops.
  for (const char* name :
       {"paper/cube.obj", "paper/bar.obj", "paper/l_shape.obj", "paper/u_channel.obj"}) {
    SCOPED_TRACE(name);
    std::ifstream file(testing::ModelPath(name));
    std::vector<Eigen::Vector3d> v;
    std::vector<std::vector<int>> polygons;
    for (std::string line; std::getline(file, line);) {
      std::istringstream in(line);
      std::string tag;
      in >> tag;
      if (tag == "v") {
        Eigen::Vector3d p;
        in >> p.x() >> p.y() >> p.z();
        v.push_back(p);
      } else if (tag == "f") {
        polygons.emplace_back();
        for (int i; in >> i;) polygons.back().push_back(i - 1);
      }
    }
    const Polyhedron P = LoadModel(name);
    ASSERT_EQ(P.num_faces(), static_cast<int>(polygons.size()));
    for (int f = 0; f < P.num_faces(); ++f) {
      const auto& loop = P.face(FaceIndex(f)).loops[0];
      ASSERT_EQ(loop.size(), polygons[f].size()) << "face " << f;
      const auto start = std::find_if(polygons[f].begin(), polygons[f].end(),
                                      [&](int i) { return v[i].isApprox(P.vertex(loop[0]).p_P); });
      ASSERT_NE(start, polygons[f].end()) << "face " << f;
      const std::size_t offset = start - polygons[f].begin();
      for (std::size_t k = 0; k < loop.size(); ++k) {
        EXPECT_TRUE(P.vertex(loop[k]).p_P.isApprox(v[polygons[f][(offset + k) % loop.size()]]))
            << "face " << f << " corner " << k;
      }
    }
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

TEST(LoadPolyhedron, TextCoordinatesArriveAsPrinted) {
  // The AGH parts are ASCII STL: the square peg's faces lie at x, y = +-14.1421 and the hole's at
  // +-14.4957, exactly as printed (assimp's float32 gave 14.14210033 and 14.49569988).
  const std::string agh = "third_party/agh-scene-props/";
  for (const auto& [model, half_side] :
       {std::make_pair(agh + "pegs/4gon_peg.stl", 14.1421),
        std::make_pair(agh + "holes/4gon_box_t5mm.stl", 14.4957)}) {
    SCOPED_TRACE(model);
    const Polyhedron P = LoadModel(model);
    int on_side = 0;
    for (const Vertex& v : P.vertices()) {
      on_side += std::abs(v.p_P.x()) == half_side && std::abs(v.p_P.y()) == half_side;
    }
    EXPECT_EQ(on_side, 8);
  }
  // A 0.1 x 0.2 x 0.3 box at (14.4957, -0.7, 1e-3) in every text format (PLY declaring float).
  const double lo[3] = {14.4957, -0.7, 1e-3};
  const double hi[3] = {14.5957, -0.5, 0.301};
  const char* x[2] = {"14.4957", "14.5957"};
  const char* y[2] = {"-0.7", "-0.5"};
  const char* z[2] = {"1e-3", "0.301"};
  std::string vertices;
  for (int k = 0; k < 8; ++k) {
    vertices += std::string(x[k & 1]) + " " + y[(k >> 1) & 1] + " " + z[k >> 2] + "\n";
  }
  // Corner k has bits (x, y, z); quads counter-clockwise seen from outside.
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  std::string obj, off_faces;
  for (const auto& q : quads) {
    obj += "f " + std::to_string(q[0] + 1) + " " + std::to_string(q[1] + 1) + " " +
           std::to_string(q[2] + 1) + " " + std::to_string(q[3] + 1) + "\n";
    off_faces += "4 " + std::to_string(q[0]) + " " + std::to_string(q[1]) + " " +
                 std::to_string(q[2]) + " " + std::to_string(q[3]) + "\n";
  }
  std::string obj_vertices;
  for (std::size_t start = 0, end; (end = vertices.find('\n', start)) != std::string::npos;
       start = end + 1) {
    obj_vertices += "v " + vertices.substr(start, end - start + 1);
  }
  const std::string files[][2] = {{"box.obj", obj_vertices + obj},
                                  {"box.off", "OFF\n8 6 0\n" + vertices + off_faces},
                                  {"box.ply",
                                   "ply\nformat ascii 1.0\nelement vertex 8\nproperty float x\n"
                                   "property float y\nproperty float z\nelement face 6\n"
                                   "property list uchar int vertex_indices\nend_header\n" +
                                       vertices + off_faces}};
  const testing::TemporaryDirectory dir;
  for (const auto& file : files) {
    SCOPED_TRACE(file[0]);
    testing::WriteTextFile(dir.File(file[0]), file[1]);
    const Polyhedron box = LoadPolyhedron(dir.File(file[0]));
    ASSERT_EQ(box.num_vertices(), 8);
    for (const Vertex& v : box.vertices()) {
      for (int axis = 0; axis < 3; ++axis) {
        EXPECT_TRUE(v.p_P[axis] == lo[axis] || v.p_P[axis] == hi[axis]) << v.p_P.transpose();
      }
    }
  }
}

TEST(LoadPolyhedron, PolygonsAreTriangulatedWithoutSlivers) {
  // The Factory round hole holds eight decagons, whose fan triangulation (assimp's) made sliver
  // triangles lower than the import tolerance; the file itself has none. It imports by default
  // as a plate with a faceted (n = 144) through-hole: n + 6 faces, 3n + 12 edges, 2n + 8
  // vertices.
  const Polyhedron hole =
      LoadModel("third_party/isaacgymenvs-factory/factory_round_hole_8mm_subdiv_3x.obj");
  const int n = 144;
  EXPECT_EQ(hole.num_faces(), n + 6);
  EXPECT_EQ(hole.num_edges(), 3 * n + 12);
  EXPECT_EQ(hole.num_vertices(), 2 * n + 8);
  EXPECT_EQ(hole.genus(), 1);
}

TEST(LoadPolyhedron, DegenerateSliversRejectedOrDroppedOnRequest) {
  // The unit cube with an extra collinear triangle: rejected by default, and loaded as the cube
  // once the sliver is dropped.
  const std::string path = std::string(CFPLAN_DATA_DIR) + "/invalid/zero_area_face.obj";
  CFPLAN_EXPECT_THROWS_MESSAGE(LoadPolyhedron(path), path + ": zero-area triangle");
  ImportOptions options;
  options.drop_degenerate_triangles = true;
  const Polyhedron cube = LoadPolyhedron(path, options);
  EXPECT_EQ(cube.num_faces(), 6);
  EXPECT_NEAR(cube.volume(), 1.0, 1e-12);
}

TEST(LoadPolyhedron, ScaleConvertsUnits) {
  ImportOptions options;
  options.scale = 0.001;  // mm -> m
  const Polyhedron cube = LoadPolyhedron(testing::ModelPath("paper/cube.obj"), options);
  EXPECT_NEAR(cube.volume(), 8e-6, 1e-18);
  EXPECT_NEAR(cube.diagonal(), 0.02 * std::sqrt(3.0), 1e-15);
  options.scale = -1.0;
  CFPLAN_EXPECT_THROWS_MESSAGE(LoadPolyhedron(testing::ModelPath("paper/cube.obj"), options),
                               "scale");
}

TEST(LoadPolyhedron, FactoryHoleIsAPlateWithAThroughHole) {
  const Polyhedron hole =
      LoadModel("third_party/isaacgymenvs-factory/factory_rectangular_hole_8mm_subdiv_3x.obj");
  int faces_with_holes = 0;
  for (const Face& face : hole.faces()) {
    if (face.loops.size() == 2) {
      ++faces_with_holes;
      EXPECT_NEAR(std::abs(face.n_P.z()), 1.0, 1e-12);  // top and bottom
    }
  }
  EXPECT_EQ(faces_with_holes, 2);
  int concave = 0;
  for (const Edge& edge : hole.edges()) concave += edge.convex ? 0 : 1;
  EXPECT_EQ(concave, 4);  // the hole's four vertical corners (its rims are convex)
  // 25 x 25 x 8.992 mm plate minus the 8.144 x 7.134 mm hole (coordinates in metres).
  const Eigen::Vector3d size = hole.bounding_box().sizes();
  double hole_area = 0.0;
  for (const Face& face : hole.faces()) {
    if (face.loops.size() == 2 && face.n_P.z() > 0) hole_area = size.x() * size.y() - face.area;
  }
  EXPECT_NEAR(hole.volume(), (size.x() * size.y() - hole_area) * size.z(), 1e-15);
  EXPECT_NEAR(hole_area, 8.144e-3 * 7.134e-3, 2e-9);
}

// --- PolyhedronFromTriangles on synthetic soups.

using Triangles = std::vector<std::array<int, 3>>;

// Triangle soup of a polyhedron's face triangulations.
void ToSoup(const Polyhedron& P, std::vector<Eigen::Vector3d>* points, Triangles* triangles) {
  for (const Vertex& v : P.vertices()) points->push_back(v.p_P);
  for (const Face& f : P.faces()) {
    for (const auto& t : f.triangles) triangles->push_back({t[0], t[1], t[2]});
  }
}

TEST(PolyhedronFromTriangles, RoundTripsAPolyhedron) {
  const Polyhedron u = testing::MakePrism(
      {{0, 0}, {60, 0}, {60, 60}, {40, 60}, {40, 20}, {20, 20}, {20, 60}, {0, 60}}, 80);
  std::vector<Eigen::Vector3d> points;
  Triangles triangles;
  ToSoup(u, &points, &triangles);
  const Polyhedron back = PolyhedronFromTriangles(points, triangles, "u soup");
  EXPECT_EQ(back.num_vertices(), 16);
  EXPECT_EQ(back.num_edges(), 24);
  EXPECT_EQ(back.num_faces(), 10);
  EXPECT_NEAR(back.volume(), u.volume(), 1e-9);
}

TEST(PolyhedronFromTriangles, TJunctionsDoNotMatter) {
  // Unit cube; the top face is split at x = 0.5, and its right half is a fan around (0.5, 0.5, 1),
  // a T-junction on the left half's edge. The front and back faces do not use the points
  // (0.5, 0, 1) and (0.5, 1, 1) that the top's boundary runs through.
  const std::vector<Eigen::Vector3d> points = {{0, 0, 0},   {1, 0, 0},   {1, 1, 0},    {0, 1, 0},
                                               {0, 0, 1},   {1, 0, 1},   {1, 1, 1},    {0, 1, 1},
                                               {0.5, 0, 1}, {0.5, 1, 1}, {0.5, 0.5, 1}};
  const Triangles triangles = {
      {0, 3, 2},  {0, 2, 1},               // bottom
      {0, 1, 5},  {0, 5, 4},               // front y = 0
      {2, 3, 7},  {2, 7, 6},               // back y = 1
      {3, 0, 4},  {3, 4, 7},               // left x = 0
      {1, 2, 6},  {1, 6, 5},               // right x = 1
      {4, 8, 9},  {4, 9, 7},               // top, left half
      {8, 5, 10}, {5, 6, 10}, {6, 9, 10},  // top, right half fan
  };
  const Polyhedron cube = PolyhedronFromTriangles(points, triangles, "t-junction cube");
  EXPECT_EQ(cube.num_vertices(), 8);
  EXPECT_EQ(cube.num_edges(), 12);
  EXPECT_EQ(cube.num_faces(), 6);
  EXPECT_NEAR(cube.volume(), 1.0, 1e-14);
}

TEST(PolyhedronFromTriangles, NoisyCoordinatesBecomeExactlyPlanar) {
  // A 3 x 3-subdivided box with every coordinate perturbed by less than the import tolerance.
  const Eigen::Vector3d size(3, 2, 1);
  std::vector<Eigen::Vector3d> points;
  Triangles triangles;
  std::uint64_t state = 12345;
  auto noise = [&]() {  // Deterministic LCG in [-1, 1).
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(state >> 11) * 0x1.0p-52 - 1.0;
  };
  const double amplitude = 0.2 * kDefaultRelativeImportTolerance * size.norm();
  const int n = 3;
  for (int axis = 0; axis < 3; ++axis) {
    for (int side = 0; side < 2; ++side) {
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      const int base = static_cast<int>(points.size());
      for (int i = 0; i <= n; ++i) {
        for (int j = 0; j <= n; ++j) {
          Eigen::Vector3d p;
          p[axis] = side * size[axis];
          p[u] = size[u] * i / n;
          p[v] = size[v] * j / n;
          points.push_back(p + amplitude * Eigen::Vector3d(noise(), noise(), noise()));
        }
      }
      for (int i = 0; i < n; ++i) {
        for (int j = 0; j < n; ++j) {
          const int a = base + i * (n + 1) + j, b = a + (n + 1), c = b + 1, d = a + 1;
          // (u, v, axis) is right-handed: counter-clockwise in (u, v) faces +axis.
          if (side == 1) {
            triangles.push_back({a, b, c});
            triangles.push_back({a, c, d});
          } else {
            triangles.push_back({a, c, b});
            triangles.push_back({a, d, c});
          }
        }
      }
    }
  }
  const Polyhedron box = PolyhedronFromTriangles(points, triangles, "noisy box");
  EXPECT_EQ(box.num_vertices(), 8);
  EXPECT_EQ(box.num_edges(), 12);
  EXPECT_EQ(box.num_faces(), 6);
  EXPECT_NEAR(box.volume(), 6.0, 1e-3);
  for (const Vertex& vertex : box.vertices()) {
    for (FaceIndex f : vertex.faces) {
      EXPECT_NEAR(box.face(f).n_P.dot(vertex.p_P), box.face(f).offset, 1e-12 * box.diagonal());
    }
  }
}

TEST(PolyhedronFromTriangles, RandomSoupsThrowOrSucceedButNeverCrash) {
  // Random triangles over a few lattice points (many degenerate, open, non-manifold or
  // self-intersecting soups), plus damaged copies of a valid box: each call either returns a
  // valid polyhedron or throws InputError.
  RandomGenerator random(20260101);
  const Polyhedron box = testing::MakeBox(Eigen::Vector3d(1, 2, 3));
  std::vector<Eigen::Vector3d> box_points;
  Triangles box_triangles;
  ToSoup(box, &box_points, &box_triangles);
  int succeeded = 0, rejected = 0;
  for (int trial = 0; trial < 300; ++trial) {
    std::vector<Eigen::Vector3d> points;
    Triangles triangles;
    if (trial % 2 == 0) {
      const int n = 4 + static_cast<int>(random.UniformIndex(6));
      for (int i = 0; i < n; ++i) {
        points.emplace_back(static_cast<double>(random.UniformIndex(3)),
                            static_cast<double>(random.UniformIndex(3)),
                            static_cast<double>(random.UniformIndex(3)));
      }
      const int m = 1 + static_cast<int>(random.UniformIndex(12));
      for (int t = 0; t < m; ++t) {
        triangles.push_back({static_cast<int>(random.UniformIndex(n)),
                             static_cast<int>(random.UniformIndex(n)),
                             static_cast<int>(random.UniformIndex(n))});
      }
    } else {
      points = box_points;
      triangles = box_triangles;
      switch (random.UniformIndex(4)) {
        case 0:  // drop a triangle
          triangles.erase(triangles.begin() + random.UniformIndex(triangles.size()));
          break;
        case 1:  // flip a triangle
          std::swap(triangles[random.UniformIndex(triangles.size())][0],
                    triangles[random.UniformIndex(triangles.size())][1]);
          break;
        case 2:  // move a vertex
          points[random.UniformIndex(points.size())] +=
              Eigen::Vector3d(random.Uniform(-1, 1), random.Uniform(-1, 1), random.Uniform(-1, 1));
          break;
        default:  // duplicate a triangle
          triangles.push_back(triangles[random.UniformIndex(triangles.size())]);
      }
    }
    try {
      const Polyhedron p = PolyhedronFromTriangles(points, triangles, "random soup");
      EXPECT_GT(p.volume(), 0.0);
      ++succeeded;
    } catch (const InputError& e) {
      EXPECT_THAT(std::string(e.what()), ::testing::StartsWith("random soup: "));
      ++rejected;
    }
  }
  EXPECT_GT(rejected, 0);
  EXPECT_EQ(succeeded + rejected, 300);
}

// Volume of a closed, outward-oriented triangle soup (divergence theorem).
double SoupVolume(const TriangleSoup& soup) {
  double six_volume = 0.0;
  for (const auto& t : soup.triangles) {
    six_volume += soup.points[t[0]].dot(soup.points[t[1]].cross(soup.points[t[2]]));
  }
  return six_volume / 6.0;
}

TEST(PolyhedronFromTriangles, FineIcosphereKeepsEveryTriangleAFace) {
  // Neighbouring triangles of a 5,120-triangle sphere are coplanar to the import tolerance, but
  // groups of them cannot be flattened consistently: each triangle stays a face (this used to
  // fail as "face 0 is not planar" at 81,920 triangles, and took quadratic time).
  const TriangleSoup soup = GenerateIcosphere(16, 10.0);
  const Polyhedron sphere = PolyhedronFromTriangles(soup.points, soup.triangles, "icosphere");
  EXPECT_EQ(sphere.num_faces(), 20 * 16 * 16);
  EXPECT_EQ(sphere.num_edges(), 30 * 16 * 16);
  EXPECT_EQ(sphere.num_vertices(), 10 * 16 * 16 + 2);
  EXPECT_EQ(sphere.genus(), 0);
  EXPECT_NEAR(sphere.volume(), SoupVolume(soup), 1e-12 * SoupVolume(soup));
  for (const Edge& e : sphere.edges()) EXPECT_TRUE(e.convex);
  // Deterministic: the same soup gives the same polyhedron.
  const Polyhedron again = PolyhedronFromTriangles(soup.points, soup.triangles, "icosphere");
  for (int v = 0; v < sphere.num_vertices(); ++v) {
    ASSERT_EQ(sphere.vertex(VertexIndex(v)).p_P, again.vertex(VertexIndex(v)).p_P) << v;
  }
  for (int f = 0; f < sphere.num_faces(); ++f) {
    ASSERT_EQ(sphere.face(FaceIndex(f)).loops, again.face(FaceIndex(f)).loops) << f;
  }
}

TEST(PolyhedronFromTriangles, FineTorusImportsAsPlanarQuads) {
  // A 100 x 100 torus (genus 1): its quads are planar (the two triangles of each are coplanar to
  // rounding and never split), neighbouring quads are coplanar only to the import tolerance.
  const TriangleSoup soup = GenerateTorus(100, 100, 30.0, 10.0);
  const Polyhedron torus = PolyhedronFromTriangles(soup.points, soup.triangles, "torus");
  EXPECT_EQ(torus.num_faces(), 100 * 100);
  EXPECT_EQ(torus.num_edges(), 2 * 100 * 100);
  EXPECT_EQ(torus.num_vertices(), 100 * 100);
  EXPECT_EQ(torus.genus(), 1);
  EXPECT_NEAR(torus.volume(), SoupVolume(soup), 1e-12 * SoupVolume(soup));
  for (const Face& face : torus.faces()) ASSERT_EQ(face.loops[0].size(), 4u);
}

TEST(LoadPolyhedron, EveryFormatGivesTheSamePolyhedron) {
  const Polyhedron reference = LoadModel("paper/l_shape.obj");
  std::vector<Eigen::Vector3d> reference_points;
  for (const Vertex& v : reference.vertices()) reference_points.push_back(v.p_P);
  auto less = [](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    return std::lexicographical_compare(a.data(), a.data() + 3, b.data(), b.data() + 3);
  };
  std::sort(reference_points.begin(), reference_points.end(), less);
  for (const char* name :
       {"formats/l_shape.off", "formats/l_shape_ascii.ply", "formats/l_shape_binary.ply",
        "formats/l_shape_ascii.stl", "formats/l_shape_binary.stl"}) {
    SCOPED_TRACE(name);
    const Polyhedron p = LoadModel(name);
    EXPECT_EQ(p.num_vertices(), reference.num_vertices());
    EXPECT_EQ(p.num_edges(), reference.num_edges());
    EXPECT_EQ(p.num_faces(), reference.num_faces());
    EXPECT_NEAR(p.volume(), reference.volume(), 1e-9 * reference.volume());
    std::vector<Eigen::Vector3d> points;
    for (const Vertex& v : p.vertices()) points.push_back(v.p_P);
    std::sort(points.begin(), points.end(), less);
    for (std::size_t i = 0; i < points.size() && i < reference_points.size(); ++i) {
      EXPECT_TRUE(points[i].isApprox(reference_points[i], 1e-12)) << i;
    }
  }
}

}  // namespace
}  // namespace cfplan
