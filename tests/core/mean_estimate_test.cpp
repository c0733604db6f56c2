// The integrated autocorrelation time and the CIs of a mean, on AR(1) series whose tau_int is
// known exactly: x_t = rho x_{t-1} + sqrt(1 - rho^2) e_t with unit normal e_t has unit variance,
// autocorrelation rho^t and tau_int = 1/2 + sum_{t>=1} rho^t = (1 + rho) / (2 (1 - rho)).
#include "gn/core/mean_estimate.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <vector>

#include "gn/core/rng.hpp"

namespace gn::stats {
namespace {

double exact_tau(double rho) { return (1.0 + rho) / (2.0 * (1.0 - rho)); }

/// Unit normal values by Box-Muller from the project's platform-independent RNG.
class Normal {
 public:
  explicit Normal(std::uint64_t seed) : rng_(seed) {}
  double next() {
    const double u = 1.0 - rng_.uniform();  // (0, 1]
    const double v = rng_.uniform();
    return std::sqrt(-2.0 * std::log(u)) * std::cos(6.283185307179586 * v);
  }

 private:
  Rng rng_;
};

std::vector<double> ar1(double rho, std::size_t n, Normal& normal) {
  std::vector<double> x(n);
  double v = normal.next();  // stationary start: unit variance
  const double s = std::sqrt(1.0 - rho * rho);
  for (std::size_t t = 0; t < n; ++t) {
    x[t] = v;
    v = rho * v + s * normal.next();
  }
  return x;
}

/// The Madras-Sokal standard error of tau's estimate with window M over n values:
/// var(tau_hat) ~ 2 (2M + 1) / n tau^2.
double tau_standard_error(double tau, std::size_t window, std::size_t n) {
  return tau * std::sqrt(2.0 * (2.0 * static_cast<double>(window) + 1.0) / static_cast<double>(n));
}

class LongSeries : public ::testing::TestWithParam<double> {};

// One long series per rho: the estimate within 4 of its standard errors of the exact tau, plus
// the window's truncation bias, sum_{t>M} rho^t = rho^(M+1) / (1 - rho) (under 1% of tau at
// c = 5). 4 standard errors: a correct estimator fails with probability about 6e-5.
TEST_P(LongSeries, RecoversTheExactTau) {
  const double rho = GetParam();
  Normal normal(1000 + static_cast<std::uint64_t>(rho * 100));
  const std::size_t n = 200000;
  const auto x = ar1(rho, n, normal);
  const IntegratedTime t = estimate_tau(x);
  ASSERT_TRUE(t.window_found);
  const double tau = exact_tau(rho);
  const double bias = std::pow(rho, static_cast<double>(t.window) + 1.0) / (1.0 - rho);
  EXPECT_NEAR(t.tau, tau, 4.0 * tau_standard_error(tau, t.window, n) + bias)
      << "rho = " << rho << ", window " << t.window;
  // The window is Sokal's: the first M with M >= 5 tau(M).
  EXPECT_GE(static_cast<double>(t.window), kWindowFactor * t.tau - 1e-12);
  EXPECT_LT(static_cast<double>(t.window) - 1.0, kWindowFactor * t.tau + 5.0);
}

// The correlation-aware CI of a long series against the exact one, 1.96 sqrt(2 tau / n) for unit
// variance: dropping the factor 2 (the paper's CI times sqrt(tau)) is off by sqrt(2), far outside
// the estimate's error (half of tau's relative error, as ci goes as sqrt(tau), plus the
// variance's, sqrt(2 / n_eff)).
TEST_P(LongSeries, CorrelationAwareCiMatchesTheExactOne) {
  const double rho = GetParam();
  Normal normal(2000 + static_cast<std::uint64_t>(rho * 100));
  const std::size_t n = 200000;
  const auto x = ar1(rho, n, normal);
  const MeanEstimate e = estimate_mean(x);
  ASSERT_TRUE(e.ci && e.ci_paper && e.n_eff && e.reliable);
  const double tau = exact_tau(rho);
  const double exact_ci = 1.96 * std::sqrt(2.0 * tau / static_cast<double>(n));
  const double rel = 4.0 * (0.5 * tau_standard_error(tau, e.window, n) / tau +
                            std::sqrt(2.0 / (static_cast<double>(n) / (2.0 * tau))));
  EXPECT_NEAR(*e.ci / exact_ci, 1.0, rel) << "rho = " << rho;
  EXPECT_NEAR(*e.ci / *e.ci_paper, std::sqrt(2.0 * *e.tau), 1e-12);
  EXPECT_NEAR(*e.n_eff, static_cast<double>(n) / (2.0 * *e.tau), 1e-9);
}

INSTANTIATE_TEST_SUITE_P(Ar1, LongSeries, ::testing::Values(0.0, 0.5, 0.9));

// Short series, as a state of 500 kept taps: over 400 independent series the mean estimate
// of tau is within 4 standard errors of the mean (the per-series error / sqrt(400)) of the exact
// value, plus the estimator's known downward bias at short n: the sample mean subtracted from
// n values of a series with tau lowers every sample autocovariance by about 2 tau / n of the
// variance, i.e. tau(M) by about (2M + 1) tau / n (Priestley, Spectral Analysis, sec. 5.3), and
// the floor at 1/2, which raises the mean by E[(tau_hat - tau)+] = sd / sqrt(2 pi) where tau is
// 1/2 (rho = 0) and negligibly elsewhere.
TEST(ShortSeries, MeanOfManyEstimatesIsTheExactTau) {
  for (const double rho : {0.0, 0.5, 0.9}) {
    Normal normal(3000 + static_cast<std::uint64_t>(rho * 100));
    const std::size_t n = 500, series = 400;
    const double tau = exact_tau(rho);
    double sum = 0.0, window = 0.0;
    for (std::size_t s = 0; s < series; ++s) {
      const IntegratedTime t = estimate_tau(ar1(rho, n, normal));
      sum += t.tau;
      window += static_cast<double>(t.window);
    }
    const double mean = sum / static_cast<double>(series);
    const double m = window / static_cast<double>(series);
    const double sd = tau_standard_error(tau, static_cast<std::size_t>(m), n);
    const double se = sd / std::sqrt(static_cast<double>(series));
    const double floor_bias = rho == 0.0 ? sd / std::sqrt(2.0 * M_PI) : 0.0;
    const double bias = (2.0 * m + 1.0) * tau / static_cast<double>(n) + floor_bias;
    EXPECT_NEAR(mean, tau, 4.0 * se + bias) << "rho = " << rho << ", mean window " << m;
  }
}

// What the correlation-aware CI is for: over 400 short AR(1) series with rho = 0.5 (tau = 1.5),
// the 95% CI holds the true mean 0 about 95% of the time (binomial sd of the coverage 1.1%; the
// interval [0.89, 0.99] also allows for the few-percent undercoverage of an estimated tau),
// while the paper's CI, too narrow by sqrt(2 tau) = 1.73, holds it only about
// P(|z| < 1.96 / 1.73) = 74% of the time.
TEST(ShortSeries, CorrelationAwareCiCoversTheTrueMeanThePapersDoesNot) {
  Normal normal(4000);
  const std::size_t n = 500, series = 400;
  int covered = 0, covered_paper = 0;
  for (std::size_t s = 0; s < series; ++s) {
    const MeanEstimate e = estimate_mean(ar1(0.5, n, normal));
    covered += std::abs(e.mean) <= *e.ci;
    covered_paper += std::abs(e.mean) <= *e.ci_paper;
  }
  const double coverage = covered / static_cast<double>(series);
  const double coverage_paper = covered_paper / static_cast<double>(series);
  EXPECT_GT(coverage, 0.89);
  EXPECT_LT(coverage, 0.99);
  EXPECT_NEAR(coverage_paper, 0.74, 0.07);  // 4 binomial sd of 400 draws at p = 0.74: 0.088
}

// White noise: tau = 1/2, so n_eff = n (within the estimator's error) and both CIs agree.
TEST(WhiteNoise, EffectiveNumberIsTheNumberOfValues) {
  Normal normal(5000);
  const std::size_t n = 20000;
  std::vector<double> x(n);
  for (double& v : x) v = normal.next();
  const MeanEstimate e = estimate_mean(x);
  ASSERT_TRUE(e.n_eff && e.ci && e.ci_paper);
  EXPECT_LE(*e.n_eff, static_cast<double>(n));  // tau is floored at 1/2
  EXPECT_GT(*e.n_eff, static_cast<double>(n) * (1.0 - 4.0 * std::sqrt(2.0 * 7.0 / n)));
  EXPECT_LE(*e.ci / *e.ci_paper - 1.0, 2.0 * std::sqrt(2.0 * 7.0 / n));
  EXPECT_TRUE(e.reliable);
}

// n = 1 has no spread: no variance and no CI at all (never 0), and it is not reliable.
TEST(Edges, OneValueHasNoCi) {
  const std::vector<double> one = {0.83};
  const MeanEstimate e = estimate_mean(one);
  EXPECT_EQ(e.n, 1u);
  EXPECT_DOUBLE_EQ(e.mean, 0.83);
  EXPECT_FALSE(e.variance || e.ci_paper || e.ci || e.tau || e.n_eff);
  EXPECT_FALSE(e.reliable);
}

// A value the protocol sets (the requested phi of a compressed state, equal in every packing to
// rounding) is shown without a CI, not as 0.82 +- 1e-16.
TEST(Edges, ConstantSeriesHasNoCi) {
  const std::vector<double> x = {0.82, 0.82 + 1e-16, 0.82 - 1e-16, 0.82, 0.82 + 2e-16};
  const MeanEstimate e = estimate_mean(x);
  EXPECT_TRUE(e.constant);
  EXPECT_FALSE(e.ci_paper || e.ci || e.tau);
  EXPECT_NEAR(e.mean, 0.82, 1e-15);
  const std::vector<double> zeros(30, 0.0);  // e.g. no 8-gons in any packing
  EXPECT_TRUE(estimate_mean(zeros).constant);
  EXPECT_FALSE(estimate_mean(zeros).ci);
}

// 30 values (the quick preset's kept taps) cannot establish tau to +-50%: the CI exists but is
// marked unreliable, whatever the series.
TEST(Edges, ShortSeriesIsUnreliable) {
  Normal normal(6000);
  std::vector<double> x(30);
  for (double& v : x) v = normal.next();
  const MeanEstimate e = estimate_mean(x);
  ASSERT_TRUE(e.ci);
  EXPECT_FALSE(e.reliable);
}

// Independent values (one packing per seed): tau is 1/2 by construction, not estimated, so both
// CIs are the same and the CI counts as reliable even for a handful of seeds.
TEST(Independent, BothCisAgree) {
  const std::vector<double> x = {3.1, 2.7, 3.4, 2.9, 3.3};
  const MeanEstimate e = estimate_mean_of_independent(x);
  ASSERT_TRUE(e.ci && e.ci_paper);
  EXPECT_DOUBLE_EQ(*e.ci, *e.ci_paper);
  EXPECT_DOUBLE_EQ(*e.n_eff, 5.0);
  EXPECT_TRUE(e.reliable);
  // var = 0.082 (by hand: deviations 0.02, -0.38, 0.32, -0.18, 0.22 about 3.08; squares 0.328 / 4)
  EXPECT_NEAR(*e.ci_paper, 1.96 * std::sqrt(0.082 / 5.0), 1e-12);
}

// A part of a series (a half, for the stationarity check) takes the whole series' tau: its CI
// is its own paper CI times sqrt(2 tau of the whole).
TEST(Parts, AHalfUsesTheWholeSeriesTau) {
  Normal normal(7000);
  const auto x = ar1(0.5, 4000, normal);
  const MeanEstimate whole = estimate_mean(x);
  const std::span<const double> half(x.data(), 2000);
  const MeanEstimate h = estimate_mean(half, whole);
  ASSERT_TRUE(h.ci && h.ci_paper && whole.tau);
  EXPECT_DOUBLE_EQ(*h.tau, *whole.tau);
  EXPECT_NEAR(*h.ci, *h.ci_paper * std::sqrt(2.0 * *whole.tau), 1e-15);
  EXPECT_EQ(h.reliable, whole.reliable);
}

}  // namespace
}  // namespace gn::stats
