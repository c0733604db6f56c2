// The random initial column: monosized and polydisperse.
#include "gn/dem/deposit.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "gn/core/error.hpp"

namespace gn::dem {
namespace {

void expect_no_overlap_inside_box(const Particles& p, double width) {
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_GE(p.x[i], p.r[i]);
    EXPECT_LE(p.x[i], width - p.r[i]);
    EXPECT_GE(p.y[i], p.r[i]);
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      const double dx = p.x[i] - p.x[j], dy = p.y[i] - p.y[j];
      EXPECT_GE(std::hypot(dx, dy), p.r[i] + p.r[j]) << i << " " << j;
    }
  }
}

TEST(Deposit, MonosizedGrainsHaveTheRadiusAndUnitMassAndDoNotOverlap) {
  DepositParams q;
  q.n = 300;
  const Particles p = random_column(q);
  ASSERT_EQ(p.size(), 300U);
  for (std::size_t k = 0; k < p.size(); ++k) {
    EXPECT_EQ(p.r[k], 0.5);
    EXPECT_DOUBLE_EQ(1.0 / p.inv_mass[k], 1.0);  // m = 1 for d = 1 (the unit of mass)
  }
  expect_no_overlap_inside_box(p, q.width);
}

TEST(Deposit, PolydisperseRadiiAreUniformInTheBandWithMassProportionalToArea) {
  DepositParams q;
  q.n = 2000;
  q.polydispersity = 0.1;
  const Particles p = random_column(q);
  ASSERT_EQ(p.size(), 2000U);
  double sum = 0.0, sum2 = 0.0;
  for (std::size_t k = 0; k < p.size(); ++k) {
    EXPECT_GE(p.r[k], 0.45);
    EXPECT_LE(p.r[k], 0.55);
    // Same density as the unit grain: m = (2 r)^2.
    EXPECT_NEAR(1.0 / p.inv_mass[k], 4.0 * p.r[k] * p.r[k], 1e-12);
    sum += p.r[k];
    sum2 += p.r[k] * p.r[k];
  }
  const double n = static_cast<double>(p.size());
  const double mean = sum / n, var = sum2 / n - mean * mean;
  // Uniform on [0.45, 0.55]: mean 0.5, sd 0.1 / sqrt(12) = 0.02887. The mean of 2000 draws
  // has sd 0.02887 / sqrt(2000) = 6.5e-4, so 0.002 is 3 sd. The sample sd of n draws has a
  // relative sd of sqrt((kurtosis - 1) / (4 n)) = sqrt(0.8 / 8000) = 1% (uniform: kurtosis
  // 1.8), so 3% is 3 sd. (A radius is drawn once per grain, before its placement attempts,
  // so placement does not bias the sizes.)
  EXPECT_NEAR(mean, 0.5, 0.002);
  EXPECT_NEAR(std::sqrt(var), 0.1 / std::sqrt(12.0), 0.03 * 0.1 / std::sqrt(12.0));
  expect_no_overlap_inside_box(p, q.width);
}

TEST(Deposit, RejectsBadPolydispersityAndBoxesNarrowerThanTheLargestGrain) {
  DepositParams q;
  q.polydispersity = -0.1;
  EXPECT_THROW(random_column(q), UsageError);
  q.polydispersity = 0.5;
  EXPECT_THROW(random_column(q), UsageError);
  q.polydispersity = 0.2;
  q.width = 1.1;  // wider than the mean grain (1.0), narrower than the largest (1.2)
  EXPECT_THROW(random_column(q), UsageError);
}

}  // namespace
}  // namespace gn::dem
