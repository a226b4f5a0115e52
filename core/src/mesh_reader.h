#pragma once
/// @file
/// Private part of mesh import: reading a mesh file into a polygon soup of doubles.
///
/// Text formats (OBJ, ASCII STL, OFF, ASCII PLY) are checked line by line by cfplan
/// (mesh_text_check.cc) before CGAL's polygon-soup readers (mesh_reader_cgal.cc) read them, so
/// that every malformed file gets a message naming its line, and CGAL only ever reads a file
/// whose structure, counts, numbers and indices are known to be good. Binary STL and binary PLY
/// are checked for truncation from their headers before reading, and for indices and finiteness
/// after it.

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

namespace cfplan {
namespace internal {

/// The mesh formats cfplan reads.
enum class MeshFormat { kObj, kStl, kOff, kPly };

/// Vertices and polygons (indices into `points`, at least three each) as read from a file.
struct PolygonSoup {
  /// Vertex positions, in file order, exactly as printed (text) or stored (binary).
  std::vector<Eigen::Vector3d> points;
  /// Polygons in file order, each a loop of indices into `points`.
  std::vector<std::vector<int>> polygons;
};

/// What cfplan's own check of a file found: the counts the reader must reproduce.
struct ExpectedCounts {
  /// Number of vertices the file defines.
  std::size_t points = 0;
  /// Number of polygons the file defines.
  std::size_t polygons = 0;
};

/// Reads the mesh file `path` into a polygon soup.
/// @param max_bytes files larger than this are refused before reading.
/// @throws InputError naming `path` (and the line or element) when the file is not a regular
///         file, is too large, empty, truncated, of an unknown format or malformed.
PolygonSoup ReadPolygonSoup(const std::string& path, std::uint64_t max_bytes);

/// The format of a file from its extension, confirmed (or, without a known extension, guessed)
/// from its first bytes. @throws InputError naming `path` when neither tells.
MeshFormat DetectMeshFormat(const std::string& path, std::string_view bytes);

/// cfplan's own line-by-line check of a text mesh (OBJ, ASCII STL, OFF); see mesh_text_check.cc.
/// @throws InputError "<path>: cannot read mesh: line N: ..." on the first problem.
ExpectedCounts CheckObjText(const std::string& path, std::string_view text);
ExpectedCounts CheckAsciiStlText(const std::string& path, std::string_view text);
ExpectedCounts CheckOffText(const std::string& path, std::string_view text);

/// True when `bytes` is a binary STL: its size is 84 + 50 n for the n stored at byte 80.
bool IsBinaryStl(std::string_view bytes);
/// Checks a binary STL's size against its triangle count. @throws InputError naming `path`.
ExpectedCounts CheckBinaryStl(const std::string& path, std::string_view bytes);

/// The parts of a PLY file CGAL needs, checked by cfplan (mesh_ply_check.cc).
struct PlyCheck {
  /// True for `format ascii 1.0`.
  bool ascii = false;
  /// The counts of the vertex and face elements.
  ExpectedCounts counts;
  /// For ASCII files, the header with every `float`/`float32` scalar property declared as
  /// `double`, followed by the body: text numbers are then read as printed, not as float32.
  std::string ascii_for_reader;
};
/// Checks a PLY header (terminated, known types, vertex x/y/z, face index list), the body's
/// size against the element counts, and for ASCII files every body line (numbers, list
/// lengths, index ranges). @throws InputError naming `path` and the line.
PlyCheck CheckPly(const std::string& path, std::string_view bytes);

/// Reads `bytes` of format `format` with CGAL's polygon-soup readers.
/// @returns false when CGAL's reader reports a failure.
bool ReadSoupWithCgal(MeshFormat format, const std::string& bytes, PolygonSoup* soup);

/// Parses a decimal number as printed (optional sign, digits with an optional point, optional
/// exponent), correctly rounded to double. @returns false when `token` is not such a number.
/// @param overflow set to true when it is one but lies beyond the range of double.
bool ParseDecimal(std::string_view token, double* value, bool* overflow);

/// Parses an optionally signed decimal integer that fits in a long long.
bool ParseInteger(std::string_view token, long long* value);

/// Splits a line into whitespace-separated tokens.
std::vector<std::string_view> SplitTokens(std::string_view line);

/// Calls `visit(line_number, line)` for each line of `text` (1-based; '\r' stripped); stops
/// early when `visit` returns false. @returns the number of the last line visited.
template <typename Visit>
std::size_t ForEachLine(std::string_view text, Visit&& visit) {
  std::size_t number = 0;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(start, end - start);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    ++number;
    if (!visit(number, line)) return number;
    start = end + 1;
  }
  return number;
}

}  // namespace internal
}  // namespace cfplan
