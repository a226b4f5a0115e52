// cfplan's own check of PLY files before CGAL reads them: a header that ends (assimp hung on a
// header-only file), only the property types and layouts CGAL's reader handles (others make it
// misread or dereference a null property), element counts and list lengths the body can hold (so
// nothing is allocated for a lying header: CGAL resizes a list to its length before reading it),
// face indices in range, and for ASCII files every body line with its line number.

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <limits>

#include "cfplan/core/error.h"
#include "mesh_reader.h"
#include "mesh_text_check_support.h"

namespace cfplan {
namespace internal {
namespace {

struct PlyType {
  const char* name;
  const char* alias;
  std::size_t size;  // Bytes in binary files.
  bool is_float;
  bool is_signed;
};

constexpr PlyType kPlyTypes[] = {
    {"char", "int8", 1, false, true},    {"uchar", "uint8", 1, false, false},
    {"short", "int16", 2, false, true},  {"ushort", "uint16", 2, false, false},
    {"int", "int32", 4, false, true},    {"uint", "uint32", 4, false, false},
    {"float", "float32", 4, true, true}, {"double", "float64", 8, true, true}};

const PlyType* FindPlyType(std::string_view name) {
  for (const PlyType& type : kPlyTypes) {
    if (name == type.name || name == type.alias) return &type;
  }
  return nullptr;
}

struct PlyProperty {
  std::string name;
  const PlyType* type = nullptr;        // Scalar type, or the list's item type.
  const PlyType* count_type = nullptr;  // Non-null for lists.
};

struct PlyElement {
  std::string name;
  long long count = 0;
  std::size_t line = 0;
  std::vector<PlyProperty> properties;
  bool is_vertex() const { return name == "vertex" || name == "vertices"; }
  bool is_face() const { return name == "face" || name == "faces"; }
};

struct PlyHeader {
  bool ascii = false;
  bool big_endian = false;
  std::vector<PlyElement> elements;
  std::size_t body_offset = 0;  // Byte offset of the body.
  std::size_t body_line = 0;    // Line number of the body's first line (ASCII).
  std::string rewritten;        // The header with float coordinates declared double.
};

const PlyType& TypeOrThrow(const LineContext& at, std::string_view name) {
  const PlyType* type = FindPlyType(name);
  if (type == nullptr) at.Fail("unknown PLY property type ", Quoted(name));
  return *type;
}

void ParseProperty(const LineContext& at, const std::vector<std::string_view>& tokens,
                   PlyHeader* header, std::string* rewritten_line) {
  if (header->elements.empty()) at.Fail("a property before any element");
  PlyProperty property;
  if (tokens.size() == 5 && tokens[1] == "list") {
    property.count_type = &TypeOrThrow(at, tokens[2]);
    property.type = &TypeOrThrow(at, tokens[3]);
    property.name = std::string(tokens[4]);
    if (property.count_type->is_float) at.Fail("a list count of floating-point type");
  } else if (tokens.size() == 3) {
    property.type = &TypeOrThrow(at, tokens[1]);
    property.name = std::string(tokens[2]);
    if (property.type->is_float && property.type->size == 4 && header->ascii) {
      // Text numbers are read as printed: a float32 type must not round them.
      *rewritten_line = "property double " + property.name;
    }
  } else {
    at.Fail(
        "expected 'property <type> <name>' or 'property list <count type> <item type> "
        "<name>'");
  }
  header->elements.back().properties.push_back(std::move(property));
}

// Parses the header up to end_header. @throws naming the line when it is malformed or missing.
PlyHeader ParseHeader(const std::string& path, std::string_view bytes) {
  PlyHeader header;
  bool ended = false;
  std::size_t offset = 0;
  const std::size_t last = ForEachLine(bytes, [&](std::size_t number, std::string_view line) {
    offset = static_cast<std::size_t>(line.data() - bytes.data()) + line.size();
    if (offset < bytes.size() && bytes[offset] == '\r') ++offset;
    if (offset < bytes.size()) ++offset;  // '\n'
    const LineContext at{path, number};
    const std::vector<std::string_view> tokens = SplitTokens(line);
    std::string rewritten(line);
    if (number == 1) {
      if (tokens.size() != 1 || tokens[0] != "ply") at.Fail("the file does not start with 'ply'");
    } else if (number == 2) {
      if (tokens.size() != 3 || tokens[0] != "format" || tokens[2] != "1.0") {
        at.Fail("expected 'format ascii|binary_little_endian|binary_big_endian 1.0'");
      }
      if (tokens[1] != "ascii" && tokens[1] != "binary_little_endian" &&
          tokens[1] != "binary_big_endian") {
        at.Fail("unknown PLY format ", Quoted(tokens[1]));
      }
      header.ascii = tokens[1] == "ascii";
      header.big_endian = tokens[1] == "binary_big_endian";
    } else if (tokens.empty()) {
      at.Fail("an empty line in the PLY header");
    } else if (tokens[0] == "comment" || tokens[0] == "obj_info") {
    } else if (tokens[0] == "element") {
      long long count = 0;
      if (tokens.size() != 3 || !ParseInteger(tokens[2], &count) || count < 0) {
        at.Fail("expected 'element <name> <count>'");
      }
      header.elements.push_back({std::string(tokens[1]), count, number, {}});
    } else if (tokens[0] == "property") {
      ParseProperty(at, tokens, &header, &rewritten);
    } else if (tokens[0] == "end_header") {
      ended = true;
    } else {
      at.Fail("unknown PLY header keyword ", Quoted(tokens[0]));
    }
    header.rewritten += rewritten + "\n";
    header.body_line = number + 1;
    return !ended;
  });
  CFPLAN_THROW_UNLESS(ended, path, ": cannot read mesh: the PLY header has no 'end_header' line (",
                      last, " lines read)");
  header.body_offset = offset;
  return header;
}

// The vertex and face elements, checked for what CGAL's reader needs.
void CheckElements(const std::string& path, const PlyHeader& header, const PlyElement** vertex,
                   const PlyElement** face) {
  *vertex = nullptr;
  *face = nullptr;
  for (const PlyElement& element : header.elements) {
    const LineContext at{path, element.line};
    if (element.name == "halfedge") at.Fail("the PLY element 'halfedge' is not supported");
    if (!element.is_vertex() && !element.is_face()) continue;
    const PlyElement** slot = element.is_vertex() ? vertex : face;
    if (*slot != nullptr) at.Fail("a second '", element.name, "' element");
    *slot = &element;
  }
  CFPLAN_THROW_UNLESS(*vertex != nullptr && *face != nullptr, path,
                      ": cannot read mesh: the PLY header declares no ",
                      *vertex == nullptr ? "vertex" : "face", " element");
  for (const char* axis : {"x", "y", "z"}) {
    const auto& properties = (*vertex)->properties;
    const auto found = std::find_if(properties.begin(), properties.end(),
                                    [&](const PlyProperty& p) { return p.name == axis; });
    const LineContext at{path, (*vertex)->line};
    if (found == properties.end()) at.Fail("the vertex element has no property '", axis, "'");
    if (found->count_type != nullptr || !found->type->is_float) {
      at.Fail("vertex property '", axis, "' must be a float or double scalar");
    }
  }
  const auto& properties = (*face)->properties;
  const auto indices = std::find_if(properties.begin(), properties.end(), [](const PlyProperty& p) {
    return p.name == "vertex_indices" || p.name == "vertex_index";
  });
  const LineContext at{path, (*face)->line};
  if (indices == properties.end() || indices->count_type == nullptr) {
    at.Fail("the face element has no list property 'vertex_indices'");
  }
  if (indices->type->is_float || indices->type->size != 4) {
    at.Fail("face indices must be of type int or uint (int32 or uint32)");
  }
}

// Fewest bytes (binary) one instance of `element` takes; faces have at least 3 indices.
std::size_t MinimumBytes(const PlyElement& element) {
  std::size_t bytes = 0;
  for (const PlyProperty& p : element.properties) {
    bytes += p.count_type == nullptr
                 ? p.type->size
                 : p.count_type->size + (element.is_face() ? 3 : 0) * p.type->size;
  }
  return bytes;
}

void CheckScalar(const LineContext& at, const PlyProperty& property, std::string_view token,
                 bool is_coordinate) {
  if (property.type->is_float) {
    CoordinateOrThrow(at, token, is_coordinate ? "coordinate" : "value");
    return;
  }
  const long long value = IntegerOrThrow(at, token, property.name.c_str());
  const int bits = static_cast<int>(8 * property.type->size);
  const long long low = property.type->is_signed ? -(1ll << (bits - 1)) : 0;
  const long long high = property.type->is_signed ? (1ll << (bits - 1)) - 1 : (1ll << bits) - 1;
  if (value < low || value > high) {
    at.Fail(property.name, " ", value, " does not fit its type ", property.type->name);
  }
}

// One ASCII body line holding one instance of `element`.
void CheckAsciiInstance(const LineContext& at, const PlyElement& element, long long instance,
                        const std::vector<std::string_view>& tokens, long long vertices) {
  std::size_t next = 0;
  for (const PlyProperty& property : element.properties) {
    if (next >= tokens.size()) {
      at.Fail(element.name, " ", instance, " ends before its property '", property.name, "'");
    }
    if (property.count_type == nullptr) {
      const bool coordinate = element.is_vertex() && property.name.size() == 1 &&
                              std::string_view("xyz").find(property.name[0]) != std::string::npos;
      CheckScalar(at, property, tokens[next++], coordinate);
      continue;
    }
    const long long count = IntegerOrThrow(at, tokens[next++], "list length");
    const bool indices =
        element.is_face() && (property.name == "vertex_indices" || property.name == "vertex_index");
    if (count < (indices ? 3 : 0)) {
      at.Fail(element.name, " ", instance, " has ", count,
              " corners; a surface polygon needs at "
              "least 3");
    }
    if (static_cast<long long>(tokens.size() - next) < count) {
      at.Fail(element.name, " ", instance, " declares ", count, " values in '", property.name,
              "' but lists ", tokens.size() - next);
    }
    for (long long k = 0; k < count; ++k) {
      const std::string_view token = tokens[next++];
      if (!indices) {
        CheckScalar(at, property, token, false);
        continue;
      }
      const long long index = IntegerOrThrow(at, token, "vertex index");
      if (index < 0 || index >= vertices) {
        at.Fail("face ", instance, " refers to vertex ", index, ", but there are ", vertices,
                " vertices (PLY indices start at 0)");
      }
    }
  }
  if (next != tokens.size()) {
    at.Fail(element.name, " ", instance, " has ", tokens.size() - next,
            " values more than its properties");
  }
}

void CheckAsciiBody(const std::string& path, const PlyHeader& header, std::string_view body,
                    long long vertices) {
  std::size_t element = 0;
  long long instance = 0;
  auto skip_finished = [&] {
    while (element < header.elements.size() && instance >= header.elements[element].count) {
      ++element;
      instance = 0;
    }
  };
  skip_finished();
  std::size_t last_line = header.body_line - 1;
  ForEachLine(body, [&](std::size_t number, std::string_view line) {
    const LineContext at{path, header.body_line + number - 1};
    last_line = at.line;
    const std::vector<std::string_view> tokens = SplitTokens(line);
    if (tokens.empty()) return true;
    if (element >= header.elements.size()) at.Fail("unexpected data after the last element");
    CheckAsciiInstance(at, header.elements[element], instance, tokens, vertices);
    ++instance;
    skip_finished();
    return true;
  });
  if (element < header.elements.size()) {
    const PlyElement& missing = header.elements[element];
    LineContext{path, last_line}.Fail("the file ends after ", instance, " of the ", missing.count,
                                      " '", missing.name, "' elements the header declares (line ",
                                      missing.line, ")");
  }
}

// Reads an integer of `type` from a binary body at `at` (byte order of the file).
long long ReadBinaryInteger(const PlyType& type, const char* at, bool big_endian) {
  unsigned char raw[8];
  std::memcpy(raw, at, type.size);
  if (big_endian) std::reverse(raw, raw + type.size);
  std::uint64_t bits = 0;
  for (std::size_t k = 0; k < type.size; ++k) {
    bits |= static_cast<std::uint64_t>(raw[k]) << (8 * k);
  }
  if (type.is_signed && type.size < 8 && (bits >> (8 * type.size - 1)) != 0) {
    bits |= ~std::uint64_t{0} << (8 * type.size);  // Sign extension.
  }
  return static_cast<long long>(bits);
}

// Walks a binary body: every list length must fit in what is left (CGAL resizes a list to its
// length before reading it), face lists need 3 indices within range.
void CheckBinaryBody(const std::string& path, const PlyHeader& header, std::string_view body,
                     bool big_endian, long long vertices) {
  std::size_t at = 0;
  auto need = [&](std::size_t bytes, const PlyElement& element, long long instance) {
    CFPLAN_THROW_UNLESS(bytes <= body.size() - at, path,
                        ": cannot read mesh: truncated: ", element.name, " ", instance,
                        " runs past the end of the file");
  };
  for (const PlyElement& element : header.elements) {
    for (long long instance = 0; instance < element.count; ++instance) {
      for (const PlyProperty& property : element.properties) {
        if (property.count_type == nullptr) {
          need(property.type->size, element, instance);
          at += property.type->size;
          continue;
        }
        need(property.count_type->size, element, instance);
        const long long count =
            ReadBinaryInteger(*property.count_type, body.data() + at, big_endian);
        at += property.count_type->size;
        const bool indices = element.is_face() &&
                             (property.name == "vertex_indices" || property.name == "vertex_index");
        CFPLAN_THROW_UNLESS(count >= (indices ? 3 : 0), path, ": cannot read mesh: ", element.name,
                            " ", instance, " has ", count, " ",
                            indices ? "corners; a surface polygon needs at least 3" : "values");
        const std::size_t room = (body.size() - at) / property.type->size;
        CFPLAN_THROW_UNLESS(static_cast<std::size_t>(count) <= room, path,
                            ": cannot read mesh: truncated: ", element.name, " ", instance,
                            " declares ", count, " values, more than the file holds");
        for (long long k = 0; indices && k < count; ++k) {
          const long long index = ReadBinaryInteger(
              *property.type, body.data() + at + k * property.type->size, big_endian);
          CFPLAN_THROW_UNLESS(index >= 0 && index < vertices, path, ": cannot read mesh: face ",
                              instance, " refers to vertex ", index, ", but there are ", vertices,
                              " vertices");
        }
        at += static_cast<std::size_t>(count) * property.type->size;
      }
    }
  }
}

}  // namespace

PlyCheck CheckPly(const std::string& path, std::string_view bytes) {
  const PlyHeader header = ParseHeader(path, bytes);
  const PlyElement* vertex = nullptr;
  const PlyElement* face = nullptr;
  CheckElements(path, header, &vertex, &face);
  const std::string_view body = bytes.substr(header.body_offset);
  PlyCheck check;
  check.ascii = header.ascii;
  check.counts = {static_cast<std::size_t>(vertex->count), static_cast<std::size_t>(face->count)};
  CFPLAN_THROW_UNLESS(face->count > 0, path, ": cannot read mesh: the PLY file has no faces");
  if (header.ascii) {
    CheckAsciiBody(path, header, body, vertex->count);
    check.ascii_for_reader = header.rewritten + std::string(body);
    return check;
  }
  std::size_t needed = 0;
  for (const PlyElement& element : header.elements) {
    const std::size_t each = MinimumBytes(element);
    const std::size_t limit =
        each == 0 ? std::numeric_limits<std::size_t>::max() : body.size() / each;
    CFPLAN_THROW_UNLESS(static_cast<std::size_t>(element.count) <= limit &&
                            needed + element.count * each <= body.size(),
                        path, ": cannot read mesh: truncated: the header declares ", element.count,
                        " '", element.name, "' elements (line ", element.line,
                        "), which need at least ", element.count * each,
                        " bytes, but the body has ", body.size() - std::min(needed, body.size()),
                        " bytes left");
    needed += element.count * each;
  }
  CheckBinaryBody(path, header, body, header.big_endian, vertex->count);
  return check;
}

}  // namespace internal
}  // namespace cfplan
