// Tapping: half-sine vertical motion of the box, then relaxation to mechanical equilibrium.
#pragma once

#include <cstdint>
#include <numbers>

#include "gn/dem/equilibrium.hpp"
#include "gn/dem/world.hpp"

namespace gn::dem {

/// One tap: y_box(t) = A sin(2 pi nu t) for 0 <= t <= 1/(2 nu), then rest at 0.
struct TapParams {
  double gamma = 4.0;                  ///< Gamma = A (2 pi nu)^2 / g
  double nu = 0.5 * std::numbers::pi;  ///< frequency [sqrt(g/d)]; paper: pi/2

  /// Amplitude A [d] for gravity g: A = Gamma g / (2 pi nu)^2 (= Gamma / pi^4 for the paper).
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

/// Relaxes with the box at rest until `detector` reports equilibrium or the cap is reached.
RelaxResult relax(World& world, EquilibriumDetector& detector);

/// Applies one tap to a packing at rest and relaxes it.
RelaxResult tap(World& world, const TapParams& tap, EquilibriumDetector& detector);

}  // namespace gn::dem
