// Changing the packing fraction of a periodic packing by shrinking or growing its box affinely
// at a fixed true strain rate (compress).
#pragma once

#include <functional>

#include "gn/dem/periodic_world.hpp"

namespace gn::dem {

/// Called now and then (every ~10^4 steps) during long work with the current phi.
using PhiProgress = std::function<void(double phi)>;

/// Changes the box at true strain rate `rate` (side L(t+dt) = L(t) (1 -+ rate dt)) until
/// world.phi() equals phi_target: the last step moves the box just to the side that gives
/// phi_target, so the stored phi is the requested one to rounding. Compresses if phi_target
/// is above the current phi, decompresses (same rate) if below.
void change_phi(PeriodicWorld& world, double phi_target, double rate,
                const PhiProgress& progress = {});

}  // namespace gn::dem
