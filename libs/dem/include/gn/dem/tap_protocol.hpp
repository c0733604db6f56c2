// Tapping: half-sine vertical motion of the box, then relaxation to mechanical equilibrium.
#pragma once

#include <cmath>
#include <cstdint>
#include <numbers>

#include "gn/dem/equilibrium.hpp"
#include "gn/dem/world.hpp"

namespace gn::dem {

/// The paper's "nu = pi/2 (g/d)^1/2" read as the angular frequency: 2 pi nu = pi/2, so
/// nu = 0.25 [sqrt(g/d)], A = 4 Gamma / pi^2 and the half-sine lasts 2 sqrt(d/g). Why this
/// reading and not the literal nu = pi/2 (2 pi nu = pi^2, a half-sine of 1/pi = 0.32 sqrt(d/g)):
/// only it gives the paper's Fig. 1, a minimum of phi near Gamma = 4 with denser states on both
/// sides (docs/studies/tapping-protocol.md §8); the literal one is kLiteralPaperNu.
inline constexpr double kPaperNu = 0.25;
/// The paper's "nu = pi/2" taken literally as the nu of sin(2 pi nu t) (studies only).
inline constexpr double kLiteralPaperNu = 0.5 * std::numbers::pi;

/// One tap: y_box(t) = A sin(2 pi nu t) for 0 <= t <= 1/(2 nu), then rest at 0.
struct TapParams {
  double gamma = 4.0;    ///< Gamma = A (2 pi nu)^2 / g
  double nu = kPaperNu;  ///< frequency [sqrt(g/d)] of sin(2 pi nu t); see kPaperNu

  /// Amplitude A [d] for gravity g: A = Gamma g / (2 pi nu)^2 (= 4 Gamma / pi^2 for kPaperNu,
  /// Gamma / pi^4 for kLiteralPaperNu).
  [[nodiscard]] double amplitude(double g) const {
    const double w = 2.0 * std::numbers::pi * nu;
    return gamma * g / (w * w);
  }
};

/// Outcome of a relaxation.
struct RelaxResult {
  double relax_time = 0.0;  ///< time from the end of the box motion to equilibrium [sqrt(d/g)]
  bool capped = false;      ///< true when max_relax was reached before equilibrium
  int rattlers = 0;         ///< free rollers (only contact: the floor) at the end
  std::uint64_t steps = 0;  ///< steps of the whole tap (motion + relaxation)
};

/// The box motion of one tap, step by step: calls `step(BoxState)` once per integration step
/// of the motion, with the box at y = A sin(2 pi nu t_k), v = A 2 pi nu cos(2 pi nu t_k) for
/// t_k = k dt < 1/(2 nu) (k = 1, 2, ...), then once with the box at rest (the step that brings
/// it to rest). dem::tap steps the world with it; the benchmarks that time or trace a tap step
/// by step use it too, so that the tap is defined once.
template <class Step>
void for_each_tap_step(const TapParams& tap, double dt, double g, Step&& step) {
  const double a = tap.amplitude(g);
  const double w = 2.0 * std::numbers::pi * tap.nu;
  const double duration = 0.5 / tap.nu;
  for (std::uint64_t k = 1; static_cast<double>(k) * dt < duration; ++k) {
    const double t = static_cast<double>(k) * dt;
    step(BoxState{a * std::sin(w * t), a * w * std::cos(w * t)});
  }
  step(BoxState{0.0, 0.0});
}

/// Relaxes with the box at rest until `detector` reports equilibrium or the cap is reached.
RelaxResult relax(World& world, EquilibriumDetector& detector);

/// Applies one tap to a packing at rest and relaxes it.
RelaxResult tap(World& world, const TapParams& tap, EquilibriumDetector& detector);

}  // namespace gn::dem
