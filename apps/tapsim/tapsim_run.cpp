// tapsim's driver: find or create the run, restore the last snapshot, tap, store.
#include "tapsim_run.hpp"

#include <fmt/format.h>

#include "gn/app/output.hpp"
#include "gn/app/progress.hpp"
#include "gn/app/run_choice.hpp"
#include "gn/app/state_rows.hpp"
#include "gn/core/error.hpp"
#include "gn/dem/contact_summary.hpp"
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
  s.meta.z = dem::mean_contact_number(contacts, p.size());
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

/// Stores a snapshot; the run's last one also marks it finished (atomically).
void write_snapshot(store::SnapshotStore& snaps, const store::Snapshot& snap, bool last) {
  if (last) {
    snaps.write_final(snap);
  } else {
    snaps.write(snap);
  }
}

/// The world of a stored snapshot: grains, springs and last forces as stored, so that going on
/// from it gives what the run that stored it would have done next.
dem::World world_from(const Config& config, const store::Snapshot& snap, std::uint64_t steps) {
  dem::World world(config.world, app::particles_from_rows(snap.particles, dem::kUnitDensity),
                   dem::BoxState{}, true);
  world.restore_springs(app::contacts_from_rows(snap.contacts));
  world.set_steps(steps);
  return world;
}

/// The packing --init-run starts from: the last snapshot of that finished tapsim run, which
/// must have this run's N and box width. Checked before anything is written. A run of another
/// model is a valid start: the packing is an initial condition (a state in equilibrium, which
/// this run's first taps leave behind in its transient), not a trajectory continued; the run's
/// init-run parameter names it, and its row its model.
store::Snapshot initial_packing(const Config& config, store::RunStore& runs,
                                store::SnapshotStore& snaps) {
  const std::int64_t id = config.init_run;
  const auto found = runs.get(id);
  if (!found || found->tool != "tapsim")
    usage_error("--init-run {}: database '{}' has no tapsim run {}", id, config.db, id);
  if (found->status != "finished")
    usage_error("--init-run {}: run {} is not finished (status '{}'); finish it first", id, id,
                found->status);
  auto last = snaps.last(id);
  if (!last) usage_error("--init-run {}: run {} has no snapshot", id, id);
  app::require_readable_model(*found, config.db);
  const auto& m = last->meta;
  if (m.n_particles != config.n || m.box_width != config.world.width || m.box_height)
    usage_error(
        "--init-run {}: run {} has N = {} in a box {} wide, this run asks for --n {} "
        "--width {}",
        id, id, m.n_particles, m.box_width, config.n, config.world.width);
  return std::move(*last);
}

/// Makes and stores snapshot 0: the --init-run packing as stored (already in equilibrium, not
/// relaxed again, this run's clock starting at 0), or a relaxed random deposit. Returns the
/// world to tap.
dem::World first_snapshot(const Config& config, std::int64_t run_id, store::SnapshotStore& snaps,
                          dem::EquilibriumDetector& detector, std::optional<store::Snapshot> start,
                          const std::string& init_model) {
  std::optional<dem::World> world;
  store::Snapshot first;
  if (start) {
    world.emplace(world_from(config, *start, 0));
    first = std::move(*start);
    first.meta.run_id = run_id;
    first.meta.seq = 0;
    first.meta.gamma = 0.0;
    first.meta.steps = 0;
    first.meta.sim_time = 0.0;
    first.meta.relax_time = 0.0;
  } else {
    dem::DepositParams dep;
    dep.n = static_cast<int>(config.n);
    dep.radius = config.radius;
    dep.polydispersity = config.polydispersity;
    dep.width = config.world.width;
    dep.area_fraction = config.deposit_fraction;
    dep.seed = config.seed;
    world.emplace(config.world, dem::random_column(dep));
    const dem::RelaxResult relax = dem::relax(*world, detector);
    warn_if_capped(relax, 0, config.equilibrium.max_relax);
    first = make_snapshot(*world, run_id, 0, 0.0, relax);
  }
  write_snapshot(snaps, first, config.taps == 0);
  if (!config.quiet) {
    if (start)
      fmt::print(stderr, "start: phi = {:.4f}, the last snapshot of run {}{}\n", first.meta.phi,
                 config.init_run,
                 init_model == provenance::model_identity()
                     ? ""
                     : fmt::format(" (made by model {}, this tapsim is model {})", init_model,
                                   provenance::model_identity()));
    else
      fmt::print(stderr, "deposit: phi = {:.4f} after {:.1f} time units\n", first.meta.phi,
                 first.meta.relax_time);
  }
  return std::move(*world);
}

}  // namespace

int run(Config config) {
  config.validate();
  // Only a command that may start a new run creates the database: --resume and --init-run
  // name runs of an existing one.
  std::optional<std::string> existing_for;
  if (config.resume) existing_for = fmt::format("--resume {}", *config.resume);
  if (config.init_run != 0) existing_for = fmt::format("--init-run {}", config.init_run);
  store::Database db = app::open_run_database(config.db, existing_for);
  store::RunStore runs(db);
  store::SnapshotStore snaps(db);

  const auto chosen = app::choose_run(runs, "tapsim", config);
  std::int64_t run_id = chosen.run_id;
  // Standard output: the run id alone, once its snapshots are all stored (so that
  // `tapsim ... | xargs netan analyze --run` sees a complete run); messages on stderr.
  const auto print_id = [&] { app::write_stdout(fmt::format("{}\n", run_id)); };
  if (chosen.finished) {
    print_id();
    return 0;
  }
  std::optional<store::Snapshot> start;
  std::string init_model;  // of the --init-run run
  if (config.init_run != 0) {
    start = initial_packing(config, runs, snaps);
    init_model = runs.get(config.init_run)->model_identity;
  }

  std::optional<dem::World> world;
  std::int64_t seq = 0;
  bool created = false;
  if (run_id != 0) {
    // Everything that may find the database damaged comes before the claim, the first write:
    // a refused resume changes nothing.
    db.require_intact();
    std::optional<store::Snapshot> last;
    const auto resume_from_last = [&] {
      last = snaps.last(run_id);
      seq = last ? last->meta.seq : 0;
      world.reset();
      if (last)
        world.emplace(world_from(config, *last, static_cast<std::uint64_t>(last->meta.steps)));
    };
    resume_from_last();
    if (!runs.claim(run_id)) {
      if (!config.quiet)
        fmt::print(stderr, "run {} was finished meanwhile by another process; nothing to do\n",
                   run_id);
      print_id();
      return 0;
    }
    // Read again: the process that owned the run until now may have stored more before it
    // ended. From the claim on, no other process writes it.
    resume_from_last();
    if (!config.quiet) {
      if (last)
        fmt::print(stderr, "run {}: resuming after snapshot {} of {}\n", run_id, seq, config.taps);
      else
        fmt::print(stderr, "run {}: resuming (no snapshot stored yet)\n", run_id);
    }
  } else {
    run_id = runs.create("tapsim", static_cast<std::int64_t>(config.seed),
                         provenance::code_version(), to_params(config), app::this_model());
    created = true;
    if (!config.quiet)
      fmt::print(stderr, "run {}: Gamma = {}, {} taps, N = {}, {}\n", run_id, config.tap.gamma,
                 config.taps, config.n,
                 start ? fmt::format("from the last snapshot of run {}", config.init_run)
                       : fmt::format("seed {}", config.seed));
  }

  dem::EquilibriumDetector detector(config.equilibrium);
  if (!world) {
    world.emplace(app::remove_empty_run_on_failure(runs, run_id, created, [&] {
      return first_snapshot(config, run_id, snaps, detector, std::move(start), init_model);
    }));
  }

  app::Progress progress("taps", seq, config.taps, config.progress_every, config.quiet);
  while (seq < config.taps) {
    const dem::RelaxResult relax = dem::tap(*world, config.tap, detector);
    ++seq;
    warn_if_capped(relax, seq, config.equilibrium.max_relax);
    const auto snap = make_snapshot(*world, run_id, seq, config.tap.gamma, relax);
    write_snapshot(snaps, snap, seq == config.taps);
    progress.update(seq, fmt::format("phi {:.4f}  relax {:.1f}", snap.meta.phi, relax.relax_time));
  }
  if (!config.quiet)
    fmt::print(stderr, "run {}: finished, {} snapshots in '{}'\n", run_id, seq + 1, config.db);
  print_id();
  return 0;
}

}  // namespace gn::tapsim
