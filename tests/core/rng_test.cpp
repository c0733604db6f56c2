// The RNG must be xoshiro256** seeded by SplitMix64 (a reference stream), reproducible from
// its seed and uniform on [0, 1).
#include "gn/core/rng.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

namespace gn {
namespace {

TEST(Rng, SameSeedSameStreamDifferentSeedDifferentStream) {
  Rng a(42), b(42), c(43);
  bool differs = false;
  for (int k = 0; k < 100; ++k) {
    const auto va = a.next();
    EXPECT_EQ(va, b.next());
    differs = differs || (va != c.next());
  }
  EXPECT_TRUE(differs);
}

TEST(Rng, SeededStreamMatchesTheReferenceAlgorithms) {
  // Reference, not our code: Blackman & Vigna's xoshiro256starstar.c and Vigna's splitmix64.c
  // retyped in a separate ten-line C program, which reproduces both published test vectors
  // (xoshiro256** from the state {1, 2, 3, 4}: 11520, 0, 1509978240, 1215971899390074240, ...;
  // SplitMix64 from 1234567: 6457827717110365317, 3203168211198807973, ...). Seeding fills
  // s[0..3] with the first four SplitMix64 outputs of the seed; these are the first outputs of
  // xoshiro256** from that state for seed 1234567.
  Rng rng(1234567);
  for (const std::uint64_t expected :
       {3504822795582309479ULL, 1819558768956484042ULL, 1250851346055027673ULL,
        16940231675099994102ULL, 11585879347611423030ULL, 8134400763355999650ULL})
    EXPECT_EQ(rng.next(), expected);
  // uniform() keeps the top 53 bits: (3504822795582309479 >> 11) * 2^-53, exactly.
  EXPECT_EQ(Rng(1234567).uniform(), 0.1899968244573529);
}

TEST(Rng, UniformMomentsMatchTheUniformDistribution) {
  Rng rng(7);
  const int n = 200000;
  double sum = 0, sum2 = 0;
  for (int k = 0; k < n; ++k) {
    const double u = rng.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
    sum2 += u * u;
  }
  // Mean 1/2 and variance 1/12. Standard errors: of the mean sqrt(1/12/n) = 6.5e-4; of the
  // variance sqrt((mu4 - sigma^4) / n) = sqrt((1/80 - 1/144) / n) = 1.7e-4. Six of each.
  EXPECT_NEAR(sum / n, 0.5, 6 * 6.5e-4);
  EXPECT_NEAR(sum2 / n - (sum / n) * (sum / n), 1.0 / 12.0, 6 * 1.7e-4);
}

}  // namespace
}  // namespace gn
