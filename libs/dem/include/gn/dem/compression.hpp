// Isotropic compression of a periodic packing through jamming (compress, DESIGN §3):
// a dilute random start, slow affine compression, relaxation, and the search for phi_J.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "gn/dem/periodic_world.hpp"

namespace gn::dem {

/// Grains of the compressed packing: n/2 small and n/2 large disks (ratio = large/small
/// diameter; ratio 1 is monodisperse; an odd n has one more large disk). The small diameter is
/// the length unit d (mass 1; every grain has the density kUnitDensity, so a large one has
/// mass ratio^2).
struct BidisperseParams {
  int n = 1024;
  double ratio = 1.4;
  double phi_start = 0.45;  ///< packing fraction of the dilute random start
  std::uint64_t seed = 1;
};

/// A periodic packing: the grains and the side of the square box.
struct PeriodicState {
  Particles particles;
  double side = 0.0;
};

/// Random sequential placement of the grains at rest, without overlaps (minimum image), in the
/// periodic square whose side gives phi_start. Seeded and deterministic. Large grains are
/// placed first; the index order is random (small and large interleaved).
PeriodicState random_periodic(const BidisperseParams& params);

/// Relaxation at fixed box (our criterion; all recorded per run): the drag is switched on and
/// the packing is relaxed until the contact set has not changed for `stable_steps` (sampled
/// every `check_every`) and every grain is slower than v_tol, or max_relax is reached
/// (capped, flagged). Rattlers are not exempt here: the drag brings them to rest too.
struct RelaxParams {
  double drag = 1.0;  ///< background damping rate during relaxation [sqrt(g/d)]
  std::uint64_t check_every = 100;
  std::uint64_t stable_steps = 2000;
  double v_tol = 1.0e-3;
  double max_relax = 200.0;
};

struct RelaxOutcome {
  double relax_time = 0.0;
  bool capped = false;
  std::uint64_t steps = 0;
};

/// Relaxes `world` as RelaxParams says and switches the drag back off afterwards.
RelaxOutcome relax(PeriodicWorld& world, const RelaxParams& params);

/// Called now and then (every ~10^4 steps) during long work with the current phi.
using PhiProgress = std::function<void(double phi)>;

/// Changes the box at true strain rate `rate` (side L(t+dt) = L(t) (1 -+ rate dt)) until
/// world.phi() equals phi_target: the last step moves the box just to the side that gives
/// phi_target, so the stored phi is the requested one to rounding. Compresses if phi_target
/// is above the current phi, decompresses (same rate) if below.
void change_phi(PeriodicWorld& world, double phi_target, double rate,
                const PhiProgress& progress = {});

/// The load-bearing network of a packing: grains with fewer than `min_contacts` contacts
/// carrying F_n > 0 are removed, repeatedly (rattlers), then the rest is tested for a cluster
/// that wraps around the periodic box (follows minimum-image contact vectors and finds a loop
/// with a nonzero winding, in x or y or both).
struct Backbone {
  int n_rattlers = 0;
  double z = 0.0;  ///< mean contacts per non-rattler grain (0 if all are rattlers)
  bool percolates = false;
};
/// min_contacts: 3 for frictionless grains, 2 for frictional (mu > 0). Why: without gravity a
/// grain is in equilibrium only if its contact forces cancel. Frictionless forces are
/// central and repulsive, so they cancel only if they do not all lie in one half-plane:
/// d + 1 = 3 contacts in two dimensions. With friction each force may tilt within its
/// Coulomb cone, so two contacts (forces opposite within the cones) can already hold a grain;
/// one never can. Grains below the count are rattlers and carry no load of the packing.
Backbone load_bearing(const PeriodicWorld& world, int min_contacts);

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
