#pragma once
/// @file
/// The one random generator type of cfplan (CONTRIBUTING.md, Conventions: random numbers). It is
/// always passed in explicitly; reals are built from raw engine bits so that results are identical
/// across standard libraries.

#include <cstdint>
#include <random>

namespace cfplan {

/// A seeded `std::mt19937_64` with library-independent helpers for reals and integers.
class RandomGenerator {
 public:
  using result_type = std::mt19937_64::result_type;
  /// @param seed any 64-bit seed; the same seed gives the same sequence everywhere.
  explicit RandomGenerator(std::uint64_t seed = 0) : engine_(seed) {}

  /// Raw 64 engine bits.
  result_type operator()() { return engine_(); }
  static constexpr result_type min() { return std::mt19937_64::min(); }
  static constexpr result_type max() { return std::mt19937_64::max(); }

  /// A real uniform in [0, 1), from the top 53 bits of one draw.
  double Uniform01() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  /// A real uniform in [lo, hi).
  double Uniform(double lo, double hi) { return lo + (hi - lo) * Uniform01(); }
  /// An integer uniform in [0, n), n > 0 (rejection sampling, unbiased).
  std::uint64_t UniformIndex(std::uint64_t n);
  /// A standard normal deviate (Box-Muller on Uniform01).
  double Normal();

  /// The underlying engine, for APIs that take a URBG.
  std::mt19937_64& engine() { return engine_; }

 private:
  std::mt19937_64 engine_;
};

/// SplitMix64 (Steele, Lea & Flood 2014): a fixed bijective mix of 64 bits, the same on every
/// platform. Seeds of independent streams derived from one seed, e.g.
/// `RandomGenerator(SplitMix64(seed ^ stream))`.
std::uint64_t SplitMix64(std::uint64_t x);

}  // namespace cfplan
