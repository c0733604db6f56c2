// compress's configuration: every option with its default, in one place.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "gn/dem/compression.hpp"
#include "gn/dem/periodic_world.hpp"
#include "gn/store/run_store.hpp"

namespace gn::compress {

/// Memory per grain of a compress run, an upper estimate (the grain arrays, the Verlet list with
/// its springs, a probe's copy of the packing, the snapshot rows).
inline constexpr double kBytesPerGrain = 8192.0;
/// Largest --ratio: a small disk passes through the pore of three touching large ones above
/// 1/0.1547 = 6.46.
inline constexpr double kMaxRatio = 6.0;
/// Most points of the jamming probe grid.
inline constexpr double kMaxProbes = 1e4;

struct Config {
  // Where and how (not part of the run's identity).
  std::string db = "results.db";
  std::optional<std::int64_t> resume;
  double progress_every = 5.0;
  bool quiet = false;
  bool json = false;  ///< --json: what the run found as JSON on stdout instead of its id

  // The run's parameters (stored in run_params; equal parameters = the same run).
  std::int64_t n = 1024;                        ///< number of grains (half small, half large)
  double ratio = 1.4;                           ///< large/small diameter; 1 = monodisperse
  std::string phi = "0.8,0.82,0.84,0.85,0.86";  ///< requested packing fractions
  std::string mode = "relaxed";                 ///< "relaxed" or "continuous"
  std::uint64_t seed = 1;                       ///< seed of the random dilute start
  double phi_start = 0.45;                      ///< packing fraction of the dilute start
  double phi_max = 0.90;                        ///< no jamming search beyond this phi
  dem::CompressionParams compression;           ///< rate, relaxation, jamming test and search
  dem::PeriodicConfig world;                    ///< contact law, dt, skin

  /// The requested packing fractions, ascending (phi is kept canonical by validate()).
  [[nodiscard]] std::vector<double> targets() const;
  /// Rattler rule of the load-bearing backbone: 3 contacts frictionless, 2 frictional.
  [[nodiscard]] int min_contacts() const { return world.contact.mu > 0.0 ? 2 : 3; }
  /// Throws UsageError naming the first bad value; rewrites `phi` in canonical form (sorted,
  /// shortest round-trip numbers) so the same request is the same run however it is written.
  void validate();
};

/// Visits every run parameter as (name, reference, help): the command line, run_params and
/// resuming from run_params all use this one list.
template <typename Visitor>
void visit_run_params(Config& c, Visitor&& v) {
  auto& q = c.compression;
  v("n", c.n, "number of grains, half of them small and half large");
  v("ratio", c.ratio, "diameter ratio large/small (1: monodisperse)");
  v("phi", c.phi, "packing fractions to store, comma-separated");
  v("mode", c.mode,
    "relaxed: pause and relax before each snapshot; continuous: snapshot on the fly");
  v("seed", c.seed, "seed of the random dilute start");
  v("phi-start", c.phi_start, "packing fraction of the dilute random start");
  v("phi-max", c.phi_max, "largest phi the jamming search compresses to");
  v("rate", q.rate, "compression rate: true strain rate of the box side [sqrt(g/d)]");
  v("mu", c.world.contact.mu, "friction coefficient");
  v("kn", c.world.contact.kn, "normal stiffness [mg/d]");
  v("gamma-n", c.world.contact.gamma_n, "normal damping [m sqrt(g/d)]");
  v("ks", c.world.contact.ks, "tangential stiffness [mg/d]");
  v("gamma-s", c.world.contact.gamma_s, "tangential damping [m sqrt(g/d)]");
  v("dt", c.world.dt, "time step [sqrt(d/g)]");
  v("skin", c.world.skin, "neighbour-list skin [d]");
  v("drag", q.relax.drag, "background damping rate while relaxing [sqrt(g/d)]");
  v("check-every", q.relax.check_every, "relaxation check interval [steps]");
  v("stable-steps", q.relax.stable_steps, "contacts unchanged for this many steps");
  v("v-tol", q.relax.v_tol, "largest grain speed of a relaxed packing [sqrt(g d)]");
  v("max-relax", q.relax.max_relax, "relaxation time cap [sqrt(d/g)], flagged if hit");
  v("p-tol", q.p_tol, "jammed: relaxed pressure above p-tol * kn (and a percolating backbone)");
  v("probe-from", q.probe_from, "first phi of the jamming probe grid");
  v("probe-step", q.probe_step, "spacing of the jamming probe grid");
  v("phi-j-tol", q.phi_j_tol, "width of the final phi_J bracket");
}

store::Params to_params(Config c);
void from_params(Config& c, const store::Params& params);

}  // namespace gn::compress
