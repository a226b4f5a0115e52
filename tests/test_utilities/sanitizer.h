#pragma once
/// @file
/// Whether the tests run in the ASan+UBSan build (about 10x slower; shadow memory makes
/// `ulimit -v` meaningless). Long sweeps run a subset there; the Release build runs them whole.

namespace cfplan::testing {

/// True in a sanitizer build.
constexpr bool SanitizerBuild() {
#if defined(__SANITIZE_ADDRESS__)
  return true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
  return true;
#else
  return false;
#endif
#else
  return false;
#endif
}

/// `count` in the Release build, `sanitized` (a subset) in the sanitizer build.
constexpr int SweepCount(int count, int sanitized) { return SanitizerBuild() ? sanitized : count; }

}  // namespace cfplan::testing
