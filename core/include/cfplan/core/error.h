#pragma once
/// @file
/// Error policy (CONTRIBUTING.md, Conventions: errors): caller errors throw `cfplan::InputError`
/// with a message that names the value, file or element; broken internal invariants abort through
/// `CFPLAN_DEMAND`.

#include <sstream>
#include <stdexcept>
#include <string>

namespace cfplan {

/// Thrown when input from the caller (a file, a pose, a CF text, an option) is unusable.
/// The message names what was wrong and where (file, line, key or element).
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

namespace internal {
/// Aborts with a message; used by CFPLAN_DEMAND.
[[noreturn]] void AbortWithMessage(const char* condition, const char* file, int line,
                                   const std::string& message);

/// Streams any number of values into one string.
template <typename... Args>
std::string StrCat(const Args&... args) {
  std::ostringstream out;
  (out << ... << args);
  return out.str();
}
}  // namespace internal

}  // namespace cfplan

/// Throws cfplan::InputError with the streamed message unless `condition` holds.
#define CFPLAN_THROW_UNLESS(condition, ...)                                \
  do {                                                                     \
    if (!(condition)) {                                                    \
      throw ::cfplan::InputError(::cfplan::internal::StrCat(__VA_ARGS__)); \
    }                                                                      \
  } while (false)

/// Aborts (in every build type) unless the internal invariant `condition` holds.
#define CFPLAN_DEMAND(condition, ...)                                                   \
  do {                                                                                  \
    if (!(condition)) {                                                                 \
      ::cfplan::internal::AbortWithMessage(#condition, __FILE__, __LINE__,              \
                                           ::cfplan::internal::StrCat("" __VA_ARGS__)); \
    }                                                                                   \
  } while (false)
