// Reading a mesh file into a polygon soup: refuses what is not a regular file or too large
// before reading, checks the bytes with cfplan's own checks, reads them with CGAL and checks
// that CGAL read what the checks counted, then validates indices and numbers once more (binary
// formats are only checkable after reading).

#include "mesh_reader.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <sstream>

#include "cfplan/core/error.h"
#include "cfplan/core/input_file.h"

namespace cfplan {
namespace internal {
namespace {

const char* FormatName(MeshFormat format) {
  switch (format) {
    case MeshFormat::kObj: return "OBJ";
    case MeshFormat::kStl: return "STL";
    case MeshFormat::kOff: return "OFF";
    case MeshFormat::kPly: return "PLY";
  }
  return "?";
}

std::string LowerExtension(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  const std::size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string extension = path.substr(dot + 1);
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension;
}

// The first whitespace-separated word of the bytes.
std::string_view FirstWord(std::string_view bytes) {
  const std::vector<std::string_view> tokens = SplitTokens(bytes.substr(0, 256));
  return tokens.empty() ? std::string_view() : tokens[0];
}

// Checks what CGAL read against the counts cfplan's check found, then every index and number.
void ValidateSoup(const std::string& path, MeshFormat format, const ExpectedCounts& expected,
                  const PolygonSoup& soup) {
  const bool count_points = expected.points > 0;
  CFPLAN_THROW_UNLESS((!count_points || soup.points.size() == expected.points) &&
                          soup.polygons.size() == expected.polygons,
                      path, ": cannot read mesh: the ", FormatName(format), " reader read ",
                      soup.points.size(), " vertices and ", soup.polygons.size(),
                      " polygons where the file has ", expected.points, " and ", expected.polygons);
  for (std::size_t v = 0; v < soup.points.size(); ++v) {
    const Eigen::Vector3d& p = soup.points[v];
    CFPLAN_THROW_UNLESS(p.allFinite(), path, ": cannot read mesh: vertex ", v,
                        " has a non-finite coordinate (", p.x(), ", ", p.y(), ", ", p.z(), ")");
  }
  const long long num_points = static_cast<long long>(soup.points.size());
  for (std::size_t f = 0; f < soup.polygons.size(); ++f) {
    const std::vector<int>& polygon = soup.polygons[f];
    CFPLAN_THROW_UNLESS(polygon.size() >= 3, path, ": cannot read mesh: face ", f, " has ",
                        polygon.size(), " corners; a surface polygon needs at least 3");
    for (int i : polygon) {
      CFPLAN_THROW_UNLESS(i >= 0 && i < num_points, path, ": cannot read mesh: face ", f,
                          " refers to vertex ", i, ", but there are ", num_points, " vertices");
    }
  }
}

}  // namespace

bool IsBinaryStl(std::string_view bytes) {
  if (bytes.size() < 84) return false;
  std::uint32_t count = 0;
  std::memcpy(&count, bytes.data() + 80, sizeof(count));  // Little-endian, as on x86 and ARM.
  return bytes.size() == 84 + 50 * static_cast<std::uint64_t>(count);
}

ExpectedCounts CheckBinaryStl(const std::string& path, std::string_view bytes) {
  CFPLAN_THROW_UNLESS(bytes.size() >= 84, path, ": cannot read mesh: a binary STL needs at least ",
                      "84 bytes (header and triangle count), the file has ", bytes.size());
  std::uint32_t count = 0;
  std::memcpy(&count, bytes.data() + 80, sizeof(count));
  const std::uint64_t needed = 84 + 50 * static_cast<std::uint64_t>(count);
  CFPLAN_THROW_UNLESS(bytes.size() == needed, path, ": cannot read mesh: binary STL ",
                      bytes.size() < needed ? "truncated" : "with trailing bytes", ": it declares ",
                      count, " triangles, which take ", needed, " bytes, but the file has ",
                      bytes.size());
  CFPLAN_THROW_UNLESS(count > 0, path, ": cannot read mesh: the binary STL has no triangles");
  // CGAL merges equal points through a std::map: a NaN would break its ordering, so every
  // coordinate is checked here first.
  for (std::uint32_t t = 0; t < count; ++t) {
    float corners[9];
    const std::size_t facet = 84 + 50 * static_cast<std::size_t>(t);
    std::memcpy(corners, bytes.data() + facet + 12, sizeof(corners));  // After the normal.
    for (int k = 0; k < 9; ++k) {
      CFPLAN_THROW_UNLESS(std::isfinite(corners[k]), path, ": cannot read mesh: triangle ", t,
                          " has a non-finite coordinate (", corners[k], ")");
    }
  }
  return {0, count};
}

MeshFormat DetectMeshFormat(const std::string& path, std::string_view bytes) {
  const std::string extension = LowerExtension(path);
  const std::string_view first = FirstWord(bytes);
  const bool looks_ply = bytes.substr(0, 3) == "ply";
  const bool looks_off = first.size() >= 3 && first.substr(first.size() - 3) == "OFF";
  if (extension == "obj") return MeshFormat::kObj;
  if (extension == "stl") return MeshFormat::kStl;
  if (extension == "off") return MeshFormat::kOff;
  if (extension == "ply") return MeshFormat::kPly;
  if (looks_ply) return MeshFormat::kPly;
  if (looks_off) return MeshFormat::kOff;
  if (first == "solid" || IsBinaryStl(bytes)) return MeshFormat::kStl;
  if (first == "v" || first == "#") return MeshFormat::kObj;
  throw InputError(StrCat(path, ": cannot read mesh: unknown format (extension '", extension,
                          "'); cfplan reads .obj, .stl, .off and .ply files"));
}

PolygonSoup ReadPolygonSoup(const std::string& path, std::uint64_t max_bytes) {
  std::string bytes = ReadInputFile(path, max_bytes, "mesh");
  CFPLAN_THROW_UNLESS(!bytes.empty(), path, ": cannot read mesh: the file is empty");
  const MeshFormat format = DetectMeshFormat(path, bytes);
  ExpectedCounts expected;
  switch (format) {
    case MeshFormat::kObj:
      expected = CheckObjText(path, bytes);
      // CGAL skips a face corner "v/vt/vn" up to the next space, not tab.
      std::replace(bytes.begin(), bytes.end(), '\t', ' ');
      break;
    case MeshFormat::kOff: expected = CheckOffText(path, bytes); break;
    case MeshFormat::kStl:
      expected = IsBinaryStl(bytes) || FirstWord(bytes) != "solid" ? CheckBinaryStl(path, bytes)
                                                                   : CheckAsciiStlText(path, bytes);
      break;
    case MeshFormat::kPly: {
      PlyCheck check = CheckPly(path, bytes);
      expected = check.counts;
      if (check.ascii) bytes = std::move(check.ascii_for_reader);
      break;
    }
  }
  PolygonSoup soup;
  CFPLAN_THROW_UNLESS(ReadSoupWithCgal(format, bytes, &soup), path, ": cannot read mesh: the ",
                      FormatName(format), " reader failed on a file cfplan's check accepted");
  ValidateSoup(path, format, expected, soup);
  return soup;
}

}  // namespace internal
}  // namespace cfplan
