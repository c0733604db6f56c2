// A seeded, platform-independent random number generator (SplitMix64 seeding xoshiro256**).
#pragma once

#include <array>
#include <cstdint>

namespace gn {

/// Deterministic RNG: the same seed gives the same stream on every platform and compiler
/// (unlike std:: distributions, whose algorithms are implementation-defined).
class Rng {
 public:
  explicit Rng(std::uint64_t seed);

  /// Next raw 64-bit value.
  std::uint64_t next();
  /// Uniform in [0, 1) with 53 random bits.
  double uniform();
  /// Uniform in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }

 private:
  std::array<std::uint64_t, 4> s_{};
};

}  // namespace gn
