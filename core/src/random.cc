#include "cfplan/core/random.h"

#include <cmath>

#include "cfplan/core/constants.h"
#include "cfplan/core/error.h"

namespace cfplan {

std::uint64_t RandomGenerator::UniformIndex(std::uint64_t n) {
  CFPLAN_DEMAND(n > 0, "UniformIndex needs n > 0");
  // Lemire-free plain rejection: accept draws below the largest multiple of n.
  const std::uint64_t limit =
      std::numeric_limits<std::uint64_t>::max() - std::numeric_limits<std::uint64_t>::max() % n;
  std::uint64_t x;
  do {
    x = engine_();
  } while (x >= limit);
  return x % n;
}

double RandomGenerator::Normal() {
  // Box-Muller; 1 - Uniform01() is in (0, 1], so the log is finite.
  const double u1 = 1.0 - Uniform01();
  const double u2 = Uniform01();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * kPi * u2);
}

std::uint64_t SplitMix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

}  // namespace cfplan
