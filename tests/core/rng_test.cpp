// The RNG must be reproducible from its seed and uniform on [0, 1).
#include "gn/core/rng.hpp"

#include <gtest/gtest.h>

#include <cmath>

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
  // Mean 1/2 and variance 1/12; the standard error of the mean is sqrt(1/12/n) = 6.5e-4,
  // so 5e-3 is more than seven standard errors.
  EXPECT_NEAR(sum / n, 0.5, 5e-3);
  EXPECT_NEAR(sum2 / n - (sum / n) * (sum / n), 1.0 / 12.0, 5e-3);
}

}  // namespace
}  // namespace gn
