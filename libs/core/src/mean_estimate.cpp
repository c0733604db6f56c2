// Sokal's windowed estimator of the integrated autocorrelation time, and the two CIs of a mean.
#include "gn/core/mean_estimate.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace gn::stats {
namespace {

/// z of a two-sided 95% normal interval, the paper's 1.96.
constexpr double kZ95 = 1.96;

double mean_of(std::span<const double> x) {
  double sum = 0.0;
  for (const double v : x) sum += v;
  return sum / static_cast<double>(x.size());
}

/// Sum of squared deviations from `mean` (two passes: the mean first, then the deviations).
double squared_deviations(std::span<const double> x, double mean) {
  double sum = 0.0;
  for (const double v : x) sum += (v - mean) * (v - mean);
  return sum;
}

/// The spread is at the level of rounding: a value the protocol sets, not a measured one.
bool is_constant(double variance, double mean) {
  const double scale = 1e-12 * std::abs(mean);
  return variance <= scale * scale;
}

MeanEstimate moments(std::span<const double> x) {
  MeanEstimate e;
  e.n = x.size();
  if (e.n == 0) return e;
  e.mean = mean_of(x);
  if (e.n < 2) return e;
  const double var = squared_deviations(x, e.mean) / static_cast<double>(e.n - 1);
  e.variance = var;
  e.constant = is_constant(var, e.mean);
  if (!e.constant) e.ci_paper = kZ95 * std::sqrt(var / static_cast<double>(e.n));
  return e;
}

void apply_tau(MeanEstimate& e, double tau) {
  if (!e.ci_paper) return;
  const double n = static_cast<double>(e.n);
  e.tau = tau;
  e.n_eff = n / (2.0 * tau);
  e.ci = kZ95 * std::sqrt(2.0 * tau * *e.variance / n);
}

}  // namespace

IntegratedTime estimate_tau(std::span<const double> x) {
  IntegratedTime out;
  const std::size_t n = x.size();
  if (n < 2) return out;
  const double mean = mean_of(x);
  std::vector<double> d(n);
  for (std::size_t i = 0; i < n; ++i) d[i] = x[i] - mean;
  const double c0 = squared_deviations(x, mean) / static_cast<double>(n);
  if (is_constant(c0, mean)) return out;

  // tau(M) for M = 1, 2, ... up to n/2: past that too few pairs enter each rho(t), and the sum
  // of all sample autocovariances with the mean subtracted is exactly 0, so tau(M) falls back to
  // 1/2 - 1/2 = 0 as M approaches n.
  double tau = 0.5;
  double largest = tau;
  std::size_t at_largest = 0;
  for (std::size_t m = 1; m <= n / 2; ++m) {
    double cm = 0.0;
    for (std::size_t i = 0; i + m < n; ++i) cm += d[i] * d[i + m];
    tau += cm / static_cast<double>(n) / c0;
    if (tau > largest) {
      largest = tau;
      at_largest = m;
    }
    if (static_cast<double>(m) >= kWindowFactor * tau) {
      out.tau = std::max(tau, 0.5);
      out.window = m;
      out.window_found = true;
      return out;
    }
  }
  out.tau = std::max(largest, 0.5);
  out.window = at_largest;
  return out;
}

MeanEstimate estimate_mean(std::span<const double> x) {
  MeanEstimate e = moments(x);
  if (!e.ci_paper) return e;
  const IntegratedTime t = estimate_tau(x);
  apply_tau(e, t.tau);
  e.window = t.window;
  e.reliable = t.window_found && *e.n_eff >= kMinReliableNEff;
  return e;
}

MeanEstimate estimate_mean_of_independent(std::span<const double> x) {
  MeanEstimate e = moments(x);
  if (!e.ci_paper) return e;
  apply_tau(e, 0.5);
  e.reliable = true;
  return e;
}

MeanEstimate estimate_mean(std::span<const double> x, const MeanEstimate& whole) {
  MeanEstimate e = moments(x);
  if (!e.ci_paper || !whole.tau) return e;
  apply_tau(e, *whole.tau);
  e.window = whole.window;
  e.reliable = whole.reliable;
  return e;
}

}  // namespace gn::stats
