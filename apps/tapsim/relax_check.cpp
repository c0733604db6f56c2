// tapsim-relax-check: is the equilibrium detector strict enough? For every stored snapshot of a
// tapsim run (already in equilibrium by the run's own criterion), keeps relaxing it until a
// stricter criterion is also met, and reports how much phi and <k> move. A paired comparison:
// the same packings, so the tap-to-tap noise cancels and only the detector's effect remains.
// The snapshots checked are those of the run's state: after its transient as the database
// records it (netan transient; else the paper's 500 taps).
#include <fmt/format.h>

#include <algorithm>
#include <boost/program_options.hpp>
#include <cmath>
#include <iostream>

#include "gn/app/main_wrapper.hpp"
#include "gn/app/state_rows.hpp"
#include "gn/core/error.hpp"
#include "gn/core/mean_estimate.hpp"
#include "gn/dem/contact_summary.hpp"
#include "gn/dem/packing_fraction.hpp"
#include "gn/store/run_store.hpp"
#include "gn/store/snapshot_store.hpp"
#include "tapsim_config.hpp"

namespace po = boost::program_options;
namespace dem = gn::dem;

namespace {

struct Variant {
  std::string name;
  dem::EquilibriumParams eq;
};

struct Stats {
  double sum = 0, sum_abs = 0, max_abs = 0;
  int n = 0;
  void add(double d) {
    sum += d;
    sum_abs += std::fabs(d);
    max_abs = std::max(max_abs, std::fabs(d));
    ++n;
  }
};

int relax_check_main(int argc, char** argv) {
  std::string db_path = "results.db";
  std::int64_t run_id = 0;
  po::options_description opts("tapsim-relax-check options");
  opts.add_options()("help,h", "show this help")("db", po::value(&db_path)->default_value(db_path),
                                                 "results database")(
      "run", po::value(&run_id)->required(),
      "tapsim run to check (its snapshots after the transient that netan transient recorded)");
  po::variables_map vm;
  po::store(po::parse_command_line(argc, argv, opts), vm);
  if (vm.count("help")) {
    std::cout << "Usage: tapsim-relax-check --db FILE --run ID\n" << opts << '\n';
    return 0;
  }
  po::notify(vm);

  // Read-write only so that an older schema is migrated; nothing is written.
  gn::store::Database db(db_path, gn::store::OpenMode::Update);
  gn::store::RunStore runs(db);
  const auto run = runs.get(run_id);
  if (!run || run->tool != "tapsim") gn::usage_error("'{}' has no tapsim run {}", db_path, run_id);
  gn::tapsim::Config config;
  gn::tapsim::from_params(config, runs.params(run_id));
  const dem::EquilibriumParams base = config.equilibrium;
  const std::int64_t discard = runs.transient(run_id);

  std::vector<Variant> variants;
  auto add = [&](std::string name, auto edit) {
    dem::EquilibriumParams p = base;
    edit(p);
    variants.push_back({std::move(name), p});
  };
  add("stable-steps x10", [](auto& p) { p.stable_steps *= 10; });
  add("v-tol /10", [](auto& p) { p.v_tol /= 10; });
  add("check-every /10",
      [](auto& p) { p.check_every = std::max<std::uint64_t>(1, p.check_every / 10); });
  add("all three", [](auto& p) {
    p.stable_steps *= 10;
    p.v_tol /= 10;
    p.check_every = std::max<std::uint64_t>(1, p.check_every / 10);
  });

  gn::store::SnapshotStore snaps(db);
  std::vector<double> phis;
  std::vector<Stats> dphi(variants.size()), dk(variants.size());
  std::vector<int> changed(variants.size(), 0), capped(variants.size(), 0);
  std::vector<double> extra_time(variants.size(), 0.0);
  for (const auto& meta : snaps.list(run_id)) {
    if (meta.seq == 0 || meta.seq <= discard) continue;  // seq 0: the start packing
    const auto s = snaps.read(meta.snapshot_id);
    phis.push_back(s.meta.phi);
    const auto particles = gn::app::particles_from_rows(s.particles, dem::kUnitDensity);
    const auto contacts = gn::app::contacts_from_rows(s.contacts);
    const double k0 = dem::mean_contact_number(contacts, particles.size());
    for (std::size_t v = 0; v < variants.size(); ++v) {
      dem::World world(config.world, particles, dem::BoxState{}, true);
      world.restore_springs(contacts);
      dem::EquilibriumDetector detector(variants[v].eq);
      const dem::RelaxResult r = dem::relax(world, detector);
      const double phi1 =
          dem::slab_packing_fraction(world.particles(), config.world.width, 0.0).phi;
      const auto after = world.contacts();
      dphi[v].add(phi1 - s.meta.phi);
      dk[v].add(dem::mean_contact_number(after, particles.size()) - k0);
      changed[v] += dem::contact_set(after) == dem::contact_set(contacts) ? 0 : 1;
      capped[v] += r.capped ? 1 : 0;
      extra_time[v] += r.relax_time;
    }
    fmt::print(stderr, "snapshot {} done\n", meta.seq);
  }
  if (phis.size() < 2)
    gn::usage_error(
        "run {} has fewer than two snapshots after its transient of {} taps (netan "
        "transient records another)",
        run_id, discard);
  const gn::stats::MeanEstimate phi = gn::stats::estimate_mean(phis);
  fmt::print(
      "run {} (Gamma {}), {} snapshots; phi = {:.4f} +- {:.4f} (95% CI of the mean allowing for "
      "correlated taps: tau {:.2f}, n_eff {:.1f}{}; the paper's CI {:.4f})\n",
      run_id, config.tap.gamma, phis.size(), phi.mean, phi.ci.value_or(0.0), phi.tau.value_or(0.5),
      phi.n_eff.value_or(0.0), phi.reliable ? "" : ", unreliable", phi.ci_paper.value_or(0.0));
  fmt::print("{:<18} {:>11} {:>11} {:>11} {:>10} {:>10} {:>8} {:>7} {:>10}\n", "variant",
             "mean dphi", "mean|dphi|", "max|dphi|", "mean dk", "max|dk|", "changed", "capped",
             "extra t");
  for (std::size_t v = 0; v < variants.size(); ++v) {
    const double n = dphi[v].n;
    fmt::print(
        "{:<18} {:>+11.2e} {:>11.2e} {:>11.2e} {:>+10.4f} {:>10.4f} {:>5}/{:<2} {:>7} {:>10.2f}\n",
        variants[v].name, dphi[v].sum / n, dphi[v].sum_abs / n, dphi[v].max_abs, dk[v].sum / n,
        dk[v].max_abs, changed[v], dphi[v].n, capped[v], extra_time[v] / n);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return gn::app::run_main("tapsim-relax-check", [&] { return relax_check_main(argc, argv); });
}
