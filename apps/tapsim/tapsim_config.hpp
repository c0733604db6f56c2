// tapsim's configuration: every option with its default from the paper, in one place.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "gn/dem/equilibrium.hpp"
#include "gn/dem/tap_protocol.hpp"
#include "gn/dem/world.hpp"
#include "gn/store/run_store.hpp"

namespace gn::tapsim {

/// Memory per grain of a tapsim run, an upper estimate (measured: see validate()): the grain
/// arrays, the Verlet list with its springs, the contacts and the snapshot rows.
inline constexpr double kBytesPerGrain = 4096.0;

struct Config {
  // Where and how (not part of the run's identity).
  std::string db = "results.db";       ///< results database
  std::optional<std::int64_t> resume;  ///< --resume RUN_ID
  double progress_every = 5.0;         ///< seconds between progress lines
  bool quiet = false;

  // The run's parameters (stored in run_params; equal parameters = the same run).
  std::int64_t n = 512;  ///< number of grains
  double radius = 0.5;   ///< grain radius [d] (mean radius if polydisperse)
  /// Radii uniform in [radius (1 - p), radius (1 + p)] (0: the paper's monosized disks).
  double polydispersity = 0.0;
  std::int64_t taps = 1000;        ///< taps after the deposit (paper: 500 + 500)
  std::uint64_t seed = 1;          ///< seed of the random deposit
  double deposit_fraction = 0.35;  ///< area fraction of the column the deposit falls from
  /// Start from the last snapshot of this finished tapsim run of the same database instead of
  /// a random deposit (0: deposit). Used to anneal: a chain of runs at decreasing Gamma.
  std::int64_t init_run = 0;
  dem::TapParams tap;                  ///< Gamma, nu
  dem::WorldConfig world;              ///< contact law, dt, gravity, width, skin
  dem::EquilibriumParams equilibrium;  ///< detector thresholds

  /// Throws UsageError naming the first bad value.
  void validate() const;
};

/// Visits every run parameter as (name, reference, help). One list serves the command line,
/// run_params and resuming from run_params.
template <typename Visitor>
void visit_run_params(Config& c, Visitor&& v) {
  v("gamma", c.tap.gamma, "tap intensity Gamma = A (2 pi nu)^2 / g");
  v("taps", c.taps, "number of taps after the initial deposit");
  v("n", c.n, "number of grains");
  v("width", c.world.width, "box width [d]");
  v("radius", c.radius, "grain radius [d]");
  v("seed", c.seed, "seed of the random initial deposit");
  v("nu", c.tap.nu,
    "tap frequency [sqrt(g/d)]: the box moves as A sin(2 pi nu t) for half a period; the "
    "default 0.25 reads the paper's nu = pi/2 as an angular frequency (2 pi nu = pi/2, "
    "A = 4 Gamma/pi^2, 2 sqrt(d/g)); 1.5707963267948966 reads it literally");
  v("kn", c.world.contact.kn, "normal stiffness [mg/d]");
  v("gamma-n", c.world.contact.gamma_n, "normal damping [m sqrt(g/d)]");
  v("ks", c.world.contact.ks, "tangential stiffness [mg/d]");
  v("gamma-s", c.world.contact.gamma_s, "tangential damping [m sqrt(g/d)]");
  v("mu", c.world.contact.mu, "friction coefficient");
  v("dt", c.world.dt, "time step [sqrt(d/g)]");
  v("gravity", c.world.gravity, "gravity [g]");
  v("skin", c.world.skin, "neighbour-list skin, the widest [d]");
  v("check-every", c.equilibrium.check_every, "equilibrium check interval [steps]");
  v("stable-steps", c.equilibrium.stable_steps, "contacts unchanged for this many steps");
  v("v-tol", c.equilibrium.v_tol, "largest speed of a load-bearing grain at equilibrium");
  v("max-relax", c.equilibrium.max_relax, "relaxation time cap [sqrt(d/g)], flagged if hit");
  v("deposit-fraction", c.deposit_fraction, "area fraction of the initial dilute column");
  v("polydispersity", c.polydispersity,
    "radii uniform in [radius (1 - p), radius (1 + p)], mass ~ area; 0: monosized (paper)");
  v("init-run", c.init_run,
    "start from the last snapshot of this finished tapsim run (same database) instead of a "
    "random deposit; 0: deposit");
}

/// The run parameters as stored in run_params.
store::Params to_params(Config c);
/// Overwrites the run parameters of `c` from run_params (for --resume).
void from_params(Config& c, const store::Params& params);

}  // namespace gn::tapsim
