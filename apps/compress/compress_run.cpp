// compress's driver. The trajectory is one slow affine compression that stops at a fixed list
// of packing fractions, the events: the requested phi (a snapshot each) and the points of the
// jamming probe grid. The list depends only on the run's parameters, never on what was found,
// so a resumed run, which starts from its last snapshot, repeats the uninterrupted trajectory
// bit for bit. Probes relax a copy of the packing and leave the trajectory alone.
#include "compress_run.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "gn/app/json.hpp"
#include "gn/app/output.hpp"
#include "gn/app/progress.hpp"
#include "gn/app/run_choice.hpp"
#include "gn/app/state_rows.hpp"
#include "gn/core/error.hpp"
#include "gn/dem/contact_summary.hpp"
#include "gn/store/jamming_store.hpp"
#include "gn/store/run_store.hpp"
#include "gn/store/snapshot_store.hpp"

namespace gn::compress {
namespace {

struct Event {
  double phi;
  bool snapshot;  ///< a requested phi (else a probe grid point)
};

/// The requested phi and the probe grid up to phi_max, ascending; a grid point that equals a
/// requested phi is kept separate and comes first (the probe sees the unrelaxed packing).
std::vector<Event> schedule(const Config& c) {
  std::vector<Event> events;
  for (const double phi : c.targets()) events.push_back({phi, true});
  const auto& q = c.compression;
  for (long k = 0;; ++k) {
    const double phi = q.probe_from + static_cast<double>(k) * q.probe_step;
    if (phi > c.phi_max) break;
    if (phi > c.phi_start) events.push_back({phi, false});
  }
  std::stable_sort(events.begin(), events.end(), [](const Event& a, const Event& b) {
    return a.phi < b.phi || (a.phi == b.phi && !a.snapshot && b.snapshot);
  });
  return events;
}

store::JammingProbeRow probe_row(std::int64_t run_id, const char* kind, const dem::Probe& p) {
  store::JammingProbeRow row;
  row.run_id = run_id;
  row.kind = kind;
  row.phi = p.phi;
  row.pressure = p.pressure;
  row.z = p.z;
  row.z_backbone = p.backbone.z;
  row.n_rattlers = p.backbone.n_rattlers;
  row.percolates = p.backbone.percolates;
  row.jammed = p.jammed;
  row.relax_time = p.relax.relax_time;
  row.capped = p.relax.capped;
  return row;
}

store::Snapshot make_snapshot(const dem::PeriodicWorld& world, const Config& config,
                              std::int64_t run_id, std::int64_t seq,
                              const dem::RelaxOutcome& relax) {
  const auto& p = world.particles();
  const auto contacts = world.contacts();
  store::Snapshot s;
  s.meta.run_id = run_id;
  s.meta.seq = seq;
  s.meta.gamma = 0.0;
  s.meta.phi = world.phi();
  s.meta.steps = static_cast<std::int64_t>(world.steps());
  s.meta.sim_time = static_cast<double>(world.steps()) * world.config().dt;
  s.meta.relax_time = relax.relax_time;
  s.meta.n_particles = static_cast<std::int64_t>(p.size());
  s.meta.n_contacts = static_cast<std::int64_t>(contacts.size());
  s.meta.n_rattlers = dem::load_bearing(world, config.min_contacts()).n_rattlers;
  s.meta.flags = relax.capped ? store::kFlagRelaxCapped : 0;
  s.meta.box_width = world.side();
  s.meta.box_height = world.side();
  s.meta.pressure = world.stress().pressure();
  s.meta.z = dem::mean_contact_number(contacts, p.size());
  s.particles = app::particle_rows(p);
  s.contacts = app::contact_rows(contacts);
  return s;
}

/// Compression steps from phi_start to phi at the run's rate: the progress unit.
std::int64_t compression_steps(const Config& c, double phi) {
  const double strain = 0.5 * std::log(phi / c.phi_start);
  return static_cast<std::int64_t>(strain / (c.compression.rate * c.world.dt));
}

class Driver {
 public:
  Driver(const Config& config, store::Database& db, std::int64_t run_id)
      : c_(config), db_(db), run_id_(run_id), events_(schedule(config)) {}

  void run() {
    store::SnapshotStore snaps(db_);
    store::JammingStore jam(db_);
    const auto targets = c_.targets();
    const auto n_targets = static_cast<std::int64_t>(targets.size());
    phi_j_ = jam.phi_j(run_id_);

    // Restore the last snapshot, or make the dilute random start.
    std::int64_t seq = 0;
    double position = c_.phi_start;  // the last event already passed
    dem::PeriodicConfig wc = c_.world;
    wc.drag = 0.0;
    if (const auto last = snaps.last(run_id_)) {
      seq = last->meta.seq;
      if (seq < 1 || seq > n_targets)
        runtime_error("run {}: stored snapshot seq {} is not one of its {} requested phi", run_id_,
                      seq, n_targets);
      position = targets[static_cast<std::size_t>(seq - 1)];
      world_.emplace(wc, app::particles_from_rows(last->particles, dem::kUnitDensity),
                     last->meta.box_width, true);
      world_->restore_springs(app::contacts_from_rows(last->contacts));
      world_->set_steps(static_cast<std::uint64_t>(last->meta.steps));
      if (!c_.quiet)
        fmt::print(stderr, "run {}: resuming after snapshot {} of {} (phi {})\n", run_id_, seq,
                   n_targets, position);
    } else {
      dem::BidisperseParams start;
      start.n = static_cast<int>(c_.n);
      start.ratio = c_.ratio;
      start.phi_start = c_.phi_start;
      start.seed = c_.seed;
      auto state = dem::random_periodic(start);
      world_.emplace(wc, std::move(state.particles), state.side);
    }
    // The highest grid phi found unjammed so far: the lower end of the bracket for phi_J.
    phi_lo_ = c_.phi_start;
    for (const auto& p : jam.list(run_id_))
      if (p.kind == "grid" && !p.jammed && p.phi <= position) phi_lo_ = std::max(phi_lo_, p.phi);

    const double phi_end = phi_j_ ? targets.back() : c_.phi_max;
    app::Progress progress("compression-steps", compression_steps(c_, position),
                           compression_steps(c_, phi_end), c_.progress_every, c_.quiet);
    const auto report = [&](double phi) {
      progress.update(compression_steps(c_, phi),
                      fmt::format("phi {:.4f}  P {:.3g}", phi, world_->stress().pressure()));
    };

    for (const Event& e : events_) {
      if (e.phi <= position) continue;
      if (seq == n_targets && phi_j_) break;  // every snapshot stored, phi_J known
      dem::change_phi(*world_, e.phi, c_.compression.rate, report);
      if (!e.snapshot) {
        if (!phi_j_) {
          probe_grid(e.phi, jam);
          if (phi_j_) progress.set_total(compression_steps(c_, std::max(targets.back(), e.phi)));
        }
        continue;
      }
      dem::RelaxOutcome relax;
      if (c_.mode == "relaxed") relax = dem::relax(*world_, c_.compression.relax);
      ++seq;
      if (relax.capped)
        fmt::print(stderr,
                   "compress: warning: snapshot {} (phi {}) did not relax within --max-relax {} "
                   "(stored with flags = 1)\n",
                   seq, e.phi, c_.compression.relax.max_relax);
      const auto snap = make_snapshot(*world_, c_, run_id_, seq, relax);
      snaps.write(snap);
      if (!c_.quiet)
        fmt::print(stderr, "snapshot {}: phi {:.4f}  P {:.4g}  Z {:.3f}  rattlers {}\n", seq,
                   snap.meta.phi, *snap.meta.pressure, *snap.meta.z, snap.meta.n_rattlers);
    }
    store::RunStore(db_).mark_finished(run_id_);
    if (c_.quiet) return;
    if (phi_j_) {
      fmt::print(stderr, "run {}: finished, {} snapshots in '{}'; phi_J = {:.5f}\n", run_id_, seq,
                 c_.db, *phi_j_);
    } else {
      fmt::print(stderr,
                 "run {}: finished, {} snapshots in '{}'; no jamming found up to phi {} "
                 "(phi_J not stored)\n",
                 run_id_, seq, c_.db, c_.phi_max);
    }
  }

 private:
  /// Tests a copy of the packing at a grid point; at the first jammed one, narrows the bracket
  /// and stores phi_J with the probes in one transaction.
  void probe_grid(double phi, store::JammingStore& jam) {
    dem::PeriodicWorld copy = *world_;
    const dem::Probe p = dem::relax_and_test(copy, c_.compression);
    if (!c_.quiet)
      fmt::print(stderr, "probe phi {:.4f}: P {:.4g}  Z {:.3f}  backbone Z {:.3f}  {}\n", phi,
                 p.pressure, p.z, p.backbone.z, p.jammed ? "jammed" : "not jammed");
    if (!p.jammed) {
      jam.write(probe_row(run_id_, "grid", p));
      phi_lo_ = phi;
      return;
    }
    const dem::JammingPoint j = dem::bisect_jamming(std::move(copy), phi_lo_, phi, c_.compression);
    store::Transaction tx(db_);
    jam.write(probe_row(run_id_, "grid", p));
    for (const auto& b : j.probes) jam.write(probe_row(run_id_, "bisect", b));
    jam.set_phi_j(run_id_, j.phi_j());
    tx.commit();
    phi_j_ = j.phi_j();
    if (!c_.quiet)
      fmt::print(stderr, "run {}: phi_J = {:.5f} (unjammed at {:.5f}, jammed at {:.5f})\n", run_id_,
                 j.phi_j(), j.phi_lo, j.phi_hi);
  }

  const Config& c_;
  store::Database& db_;
  std::int64_t run_id_;
  std::vector<Event> events_;
  std::optional<dem::PeriodicWorld> world_;
  std::optional<double> phi_j_;
  double phi_lo_ = 0.0;
};

/// {"run_id", "phi_j" (null if no jamming was found), "snapshots": [{"snapshot_id", "seq",
/// "phi", "pressure", "z", "n_rattlers"}, ...]}, read back from the database.
std::string run_json(store::Database& db, std::int64_t run_id) {
  std::string out = fmt::format("{{\"run_id\": {}, \"phi_j\": {}, \"snapshots\": [", run_id,
                                app::json_number(store::JammingStore(db).phi_j(run_id)));
  const auto snapshots = store::SnapshotStore(db).list(run_id);
  for (std::size_t k = 0; k < snapshots.size(); ++k) {
    const store::SnapshotMeta& m = snapshots[k];
    fmt::format_to(std::back_inserter(out),
                   "{}\n  {{\"snapshot_id\": {}, \"seq\": {}, \"phi\": {}, \"pressure\": {}, "
                   "\"z\": {}, \"n_rattlers\": {}}}",
                   k == 0 ? "" : ",", m.snapshot_id, m.seq, app::json_number(m.phi),
                   app::json_number(m.pressure), app::json_number(m.z), m.n_rattlers);
  }
  return out + (snapshots.empty() ? "]}\n" : "\n]}\n");
}

/// Standard output, once the run is finished: its id alone, or with --json what it found.
int print_result(const Config& config, store::Database& db, std::int64_t run_id) {
  app::write_stdout(config.json ? run_json(db, run_id) : fmt::format("{}\n", run_id));
  return 0;
}

}  // namespace

int run(Config config) {
  config.validate();
  // Only a command that may start a new run creates the database (--resume names a run).
  store::Database db = app::open_run_database(
      config.db,
      config.resume ? std::optional(fmt::format("--resume {}", *config.resume)) : std::nullopt);
  store::RunStore runs(db);

  const auto chosen = app::choose_run(runs, "compress", config);
  std::int64_t run_id = chosen.run_id;
  if (chosen.finished) return print_result(config, db, run_id);
  const bool created = run_id == 0;
  if (!created) {
    db.require_intact();  // before the claim, the first write
    // Finished meanwhile by the process that owned it: nothing to do. Otherwise the driver reads
    // the run's stored states after the claim, when no other process writes them.
    if (!runs.claim(run_id)) return print_result(config, db, run_id);
  } else {
    run_id = runs.create("compress", static_cast<std::int64_t>(config.seed),
                         provenance::code_version(), to_params(config), app::this_model());
    if (!config.quiet)
      fmt::print(stderr, "run {}: compress N = {}, ratio {}, mu {}, phi {} ({}), seed {}\n", run_id,
                 config.n, config.ratio, config.world.contact.mu, config.phi, config.mode,
                 config.seed);
  }
  return app::remove_empty_run_on_failure(runs, run_id, created, [&] {
    Driver(config, db, run_id).run();
    return print_result(config, db, run_id);
  });
}

}  // namespace gn::compress
