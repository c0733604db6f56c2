// Shard databases for the merge tests: synthetic runs, snapshots and metrics written through
// gn::store, and an id-free dump of a database to compare merged and source rows.
#pragma once

#include <fmt/format.h>
#include <sqlite3.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "gn/store/database.hpp"
#include "gn/store/metric_store.hpp"
#include "gn/store/run_store.hpp"
#include "gn/store/snapshot_store.hpp"

namespace gn::test {

/// A snapshot whose every value depends on (salt, seq, index), with inexact doubles.
inline store::Snapshot synthetic_snapshot(std::int64_t run_id, std::int64_t seq, double salt,
                                          int n_particles = 6) {
  store::Snapshot s;
  s.meta.run_id = run_id;
  s.meta.seq = seq;
  const double q = static_cast<double>(seq);
  s.meta.gamma = salt;
  s.meta.phi = 0.8 + 1e-3 * q / 3.0 + salt * 1e-7;
  s.meta.sim_time = 0.1 * q;
  s.meta.steps = 1000 * seq;
  s.meta.relax_time = 1.0 / (q + 3.0);
  s.meta.n_particles = n_particles;
  s.meta.n_contacts = n_particles - 1;
  s.meta.box_width = 6.39;
  s.meta.column_height = 2.0 + salt;
  for (int k = 0; k < n_particles; ++k) {
    const double u = salt + q / 7.0 + k / 11.0;
    s.particles.push_back({k, u, u / 3.0, 0.5, u * 1e-3, -u / 13.0, u / 17.0, 1e-9 * u, u / 19.0,
                           -u / 23.0, u * 1e-12});
  }
  for (int k = 0; k + 1 < n_particles; ++k) {
    const double u = salt + q / 5.0 + k / 3.0;
    s.contacts.push_back({k, k + 1, u, -u / 7.0, 1e-7 * u, u / 9.0, u / 11.0});
  }
  return s;
}

/// The identities of the code the synthetic rows are made with, unless a test names others.
inline const store::CodeIdentity kFixtureModel = {"dem-00000000000f", "0123456789ab"};
inline const store::CodeIdentity kFixtureAnalysis = {"net-00000000000f", "0123456789ab"};

/// A run of `taps` + 1 snapshots (seq 0..taps); finished unless `finish` is false.
inline std::int64_t synthetic_run(store::Database& db, double gamma, int taps,
                                  std::int64_t init_run = 0, bool finish = true,
                                  int n_particles = 6,
                                  const store::CodeIdentity& model = kFixtureModel) {
  store::Params params = {{"gamma", std::to_string(gamma)}, {"taps", std::to_string(taps)}};
  if (init_run != 0) params["init-run"] = std::to_string(init_run);
  const auto run = store::RunStore(db).create("tapsim", 1, "test", params, model);
  store::SnapshotStore snaps(db);
  for (int seq = 0; seq <= taps; ++seq) {
    const auto s = synthetic_snapshot(run, seq, gamma, n_particles);
    if (seq == taps && finish)
      snaps.write_final(s);
    else
      snaps.write(s);
  }
  return run;
}

/// Metric rows of every snapshot of `run` under the analysis with key `params`.
inline void synthetic_metrics(store::Database& db, std::int64_t run, const std::string& params,
                              const store::CodeIdentity& code = kFixtureAnalysis) {
  store::MetricStore metrics(db);
  const auto analysis = metrics.ensure_analysis(params, "test", code).analysis_id;
  std::vector<store::SnapshotMetrics> batch;
  for (const auto& meta : store::SnapshotStore(db).list(run)) {
    store::SnapshotMetrics m;
    m.snapshot_id = meta.snapshot_id;
    m.analysis_id = analysis;
    m.network.n_nodes = 6;
    m.network.n_edges = 5;
    m.network.mean_degree = 5.0 / 3.0;
    m.network.mean_fn = meta.phi / 3.0;
    m.network.psi6_slab = meta.phi / 2.0;  // and crystalline_slab NULL: a merge copies both
    m.network.psi6_bed = meta.phi / 5.0;
    m.polygons = {{-1.0, 3, 2, meta.phi / 7.0}};
    m.force_networks = {{0.0, 0.1, 5, 6, 6, 1, 35, 15, 7.0 / 3.0, 5}};
    m.histogram = {{0, 0.0, 0.1, 5, 10.0}};
    batch.push_back(m);
  }
  metrics.write(batch);
}

/// A copy of a whole database file (its WAL checkpointed first).
inline void copy_database(const std::string& from, const std::string& to) {
  {
    store::Database db(from, store::OpenMode::ReadWrite);
    db.exec("PRAGMA wal_checkpoint(TRUNCATE)");
  }
  std::filesystem::copy_file(from, to, std::filesystem::copy_options::overwrite_existing);
}

/// Every row of every table with ids replaced by what identifies the row across databases (run
/// uuid, snapshot seq, analysis parameters; init-run by the uuid it names), values exact;
/// runs.params_key is left out (derived from run_params). Sorted.
inline std::vector<std::string> id_free_rows(const std::string& path) {
  store::Database db(path, store::OpenMode::ReadOnly);
  const char* snap = " JOIN snapshots s USING (snapshot_id) JOIN runs r ON r.run_id = s.run_id";
  const std::string queries[] = {
      "SELECT 'runs', x.* FROM runs x",
      "SELECT 'run_params', r.uuid, x.name, CASE WHEN x.name = 'init-run' THEN (SELECT uuid "
      "FROM runs WHERE run_id = CAST(x.value AS INTEGER)) ELSE x.value END FROM run_params x "
      "JOIN runs r USING (run_id)",
      "SELECT 'jamming_probes', r.uuid, x.* FROM jamming_probes x JOIN runs r USING (run_id)",
      "SELECT 'sweep_runs', r.uuid, x.* FROM sweep_runs x JOIN runs r USING (run_id)",
      "SELECT 'snapshots', r.uuid, x.* FROM snapshots x JOIN runs r USING (run_id)",
      std::string("SELECT 'particles', r.uuid, s.seq, x.* FROM particles x") + snap,
      std::string("SELECT 'contacts', r.uuid, s.seq, x.* FROM contacts x") + snap,
      "SELECT 'analyses', x.* FROM analyses x",
  };
  std::vector<std::string> rows;
  auto collect = [&](const std::string& sql) {
    sqlite3_stmt* st = nullptr;
    if (sqlite3_prepare_v2(db.handle(), sql.c_str(), -1, &st, nullptr) != SQLITE_OK)
      throw std::runtime_error(sqlite3_errmsg(db.handle()));
    while (sqlite3_step(st) == SQLITE_ROW) {
      std::string row;
      for (int c = 0; c < sqlite3_column_count(st); ++c) {
        const std::string name = sqlite3_column_name(st, c);
        if (name == "run_id" || name == "snapshot_id" || name == "analysis_id" ||
            name == "params_key")
          continue;
        switch (sqlite3_column_type(st, c)) {
          case SQLITE_INTEGER:
            row += fmt::format("{}", sqlite3_column_int64(st, c));
            break;
          case SQLITE_FLOAT:
            row += fmt::format("{}", sqlite3_column_double(st, c));
            break;
          case SQLITE_NULL:
            row += "NULL";
            break;
          default:
            row += reinterpret_cast<const char*>(sqlite3_column_text(st, c));
        }
        row += '|';
      }
      rows.push_back(row);
    }
    sqlite3_finalize(st);
  };
  for (const auto& q : queries) collect(q);
  for (const char* t : {"network_metrics", "polygon_counts", "force_networks", "force_histograms"})
    collect(
        fmt::format("SELECT '{}', r.uuid, s.seq, a.params, x.* FROM {} x{} JOIN analyses a "
                    "ON a.analysis_id = x.analysis_id",
                    t, t, snap));
  std::sort(rows.begin(), rows.end());
  return rows;
}

/// The sorted union of the id-free rows of several databases.
inline std::vector<std::string> union_of(const std::vector<std::string>& paths) {
  std::set<std::string> all;
  for (const auto& p : paths)
    for (auto& r : id_free_rows(p)) all.insert(std::move(r));
  return {all.begin(), all.end()};
}

}  // namespace gn::test
