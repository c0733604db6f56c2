// Relaxation of a periodic packing at fixed box, with a background drag, until its contact set
// is stable and every grain is slow (compress).
#pragma once

#include <cstdint>

#include "gn/dem/equilibrium.hpp"
#include "gn/dem/periodic_world.hpp"

namespace gn::dem {

/// Relaxation at fixed box (our criterion; all recorded per run): the drag is switched on and
/// the packing is relaxed until the contact set has not changed for `stable_steps` (sampled
/// every `check_every`) and every grain is slower than v_tol, or max_relax is reached
/// (capped, flagged). The four thresholds are tapsim's (EquilibriumParams, same defaults);
/// what differs is the rule that reads them: no gravity, so rattlers are not exempt here (the
/// drag brings them to rest too) and there is no free-roller rule.
struct RelaxParams : EquilibriumParams {
  double drag = 1.0;  ///< background damping rate during relaxation [sqrt(g/d)]
};

struct RelaxOutcome {
  double relax_time = 0.0;
  bool capped = false;
  std::uint64_t steps = 0;
};

/// Relaxes `world` as RelaxParams says and switches the drag back off afterwards.
RelaxOutcome relax(PeriodicWorld& world, const RelaxParams& params);

}  // namespace gn::dem
