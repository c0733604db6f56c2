// The search for the jamming point of a compression: relaxed probes on a grid of phi, then
// bisection of the first bracket that jams (compress).
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "gn/dem/affine_compression.hpp"
#include "gn/dem/drag_relaxation.hpp"
#include "gn/dem/load_bearing.hpp"
#include "gn/dem/periodic_world.hpp"

namespace gn::dem {

struct CompressionParams {
  double rate = 1.0e-3;  ///< true strain rate of the box side [sqrt(g/d)]
  RelaxParams relax;
  /// Jammed: relaxed pressure above p_tol k_n, and a percolating backbone. Units: the
  /// pressure (Stress) is a force per length in two dimensions, forces in mg and lengths in
  /// d, so P and k_n are both in mg/d and p_tol is dimensionless; p_tol k_n = 1 mg/d for the
  /// paper's k_n, the pressure of a packing whose mean overlap is ~1e-5 d.
  double p_tol = 1.0e-5;
  double probe_from = 0.70;   ///< first phi of the jamming probe grid
  double probe_step = 0.01;   ///< spacing of the probe grid
  double phi_j_tol = 1.0e-3;  ///< bisection stops when the bracket is narrower than this
};

/// One relaxed test of a packing for jamming.
struct Probe {
  double phi = 0.0;
  double pressure = 0.0;  ///< Stress::pressure() after relaxation
  double z = 0.0;         ///< 2 E / N over all grains, after relaxation
  Backbone backbone;
  bool jammed = false;
  RelaxOutcome relax;
};

/// Relaxes `world` in place (callers that must not disturb a trajectory pass a copy) and tests
/// it: jammed when the relaxed pressure exceeds p_tol k_n and the backbone percolates.
Probe relax_and_test(PeriodicWorld& world, const CompressionParams& params);

/// Result of the bisection for phi_J.
struct JammingPoint {
  double phi_lo = 0.0;        ///< highest phi found unjammed
  double phi_hi = 0.0;        ///< lowest phi found jammed
  std::vector<Probe> probes;  ///< the bisection's probes in the order made
  [[nodiscard]] double phi_j() const { return 0.5 * (phi_lo + phi_hi); }
};

/// Narrows [phi_lo, phi_hi] to phi_j_tol, starting from `jammed`, the relaxed jammed packing
/// at phi_hi (a copy is worked on): repeatedly change_phi() to the middle of the bracket at
/// the compression rate, relax and test; the bracket end on the same side moves there.
JammingPoint bisect_jamming(PeriodicWorld jammed, double phi_lo, double phi_hi,
                            const CompressionParams& params);

/// The jamming search of one compression.
struct JammingScan {
  std::vector<Probe> grid;            ///< the probes of the grid, in the order made
  std::optional<JammingPoint> point;  ///< the bisection, if some grid probe was jammed
};

/// Compresses `world` at params.rate up to phi_max, probing on the way: at each grid point
/// phi_k = probe_from + k probe_step above the current phi a copy of the world is relaxed
/// and tested (the world itself goes on compressing unrelaxed); at the first jammed probe
/// the bracket [previous grid point, phi_k] is narrowed with bisect_jamming (if the very
/// first probe is jammed, the bracket starts at the world's phi on entry). Probing stops
/// there. `world` ends at phi_max. No point when no probe up to phi_max is jammed.
JammingScan scan_jamming(PeriodicWorld& world, double phi_max, const CompressionParams& params,
                         const PhiProgress& progress = {});

}  // namespace gn::dem
