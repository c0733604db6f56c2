// tapsim's driver: find or create the run, restore the last snapshot, tap, store.
#include "tapsim_run.hpp"

#include <fmt/format.h>

#include "gn/app/progress.hpp"
#include "gn/app/state_rows.hpp"
#include "gn/core/error.hpp"
#include "gn/core/version.hpp"
#include "gn/dem/deposit.hpp"
#include "gn/dem/packing_fraction.hpp"
#include "gn/store/run_store.hpp"
#include "gn/store/snapshot_store.hpp"

namespace gn::tapsim {
namespace {

store::Snapshot make_snapshot(const dem::World& world, std::int64_t run_id, std::int64_t seq,
                              double gamma, const dem::RelaxResult& relax) {
  const auto& p = world.particles();
  const auto contacts = world.contacts();
  const auto phi = dem::slab_packing_fraction(p, world.config().width, world.box().y);
  store::Snapshot s;
  s.meta.run_id = run_id;
  s.meta.seq = seq;
  s.meta.gamma = gamma;
  s.meta.phi = phi.phi;
  s.meta.steps = static_cast<std::int64_t>(world.steps());
  s.meta.sim_time = static_cast<double>(world.steps()) * world.config().dt;
  s.meta.relax_time = relax.relax_time;
  s.meta.n_particles = static_cast<std::int64_t>(p.size());
  s.meta.n_contacts = static_cast<std::int64_t>(contacts.size());
  s.meta.n_rattlers = relax.rattlers;
  s.meta.flags = relax.capped ? store::kFlagRelaxCapped : 0;
  s.meta.box_width = world.config().width;
  s.meta.column_height = phi.column_height;
  s.meta.z = app::mean_contact_number(contacts, p.size());
  s.particles = app::particle_rows(p);
  s.contacts = app::contact_rows(contacts);
  return s;
}

void warn_if_capped(const dem::RelaxResult& relax, std::int64_t seq, double max_relax) {
  if (relax.capped)
    fmt::print(stderr,
               "tapsim: warning: snapshot {} did not reach equilibrium within --max-relax {} "
               "(stored with flags = 1)\n",
               seq, max_relax);
}

}  // namespace

int run(Config config) {
  config.validate();
  store::Database db(config.db, store::OpenMode::ReadWrite);
  store::RunStore runs(db);
  store::SnapshotStore snaps(db);

  std::int64_t run_id = 0;
  if (config.resume) {
    const auto found = runs.get(*config.resume);
    if (!found || found->tool != "tapsim")
      usage_error("database '{}' has no tapsim run {}", config.db, *config.resume);
    if (found->status == "finished") {
      fmt::print("run {} is already finished; nothing to do\n", found->run_id);
      return 0;
    }
    from_params(config, runs.params(found->run_id));
    config.validate();
    run_id = found->run_id;
  } else {
    const auto found = runs.find("tapsim", to_params(config));
    if (found && found->status == "finished") {
      fmt::print("run {} with these parameters is already finished in '{}'; nothing to do\n",
                 found->run_id, config.db);
      return 0;
    }
    if (found) run_id = found->run_id;
  }

  const double density = dem::kUnitDensity;
  std::optional<dem::World> world;
  std::int64_t seq = 0;
  if (run_id != 0) {
    runs.claim(run_id);
    const auto last = snaps.last(run_id);
    if (last) {
      seq = last->meta.seq;
      world.emplace(config.world, app::particles_from_rows(last->particles, density),
                    dem::BoxState{}, true);
      world->restore_springs(app::contacts_from_rows(last->contacts));
      world->set_steps(static_cast<std::uint64_t>(last->meta.steps));
      fmt::print("run {}: resuming after snapshot {} of {}\n", run_id, seq, config.taps);
    } else {
      fmt::print("run {}: resuming (no snapshot stored yet)\n", run_id);
    }
  } else {
    run_id = runs.create("tapsim", static_cast<std::int64_t>(config.seed),
                         std::string(code_version()), to_params(config));
    fmt::print("run {}: Gamma = {}, {} taps, N = {}, seed {}\n", run_id, config.tap.gamma,
               config.taps, config.n, config.seed);
  }
  std::fflush(stdout);

  dem::EquilibriumDetector detector(config.equilibrium);
  if (!world) {
    dem::DepositParams dep;
    dep.n = static_cast<int>(config.n);
    dep.radius = config.radius;
    dep.width = config.world.width;
    dep.area_fraction = config.deposit_fraction;
    dep.seed = config.seed;
    world.emplace(config.world, dem::random_column(dep));
    const dem::RelaxResult relax = dem::relax(*world, detector);
    warn_if_capped(relax, 0, config.equilibrium.max_relax);
    auto snap = make_snapshot(*world, run_id, 0, 0.0, relax);
    if (config.taps == 0) {
      snaps.write_final(snap);
    } else {
      snaps.write(snap);
    }
    if (!config.quiet)
      fmt::print(stderr, "deposit: phi = {:.4f} after {:.1f} time units\n", snap.meta.phi,
                 relax.relax_time);
  }

  app::Progress progress("taps", seq, config.taps, config.progress_every, config.quiet);
  while (seq < config.taps) {
    const dem::RelaxResult relax = dem::tap(*world, config.tap, detector);
    ++seq;
    warn_if_capped(relax, seq, config.equilibrium.max_relax);
    const auto snap = make_snapshot(*world, run_id, seq, config.tap.gamma, relax);
    if (seq == config.taps) {
      snaps.write_final(snap);
    } else {
      snaps.write(snap);
    }
    progress.update(seq, fmt::format("phi {:.4f}  relax {:.1f}", snap.meta.phi, relax.relax_time));
  }
  fmt::print("run {}: finished, {} snapshots in '{}'\n", run_id, seq + 1, config.db);
  return 0;
}

}  // namespace gn::tapsim
