// cfplan's own line-by-line check of text meshes (OBJ, ASCII STL, OFF) before CGAL reads them:
// every structural problem, count, number and index is reported with its line, and CGAL never
// sees a file it could misread (CGAL's readers only say "failed", and allocate what a header
// claims).

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <optional>

#include "cfplan/core/error.h"
#include "mesh_reader.h"
#include "mesh_text_check_support.h"

namespace cfplan {
namespace internal {

bool ParseDecimal(std::string_view token, double* value, bool* overflow) {
  *overflow = false;
  std::size_t i = 0;
  bool negative = false;
  if (i < token.size() && (token[i] == '+' || token[i] == '-')) negative = token[i++] == '-';
  const std::size_t mantissa_start = i;
  int integer_digits = 0, fraction_digits = 0;
  int first_significant = std::numeric_limits<int>::max();  // Decimal position of first non-0.
  for (; i < token.size() && std::isdigit(static_cast<unsigned char>(token[i])); ++i) {
    if (token[i] != '0' && first_significant == std::numeric_limits<int>::max()) {
      first_significant = integer_digits;
    }
    ++integer_digits;
  }
  if (i < token.size() && token[i] == '.') {
    for (++i; i < token.size() && std::isdigit(static_cast<unsigned char>(token[i])); ++i) {
      if (token[i] != '0' && first_significant == std::numeric_limits<int>::max()) {
        first_significant = integer_digits + fraction_digits;
      }
      ++fraction_digits;
    }
  }
  if (integer_digits + fraction_digits == 0) return false;
  long long exponent = 0;
  if (i < token.size() && (token[i] == 'e' || token[i] == 'E')) {
    ++i;
    const std::size_t exponent_start = i;
    if (i < token.size() && (token[i] == '+' || token[i] == '-')) ++i;
    if (i == token.size() || !std::isdigit(static_cast<unsigned char>(token[i]))) return false;
    for (; i < token.size() && std::isdigit(static_cast<unsigned char>(token[i])); ++i) {
    }
    if (!ParseInteger(token.substr(exponent_start, i - exponent_start), &exponent)) {
      exponent = token[exponent_start] == '-' ? -100000 : 100000;  // Absurdly long exponent.
    }
  }
  if (i != token.size()) return false;
  const std::string_view mantissa = token.substr(mantissa_start);
  double parsed = 0.0;
  const auto [end, error] =
      std::from_chars(mantissa.data(), mantissa.data() + mantissa.size(), parsed);
  if (error == std::errc::result_out_of_range) {
    // Overflow when the first significant digit stands at 10^k with k > 0, else underflow
    // (which the stream readers round to zero, as does this).
    const long long magnitude = first_significant == std::numeric_limits<int>::max()
                                    ? 0
                                    : exponent + integer_digits - first_significant - 1;
    if (magnitude > 0) {
      *overflow = true;
      return true;
    }
    parsed = 0.0;
  } else if (error != std::errc() || end != mantissa.data() + mantissa.size()) {
    return false;
  }
  *value = negative ? -parsed : parsed;
  return true;
}

bool ParseInteger(std::string_view token, long long* value) {
  std::size_t start = 0;
  if (!token.empty() && token[0] == '+') start = 1;
  if (start == token.size()) return false;
  const auto [end, error] =
      std::from_chars(token.data() + start, token.data() + token.size(), *value);
  return error == std::errc() && end == token.data() + token.size();
}

std::vector<std::string_view> SplitTokens(std::string_view line) {
  std::vector<std::string_view> tokens;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && IsSpace(line[i])) ++i;
    const std::size_t start = i;
    while (i < line.size() && !IsSpace(line[i])) ++i;
    if (i > start) tokens.push_back(line.substr(start, i - start));
  }
  return tokens;
}

std::string Quoted(std::string_view token) {
  std::string shown;
  for (char c : token.substr(0, 40)) {
    shown +=
        (static_cast<unsigned char>(c) >= 0x20 && static_cast<unsigned char>(c) < 0x7f) ? c : '?';
  }
  if (token.size() > 40) shown += "...";
  return "'" + shown + "'";
}

double CoordinateOrThrow(const LineContext& at, std::string_view token, const char* what) {
  double value = 0.0;
  bool overflow = false;
  if (ParseDecimal(token, &value, &overflow)) {
    if (overflow) {
      at.Fail(what, " ", Quoted(token), " is too large for a double (beyond +-1.8e308)");
    }
    return value;
  }
  std::string lower(token);
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (!lower.empty() && (lower[0] == '+' || lower[0] == '-')) lower.erase(0, 1);
  if (lower == "nan" || lower == "inf" || lower == "infinity") {
    at.Fail("non-finite ", what, " ", Quoted(token));
  }
  at.Fail(what, " ", Quoted(token), " is not a number");
}

long long IntegerOrThrow(const LineContext& at, std::string_view token, const char* what) {
  long long value = 0;
  if (!ParseInteger(token, &value)) at.Fail(what, " ", Quoted(token), " is not an integer");
  return value;
}

// --- OBJ -----------------------------------------------------------------------------------------

namespace {

// Statements CGAL's OBJ reader accepts and ignores (its list, CGAL 5.5 IO/OBJ.h), plus the
// texture and normal vertices it skips.
bool IsIgnoredObjStatement(std::string_view keyword) {
  static const char* const kIgnored[] = {
      "vt",     "vn",     "vp",       "bevel",  "lod",        "ctech",     "c_interp", "usemap",
      "usemtl", "stech",  "d_interp", "mtllib", "shadow_obj", "trace_obj", "o",        "g",
      "s",      "cstype", "deg",      "step",   "bmat",       "con",       "curv",     "curv2",
      "surf",   "parm",   "trim",     "hole",   "scrv",       "sp",        "end",      "bsp",
      "bzp",    "cdc",    "cdp",      "res"};
  return std::find(std::begin(kIgnored), std::end(kIgnored), keyword) != std::end(kIgnored);
}

// Longest face corner ("v/vt/vn") CGAL's reader skips correctly (it ignores up to 256 chars).
constexpr std::size_t kMaxObjCornerLength = 200;

void CheckObjFace(const LineContext& at, const std::vector<std::string_view>& tokens,
                  long long defined_so_far, long long total, std::size_t face) {
  if (tokens.size() < 4) {
    at.Fail("face ", face, " has ", tokens.size() - 1,
            " corners; a surface polygon needs at least 3");
  }
  for (std::size_t k = 1; k < tokens.size(); ++k) {
    const std::string_view corner = tokens[k];
    if (corner.size() > kMaxObjCornerLength) {
      at.Fail("face corner ", Quoted(corner), " is too long");
    }
    const long long index = IntegerOrThrow(at, corner.substr(0, corner.find('/')), "vertex index");
    const long long resolved = index < 0 ? defined_so_far + index : index - 1;
    if (index == 0 || resolved < 0 || resolved >= total) {
      at.Fail("face ", face, " refers to vertex ", index, ", but there are ",
              index < 0 ? defined_so_far : total, " vertices", index < 0 ? " before it" : "",
              " (OBJ indices start at 1)");
    }
  }
}

}  // namespace

ExpectedCounts CheckObjText(const std::string& path, std::string_view text) {
  long long total = 0;
  ForEachLine(text, [&](std::size_t, std::string_view line) {
    const std::vector<std::string_view> tokens = SplitTokens(line);
    if (!tokens.empty() && tokens[0] == "v") ++total;
    return true;
  });
  ExpectedCounts counts;
  ForEachLine(text, [&](std::size_t number, std::string_view line) {
    const LineContext at{path, number};
    const std::vector<std::string_view> tokens = SplitTokens(line);
    if (tokens.empty() || tokens[0].front() == '#') return true;
    const std::string_view keyword = tokens[0];
    if (keyword == "v") {
      if (tokens.size() < 4) at.Fail("vertex with ", tokens.size() - 1, " coordinates, not 3");
      for (std::size_t k = 1; k < tokens.size(); ++k) {
        CoordinateOrThrow(at, tokens[k], k <= 3 ? "coordinate" : "vertex value");
      }
      ++counts.points;
    } else if (keyword == "f") {
      CheckObjFace(at, tokens, static_cast<long long>(counts.points), total, counts.polygons);
      ++counts.polygons;
    } else if (keyword == "l" || keyword == "p") {
      at.Fail(keyword == "l" ? "a polyline ('l')" : "a point element ('p')",
              ", not a surface polygon");
    } else if (!IsIgnoredObjStatement(keyword)) {
      at.Fail("unknown OBJ statement ", Quoted(keyword));
    }
    return true;
  });
  CFPLAN_THROW_UNLESS(counts.polygons > 0, path, ": cannot read mesh: the OBJ file has no faces");
  return counts;
}

// --- ASCII STL -----------------------------------------------------------------------------------

namespace {

// Tokens of a text with the line each stands on.
class TokenStream {
 public:
  explicit TokenStream(std::string_view text) {
    ForEachLine(text, [&](std::size_t number, std::string_view line) {
      for (std::string_view token : SplitTokens(line)) tokens_.push_back({token, number});
      return true;
    });
  }
  bool done() const { return next_ >= tokens_.size(); }
  std::size_t line() const {
    return done() ? (tokens_.empty() ? 1 : tokens_.back().line) : tokens_[next_].line;
  }
  std::string_view Next() { return done() ? std::string_view() : tokens_[next_++].token; }
  std::string_view Peek() const { return done() ? std::string_view() : tokens_[next_].token; }

 private:
  struct Token {
    std::string_view token;
    std::size_t line;
  };
  std::vector<Token> tokens_;
  std::size_t next_ = 0;
};

void Expect(const std::string& path, TokenStream* in, std::string_view word) {
  const std::size_t line = in->line();
  const std::string_view token = in->Next();
  if (token != word) {
    const std::string found = token.empty() ? std::string("the end of the file") : Quoted(token);
    LineContext{path, line}.Fail("expected '", word, "', found ", found);
  }
}

void CheckStlFacet(const std::string& path, TokenStream* in, std::size_t facet) {
  Expect(path, in, "normal");
  for (int k = 0; k < 3; ++k) {
    const LineContext at{path, in->line()};
    CoordinateOrThrow(at, in->Next(), "normal component");
  }
  Expect(path, in, "outer");
  Expect(path, in, "loop");
  int corners = 0;
  while (in->Peek() == "vertex") {
    in->Next();
    for (int k = 0; k < 3; ++k) {
      const LineContext at{path, in->line()};
      CoordinateOrThrow(at, in->Next(), "coordinate");
    }
    ++corners;
  }
  if (corners != 3) {
    LineContext{path, in->line()}.Fail("facet ", facet, " has ", corners,
                                       " vertices; STL facets are triangles");
  }
  Expect(path, in, "endloop");
  Expect(path, in, "endfacet");
}

}  // namespace

ExpectedCounts CheckAsciiStlText(const std::string& path, std::string_view text) {
  TokenStream in(text);
  Expect(path, &in, "solid");
  // The solid's name runs to the end of its line.
  const std::size_t name_line = in.line();
  while (!in.done() && in.line() == name_line) in.Next();
  ExpectedCounts counts;
  while (!in.done() && in.Peek() == "facet") {
    in.Next();
    CheckStlFacet(path, &in, counts.polygons);
    ++counts.polygons;
  }
  Expect(path, &in, "endsolid");
  const std::size_t end_line = in.line();
  while (!in.done() && in.line() == end_line) in.Next();
  if (!in.done()) {
    LineContext{path, in.line()}.Fail("unexpected ", Quoted(in.Peek()),
                                      " after 'endsolid' (cfplan reads one solid per STL file)");
  }
  CFPLAN_THROW_UNLESS(counts.polygons > 0, path, ": cannot read mesh: the STL solid has no facets");
  counts.points = 0;  // CGAL merges equal points: only the facet count is known.
  return counts;
}

// --- OFF -----------------------------------------------------------------------------------------

namespace {

// The OFF keyword's optional prefixes (CGAL's order ST, C, N): texture coordinates, a colour and
// a normal on every vertex line. Homogeneous (4OFF) and n-dimensional (nOFF) files are not
// polyhedra in 3-D.
struct OffVariant {
  bool texture = false;  // ST: 2 values
  bool colour = false;   // C: 1 (an index), 3 or 4 values
  bool normal = false;   // N: 3 values
  // The values a vertex line must have at least and at most: CGAL reads them by position
  // (a "STOFF" vertex without its texture coordinates made it read past its entries).
  std::size_t MinValues() const {
    return 3 + (normal ? 3 : 0) + (texture ? 2 : 0) + (colour ? 1 : 0);
  }
  // A plain OFF vertex may carry a colour of up to 4 values without the C prefix.
  std::size_t MaxValues() const {
    const bool plain = !texture && !colour && !normal;
    return 3 + (normal ? 3 : 0) + (texture ? 2 : 0) + (colour || plain ? 4 : 0);
  }
};

std::optional<OffVariant> ParseOffKeyword(std::string_view keyword) {
  if (keyword.size() < 3 || keyword.substr(keyword.size() - 3) != "OFF") return std::nullopt;
  std::string_view prefix = keyword.substr(0, keyword.size() - 3);
  OffVariant variant;
  const auto take = [&](std::string_view part, bool* flag) {
    if (prefix.substr(0, part.size()) != part) return;
    prefix.remove_prefix(part.size());
    *flag = true;
  };
  take("ST", &variant.texture);
  take("C", &variant.colour);
  take("N", &variant.normal);
  if (!prefix.empty()) return std::nullopt;
  return variant;
}

// Lines of an OFF file with comments removed, skipping blank ones.
class OffLines {
 public:
  explicit OffLines(std::string_view text) {
    ForEachLine(text, [&](std::size_t number, std::string_view line) {
      const std::size_t hash = line.find('#');
      if (hash != std::string_view::npos) line = line.substr(0, hash);
      std::vector<std::string_view> tokens = SplitTokens(line);
      if (!tokens.empty()) lines_.push_back({number, std::move(tokens)});
      return true;
    });
  }
  struct Line {
    std::size_t number;
    std::vector<std::string_view> tokens;
  };
  const std::vector<Line>& lines() const { return lines_; }

 private:
  std::vector<Line> lines_;
};

// Maximum colour values after a face's indices (r g b a).
constexpr std::size_t kMaxOffFaceColourValues = 4;

void CheckOffFace(const LineContext& at, const std::vector<std::string_view>& tokens,
                  long long vertices, long long face) {
  const long long corners = IntegerOrThrow(at, tokens[0], "face size");
  if (corners < 3) {
    at.Fail("face ", face, " has ", corners, " corners; a surface polygon needs at least 3");
  }
  if (static_cast<long long>(tokens.size()) - 1 < corners) {
    at.Fail("face ", face, " declares ", corners, " corners but lists ", tokens.size() - 1,
            " values");
  }
  for (long long k = 1; k <= corners; ++k) {
    long long index = 0;
    if (!ParseInteger(tokens[k], &index)) {
      at.Fail("face ", face, ": corner ", k - 1, " of ", corners, " is ", Quoted(tokens[k]),
              ", not a vertex index");
    }
    if (index < 0 || index >= vertices) {
      at.Fail("face ", face, " refers to vertex ", index, ", but there are ", vertices,
              " vertices (OFF indices start at 0)");
    }
  }
  const std::size_t extra = tokens.size() - 1 - static_cast<std::size_t>(corners);
  if (extra > kMaxOffFaceColourValues) {
    at.Fail("face ", face, " has ", extra, " values after its ", corners,
            " indices (at most a colour of 4 values may follow)");
  }
  for (std::size_t k = static_cast<std::size_t>(corners) + 1; k < tokens.size(); ++k) {
    CoordinateOrThrow(at, tokens[k], "face colour value");
  }
}

}  // namespace

ExpectedCounts CheckOffText(const std::string& path, std::string_view text) {
  const OffLines off(text);
  const auto& lines = off.lines();
  const std::optional<OffVariant> variant =
      lines.empty() ? std::nullopt : ParseOffKeyword(lines[0].tokens[0]);
  CFPLAN_THROW_UNLESS(variant.has_value(), path,
                      ": cannot read mesh: the file does not start with the OFF keyword");
  const LineContext header{path, lines[0].number};
  // Counts follow the keyword, on its line or the next ones.
  std::vector<std::string_view> count_tokens(lines[0].tokens.begin() + 1, lines[0].tokens.end());
  if (!count_tokens.empty() && count_tokens[0] == "BINARY") {
    header.Fail("binary OFF is not supported");
  }
  std::size_t next = 1;
  while (count_tokens.size() < 3 && next < lines.size()) {
    count_tokens.insert(count_tokens.end(), lines[next].tokens.begin(), lines[next].tokens.end());
    ++next;
  }
  const LineContext counts_line{path, next > 1 ? lines[next - 1].number : lines[0].number};
  if (count_tokens.size() != 3) {
    counts_line.Fail("expected the three counts 'vertices faces edges' after the OFF keyword");
  }
  const long long vertices = IntegerOrThrow(counts_line, count_tokens[0], "vertex count");
  const long long faces = IntegerOrThrow(counts_line, count_tokens[1], "face count");
  IntegerOrThrow(counts_line, count_tokens[2], "edge count");
  if (vertices < 0 || faces <= 0) {
    counts_line.Fail("the counts declare ", vertices, " vertices and ", faces, " faces");
  }
  // Lines are checked in order, so that the first problem is reported; a file ending early is
  // reported once the lines it has are checked.
  auto ends_early = [&](const char* what, long long found, long long declared) {
    LineContext{path, lines.back().number}.Fail(
        "the file ends after ", found, " of the ", declared, " ", what, " the counts on line ",
        counts_line.line, " declare (", vertices, " vertices, ", faces, " faces)");
  };
  for (long long v = 0; v < vertices; ++v) {
    if (next + static_cast<std::size_t>(v) >= lines.size()) ends_early("vertices", v, vertices);
    const auto& line = lines[next + v];
    const LineContext at{path, line.number};
    if (line.tokens.size() < variant->MinValues() || line.tokens.size() > variant->MaxValues()) {
      const std::size_t lo = variant->MinValues(), hi = variant->MaxValues();
      const bool plain = !variant->texture && !variant->colour && !variant->normal;
      at.Fail("vertex ", v, " has ", line.tokens.size(), " values where the keyword ",
              lines[0].tokens[0], " asks for ", lo, lo == hi ? "" : internal::StrCat(" to ", hi),
              " (x y z", variant->normal ? ", a normal" : "",
              variant->colour || plain ? ", a colour" : "",
              variant->texture ? ", texture coordinates" : "", ")");
    }
    for (std::size_t k = 0; k < line.tokens.size(); ++k) {
      CoordinateOrThrow(at, line.tokens[k], k < 3 ? "coordinate" : "vertex value");
    }
  }
  next += static_cast<std::size_t>(vertices);
  for (long long f = 0; f < faces; ++f) {
    if (next + static_cast<std::size_t>(f) >= lines.size()) ends_early("faces", f, faces);
    const auto& line = lines[next + f];
    CheckOffFace(LineContext{path, line.number}, line.tokens, vertices, f);
  }
  next += static_cast<std::size_t>(faces);
  if (next < lines.size()) {
    LineContext{path, lines[next].number}.Fail("unexpected data after the last of the ", faces,
                                               " faces the counts declare");
  }
  return {static_cast<std::size_t>(vertices), static_cast<std::size_t>(faces)};
}

}  // namespace internal
}  // namespace cfplan
