// A libFuzzer executable for one of cfplan's fuzz targets (fuzz_inputs.h), chosen at compile time
// by CFPLAN_FUZZ_TARGET (its name). Built with -DCFPLAN_FUZZ=ON (clang); run by scripts/fuzz.sh.

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fuzz_inputs.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const cfplan::fuzz::Target* const target = cfplan::fuzz::FindTarget(CFPLAN_FUZZ_TARGET);
  if (target == nullptr) __builtin_trap();
  target->run(std::string_view(reinterpret_cast<const char*>(data), size));
  return 0;
}
