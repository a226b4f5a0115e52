#pragma once
/// @file
/// Private helpers of the mesh file checks (mesh_text_check.cc, mesh_ply_check.cc): messages
/// that name the file and line, and number tokens checked as coordinates or indices.

#include <cstddef>
#include <string>
#include <string_view>

#include "cfplan/core/error.h"

namespace cfplan {
namespace internal {

/// True for the whitespace that separates tokens in text meshes.
inline bool IsSpace(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f';
}

/// A line of a file, for error messages.
struct LineContext {
  const std::string& path;
  std::size_t line;

  /// Throws InputError "<path>: cannot read mesh: line <line>: <message>".
  template <typename... Args>
  [[noreturn]] void Fail(const Args&... args) const {
    throw InputError(StrCat(path, ": cannot read mesh: line ", line, ": ", args...));
  }
};

/// `token` in quotes for a message: at most 40 characters, unprintable ones shown as '?'.
std::string Quoted(std::string_view token);

/// The value of a decimal number token (as printed, correctly rounded).
/// @param what names the number in the message ("coordinate").
/// @throws InputError at `at` when the token is not a number, is non-finite (nan, inf) or
///         overflows a double.
double CoordinateOrThrow(const LineContext& at, std::string_view token, const char* what);

/// The value of an integer token. @throws InputError at `at` when it is not an integer.
long long IntegerOrThrow(const LineContext& at, std::string_view token, const char* what);

}  // namespace internal
}  // namespace cfplan
