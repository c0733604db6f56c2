// The mean of a correlated series and its two 95% confidence intervals: the paper's (1.96 s/√n,
// taps taken as independent) and one that allows for the correlation of successive values
// through the integrated autocorrelation time.
#pragma once

#include <cstddef>
#include <optional>
#include <span>

namespace gn::stats {

/// Sokal's automatic window: the smallest M with M >= kWindowFactor * tau(M) (Madras & Sokal,
/// J. Stat. Phys. 50, 109 (1988); Sokal, "Monte Carlo methods in statistical mechanics", 1996).
/// c = 5 is Sokal's choice for series whose autocorrelation decays roughly exponentially; it keeps
/// the truncation bias, exp(-c) relative for a pure exponential, below 1%.
inline constexpr double kWindowFactor = 5.0;

/// The fewest effective independent values n_eff for which the correlation-aware CI is called
/// reliable. The estimator's own relative standard error is about sqrt(2 (2M + 1) / n) with
/// M ~ c tau, i.e. sqrt(2c / n_eff) = sqrt(10 / n_eff) (Madras & Sokal): at n_eff = 40 tau is known
/// to +-50% and the CI, which goes as sqrt(tau), to about +-25%. Below that, a CI is a guess.
inline constexpr double kMinReliableNEff = 40.0;

/// tau_int of a series: tau(M) = 1/2 + sum_{t=1..M} rho(t), with rho(t) the sample
/// autocorrelation (the mean subtracted, normalised by n) and M Sokal's window.
struct IntegratedTime {
  double tau = 0.5;           ///< floored at 1/2 (see estimate_tau)
  std::size_t window = 0;     ///< M (0: no window, the series is constant or shorter than 2)
  bool window_found = false;  ///< false: no M <= n/2 satisfied M >= c tau(M); tau is then the
                              ///< largest tau(M) over M <= n/2, a guess that the series is too
                              ///< short for
};

/// The integrated autocorrelation time of `x` in the order given. The sample estimate of tau can
/// fall below 1/2 (anti-correlated noise, or just the estimator's spread around 1/2 for
/// independent values); it is floored at 1/2 so that the correlation-aware CI is never narrower
/// than the paper's: for a sequence of taps there is no physical anti-correlation to credit, and
/// a CI below the independent one would rest on noise.
IntegratedTime estimate_tau(std::span<const double> x);

/// A state's mean of one quantity. Every optional is empty when it is undefined: n < 2 gives no
/// variance and no CI anywhere (never 0); a constant series (its spread at the level of rounding,
/// e.g. the requested phi of a compressed state, which the protocol sets) has no CI either.
struct MeanEstimate {
  std::size_t n = 0;
  double mean = 0.0;
  std::optional<double> variance;  ///< sample variance, (n - 1) in the denominator
  std::optional<double> ci_paper;  ///< the paper's 95% CI, 1.96 sqrt(variance / n)
  std::optional<double> tau;       ///< tau_int, in steps of the series (taps)
  std::optional<double> n_eff;     ///< n / (2 tau): the effective number of independent values
  std::optional<double> ci;        ///< 1.96 sqrt(2 tau variance / n) = ci_paper sqrt(2 tau)
  std::size_t window = 0;          ///< Sokal's M
  bool constant = false;           ///< the values are equal to rounding: no CI
  bool reliable = false;           ///< ci is defined, the window was found and n_eff >= 40
};

/// The mean of `x` with both CIs, tau_int estimated from `x` itself.
MeanEstimate estimate_mean(std::span<const double> x);

/// The mean of values known to be independent (e.g. one packing per seed, pooled over runs):
/// tau = 1/2 exactly, so both CIs agree; reliable whenever the CI is defined.
MeanEstimate estimate_mean_of_independent(std::span<const double> x);

/// The mean of `x` with both CIs, tau_int taken from `whole`: the estimate of the series that `x`
/// is a part of (e.g. one half of a state's taps, for a stationarity check): tau is a property of
/// the state, and the whole series estimates it better than a half. Reliable when `whole` is.
MeanEstimate estimate_mean(std::span<const double> x, const MeanEstimate& whole);

}  // namespace gn::stats
