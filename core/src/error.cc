#include "cfplan/core/error.h"

#include <cstdio>
#include <cstdlib>

#include "cfplan/core/atomic_file.h"

namespace cfplan::internal {

void AbortWithMessage(const char* condition, const char* file, int line,
                      const std::string& message) {
  std::fprintf(stderr, "cfplan: internal error: %s:%d: failed invariant '%s'%s%s\n", file, line,
               condition, message.empty() ? "" : ": ", message.c_str());
  std::fflush(stderr);
  RemoveOutputTemporaries();  // no half-written output after a failed invariant
  std::abort();
}

}  // namespace cfplan::internal
