// LoadPolyhedron and PolyhedronFromTriangles on bad input: every malformed file is refused with
// an InputError naming the file and the problem (and the line for text formats), never a crash,
// a hang or a silently repaired mesh (issue 13).

#include <sys/stat.h>

#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "cfplan/core/mesh_import.h"
#include "cfplan/core/random.h"
#include "test_utilities/cli_runner.h"
#include "test_utilities/expect.h"
#include "test_utilities/model_fixtures.h"

namespace cfplan {
namespace {

std::string InvalidPath(const std::string& name) {
  return std::string(CFPLAN_DATA_DIR) + "/invalid/" + name;
}

TEST(LoadPolyhedron, BadMeshesGetClearErrors) {
  const std::pair<const char*, const char*> cases[] = {
      {"open_box.obj", "not closed"},
      {"non_manifold_two_cubes.obj", "not manifold"},
      {"self_intersecting.obj", "self-intersecting"},
      {"zero_area_face.obj", "zero-area"},
      {"three_vertices.obj", "fewer than 4 vertices"},
      {"nan_coordinate.obj", "line 8: non-finite coordinate 'nan'"},
      {"inside_out.obj", "oriented inward"},
      {"garbage.obj", "cannot read mesh: line 1: unknown OBJ statement 'this'"},
      {"garbage.stl", "cannot read mesh: binary STL truncated"},
      {"empty.obj", "the file is empty"},
      // Issue 13, rows 1-5: each used to crash, hang, abort or pass silently.
      {"ply_index_out_of_range_ascii.ply",
       "line 25: face 2 refers to vertex 100000000, but there are 12 vertices"},
      {"ply_index_out_of_range_binary.ply",
       "face 3 refers to vertex 100000000, but there are 12 vertices"},
      {"off_garbled_face_line.off",
       "line 16: face 0: corner 5 of 6 is '(mm),', not a vertex index"},
      {"off_counts_exceed_data.off",
       "line 3: the file ends after 1 of the 8 vertices the counts on line 2 declare"},
      {"ply_header_only.ply", "the PLY header has no 'end_header' line"},
      // Found by the mesh_off fuzz target (CGAL's OFF scanner read past the vertex's values).
      {"off_stoff_vertex_without_texture.off",
       "line 5: vertex 0 has 3 values where the keyword STOFF asks for 5 (x y z, texture "
       "coordinates)"},
      {"off_index_out_of_range.off",
       "line 10: face 2 refers to vertex 77, but there are 4 vertices"},
      {"obj_overflowing_coordinate.obj", "line 5: coordinate '1e400' is too large for a double"},
      {"obj_huge_coordinate.obj",
       "fewer than 4 vertices (2 distinct after welding at 5e+34 = 5e-05 x the bounding-box "
       "diagonal 1e+39)"},
  };
  for (const auto& [file, problem] : cases) {
    SCOPED_TRACE(file);
    const std::string path = InvalidPath(file);
    CFPLAN_EXPECT_THROWS_MESSAGE(LoadPolyhedron(path), path + ": ");
    CFPLAN_EXPECT_THROWS_MESSAGE(LoadPolyhedron(path), problem);
  }
}

// Writes `contents` to the file `name` in `dir`; returns its path.
std::string WriteFile(const testing::TemporaryDirectory& dir, const std::string& name,
                      const std::string& contents) {
  testing::WriteTextFile(dir.File(name), contents);
  return dir.File(name);
}

TEST(LoadPolyhedron, MalformedTextNamesTheLine) {
  const std::string tetra_v = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n";
  const std::string tetra_f = "f 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";
  const std::string ply_header =
      "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
      "property float z\nelement face 4\nproperty list uchar int vertex_indices\nend_header\n";
  const std::string ply_vertices = "0 0 0\n1 0 0\n0 1 0\n0 0 1\n";
  const std::pair<std::string, std::string> cases[][2] = {
      {{"polyline.obj", tetra_v + "l 1 2\n" + tetra_f}, {"", "line 5: a polyline ('l')"}},
      {{"short_face.obj", tetra_v + "f 1 2\n"}, {"", "line 5: face 0 has 2 corners"}},
      {{"zero_index.obj", tetra_v + "f 0 1 2\n"}, {"", "line 5: face 0 refers to vertex 0"}},
      {{"word.obj", "v 0 0 zero\n" + tetra_f}, {"", "line 1: coordinate 'zero' is not a number"}},
      {{"short_vertex.off", "OFF\n4 4 0\n0 0\n1 0 0\n0 1 0\n0 0 1\n"},
       {"",
        "line 3: vertex 0 has 2 values where the keyword OFF asks for 3 to 7 (x y z, a colour)"}},
      {{"trailing.off", "OFF\n4 1 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 1 2\n3 0 1 3\n"},
       {"", "line 8: unexpected data after the last of the 1 faces"}},
      {{"not_off.off", "OFX\n4 4 0\n"}, {"", "does not start with the OFF keyword"}},
      {{"short_list.ply", ply_header + ply_vertices + "3 0 2\n3 0 1 3\n3 0 3 2\n3 1 2 3\n"},
       {"", "line 14: face 0 declares 3 values in 'vertex_indices' but lists 2"}},
      {{"few_faces.ply", ply_header + ply_vertices + "3 0 2 1\n"},
       {"", "the file ends after 1 of the 4 'face' elements"}},
      {{"nan.ply", ply_header + "0 0 nan\n" + ply_vertices.substr(6)},
       {"", "line 10: non-finite coordinate 'nan'"}},
      {{"int_x.ply",
        "ply\nformat ascii 1.0\nelement vertex 4\nproperty int x\n"
        "property float y\nproperty float z\nelement face 4\n"
        "property list uchar int vertex_indices\nend_header\n"},
       {"", "line 3: vertex property 'x' must be a float or double scalar"}},
      {{"truncated.stl", "solid t\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n"},
       {"", "line 4: facet 0 has 1 vertices; STL facets are triangles"}},
      {{"quad.stl",
        "solid q\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\n"
        "vertex 1 1 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid q\n"},
       {"", "line 8: facet 0 has 4 vertices; STL facets are triangles"}},
  };
  const testing::TemporaryDirectory dir;
  for (const auto& c : cases) {
    SCOPED_TRACE(c[0].first);
    const std::string path = WriteFile(dir, c[0].first, c[0].second);
    CFPLAN_EXPECT_THROWS_MESSAGE(LoadPolyhedron(path), path + ": cannot read mesh: ");
    CFPLAN_EXPECT_THROWS_MESSAGE(LoadPolyhedron(path), c[1].second);
  }
}

TEST(LoadPolyhedron, TruncatedBinaryFilesAreRefusedBeforeReading) {
  // A binary STL claiming 2^31 triangles in 84 + 50 bytes, and a binary PLY claiming a billion
  // vertices: refused from the sizes, without allocating for the claim.
  const testing::TemporaryDirectory dir;
  std::string stl(84 + 50, '\0');
  stl[83] = '\x80';
  const std::string stl_path = WriteFile(dir, "claims.stl", stl);
  CFPLAN_EXPECT_THROWS_MESSAGE(LoadPolyhedron(stl_path),
                               "binary STL truncated: it declares 2147483648 triangles");
  const std::string ply_path =
      WriteFile(dir, "claims.ply",
                "ply\nformat binary_little_endian 1.0\nelement vertex 1000000000\n"
                "property float x\nproperty float y\nproperty float z\nelement face 1\n"
                "property list uchar int vertex_indices\nend_header\n" +
                    std::string(64, '\0'));
  CFPLAN_EXPECT_THROWS_MESSAGE(LoadPolyhedron(ply_path),
                               "truncated: the header declares 1000000000 'vertex' elements");
  // A face list claiming 4 billion indices (CGAL would resize the list to that first).
  std::string list_ply =
      "ply\nformat binary_little_endian 1.0\nelement vertex 4\nproperty float x\n"
      "property float y\nproperty float z\nelement face 1\n"
      "property list uint int vertex_indices\nend_header\n" +
      std::string(48, '\0') + std::string("\xff\xff\xff\xff", 4) + std::string(12, '\0');
  CFPLAN_EXPECT_THROWS_MESSAGE(LoadPolyhedron(WriteFile(dir, "list.ply", list_ply)),
                               "face 0 declares 4294967295 values, more than the file holds");
  // A binary STL triangle with a NaN corner (CGAL merges points through an ordered map).
  std::string nan_stl(84 + 50, '\0');
  nan_stl[80] = 1;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::memcpy(&nan_stl[84 + 12 + 4], &nan, sizeof(nan));
  CFPLAN_EXPECT_THROWS_MESSAGE(LoadPolyhedron(WriteFile(dir, "nan.stl", nan_stl)),
                               "triangle 0 has a non-finite coordinate (nan)");
}

TEST(LoadPolyhedron, RefusesWhatIsNotARegularFileOrTooLarge) {
  CFPLAN_EXPECT_THROWS_MESSAGE(LoadPolyhedron(InvalidPath("")), "it is a directory");
  CFPLAN_EXPECT_THROWS_MESSAGE(LoadPolyhedron("/dev/zero"),
                               "cannot read mesh '/dev/zero': it is a character device, not a "
                               "regular file");
  const testing::TemporaryDirectory dir;
  const std::string fifo = dir.File("fifo.obj");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  // Would block forever if opened for reading.
  CFPLAN_EXPECT_THROWS_MESSAGE(LoadPolyhedron(fifo),
                               "cannot read mesh '" + fifo + "': it is a FIFO, not a regular file");
  ImportOptions options;
  options.max_file_bytes = 100;
  const std::string cube = testing::ModelPath("paper/cube.obj");
  CFPLAN_EXPECT_THROWS_MESSAGE(LoadPolyhedron(cube, options), "more than the limit of 100 bytes");
  options.max_file_bytes = 1000;
  EXPECT_EQ(LoadPolyhedron(cube, options).num_faces(), 6);
}

TEST(PolyhedronFromTriangles, RejectsBadIndicesAndNonFinite) {
  const std::vector<Eigen::Vector3d> points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  CFPLAN_EXPECT_THROWS_MESSAGE(PolyhedronFromTriangles(points, {{0, 1, 7}}, "soup"),
                               "soup: triangle 0 refers to vertex 7");
  std::vector<Eigen::Vector3d> bad = points;
  bad[2].x() = std::numeric_limits<double>::infinity();
  CFPLAN_EXPECT_THROWS_MESSAGE(
      PolyhedronFromTriangles(bad, {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}}, "inf soup"),
      "inf soup: non-finite coordinate in vertex 2");
  const Polyhedron tetra =
      PolyhedronFromTriangles(points, {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}}, "tetra");
  EXPECT_EQ(tetra.num_faces(), 4);
  EXPECT_NEAR(tetra.volume(), 1.0 / 6.0, 1e-15);
}

TEST(LoadPolyhedron, DamagedFilesThrowOrLoadButNeverCrash) {
  // Each format file damaged 150 ways (bytes replaced by digits, signs, spaces, newlines or
  // random bytes; a cut; a line repeated): every load returns a polyhedron or throws an
  // InputError naming the file. Under the sanitizers this also checks memory safety.
  const testing::TemporaryDirectory dir;
  RandomGenerator random(20261215);
  const char kReplacements[] = "0123456789-+. \n\t#e";
  int loaded = 0, rejected = 0;
  for (const char* name :
       {"formats/l_shape.off", "formats/l_shape_ascii.ply", "formats/l_shape_binary.ply",
        "formats/l_shape_ascii.stl", "formats/l_shape_binary.stl", "paper/l_shape.obj"}) {
    std::ifstream in(testing::ModelPath(name), std::ios::binary);
    std::ostringstream buffer;
    buffer << in.rdbuf();
    const std::string original = buffer.str();
    const std::string extension = std::string(name).substr(std::string(name).rfind('.'));
    for (int trial = 0; trial < 150; ++trial) {
      std::string damaged = original;
      const std::size_t at = random.UniformIndex(damaged.size());
      switch (random.UniformIndex(4)) {
        case 0: damaged[at] = kReplacements[random.UniformIndex(sizeof(kReplacements) - 1)]; break;
        case 1: damaged[at] = static_cast<char>(random.UniformIndex(256)); break;
        case 2: damaged.resize(at); break;
        default: {
          const std::size_t start = damaged.rfind('\n', at);
          const std::size_t end = damaged.find('\n', at);
          const std::size_t from = start == std::string::npos ? 0 : start + 1;
          damaged.insert(from, damaged.substr(from, end == std::string::npos ? std::string::npos
                                                                             : end + 1 - from));
        }
      }
      const std::string path = dir.File("damaged" + extension);
      testing::WriteTextFile(path, damaged);
      try {
        EXPECT_GT(LoadPolyhedron(path).volume(), 0.0);
        ++loaded;
      } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()).rfind(path + ": ", 0), 0u) << e.what();
        ++rejected;
      }
    }
  }
  EXPECT_GT(rejected, 0);
  EXPECT_EQ(loaded + rejected, 6 * 150);
}

TEST(LoadPolyhedron, UnreadableFileNamesPath) {
  CFPLAN_EXPECT_THROWS_MESSAGE(LoadPolyhedron("/nonexistent/dir/missing.obj"),
                               "/nonexistent/dir/missing.obj");
}

}  // namespace
}  // namespace cfplan
