// Analyses and metric rows: exact round trips, pending snapshots, atomic batches, cascades,
// migration of a version-1 database, of a version-2 database holding analyses, and of a
// version-3 one holding Sigma of the old sign.
#include "gn/store/metric_store.hpp"

#include <gtest/gtest.h>
#include <sqlite3.h>

#include <fstream>
#include <iterator>

#include "gn/core/error.hpp"
#include "gn/store/run_store.hpp"
#include "gn/store/snapshot_store.hpp"
#include "temp_dir.hpp"

namespace gn::store {
namespace {

using gn::test::TempDir;

std::int64_t add_snapshot(Database& db, std::int64_t run, std::int64_t seq) {
  Snapshot s;
  s.meta.run_id = run;
  s.meta.seq = seq;
  s.meta.n_particles = 1;
  s.meta.box_width = 3.0;
  s.particles = {{0, 1.0, 0.5, 0.5, 0, 0, 0, 0, 0, 0, 0}};
  return SnapshotStore(db).write(s);
}

SnapshotMetrics sample_metrics(std::int64_t snapshot, std::int64_t analysis) {
  SnapshotMetrics m;
  m.snapshot_id = snapshot;
  m.analysis_id = analysis;
  const double third = 1.0 / 3.0;
  // Last, the order: of the slab and, over the bed, a psi6 without a crystalline fraction (a
  // value and a NULL must both come back as they were).
  m.network = {7,
               12,
               24.0 / 7.0,
               1,
               7,
               30,
               21,
               30.0 / 21.0,
               2,
               1.5,
               -9.0 + third,
               1e-17,
               -2e-17,
               -10.5,
               -19.5 + third,
               0.9 - third / 10,
               5.0 / 7.0,
               0.1 + third / 100,
               {}};
  m.polygons = {
      {kContactNetworkFstar, 3, 6, 5.0 / 3.0}, {0.0, 3, 6, 5.0 / 3.0}, {0.5, 9, 1, third}};
  m.force_networks = {{0.0, 0.0, 12, 7, 7, 1, 30, 21, 30.0 / 21.0, 2},
                      {0.5, 0.75, 6, 7, 7, 1, 36, 21, 36.0 / 21.0, 2}};
  m.histogram = {{0, 0.0, 0.1, 0, 0.0}, {6, 0.6000000000000001, 0.7000000000000001, 6, 5.0}};
  return m;
}

TEST(MetricStore, RoundTripIsExact) {
  TempDir dir;
  Database db(dir.file("r.db"), OpenMode::ReadWrite);
  const auto run = RunStore(db).create("tapsim", 1, "test", {}, {});
  const auto snap = add_snapshot(db, run, 0);
  MetricStore store(db);
  const AnalysisRecord a = store.ensure_analysis("fstar=0,0.5", "v1", {});
  const SnapshotMetrics in = sample_metrics(snap, a.analysis_id);
  store.write({in});
  const auto out = store.read(snap, a.analysis_id);
  ASSERT_TRUE(out.has_value());
  // operator== compares every field; doubles must come back bit for bit.
  EXPECT_EQ(*out, in);
  EXPECT_FALSE(store.read(snap, a.analysis_id + 1).has_value());
}

TEST(MetricStore, AnalysesAreIdentifiedByTheirKey) {
  TempDir dir;
  Database db(dir.file("r.db"), OpenMode::ReadWrite);
  MetricStore store(db);
  const AnalysisRecord a = store.ensure_analysis("k=1", "v1", {});
  const AnalysisRecord again = store.ensure_analysis("k=1", "v2", {});
  const AnalysisRecord b = store.ensure_analysis("k=2", "v1", {});
  EXPECT_EQ(again.analysis_id, a.analysis_id);
  EXPECT_EQ(again.code_version, "v1");  // the existing record, not a new one
  EXPECT_NE(b.analysis_id, a.analysis_id);
  EXPECT_EQ(store.analyses().size(), 2u);
  ASSERT_TRUE(store.find_analysis("k=2", "").has_value());
  EXPECT_EQ(store.find_analysis("k=2", "")->analysis_id, b.analysis_id);
  EXPECT_FALSE(store.find_analysis("k=3", "").has_value());
}

TEST(MetricStore, PendingSnapshotsAreThoseWithoutMetricsOfThisAnalysis) {
  TempDir dir;
  Database db(dir.file("r.db"), OpenMode::ReadWrite);
  RunStore runs(db);
  const auto r1 = runs.create("tapsim", 1, "test", {{"gamma", "1"}}, {});
  const auto r2 = runs.create("tapsim", 2, "test", {{"gamma", "2"}}, {});
  const auto s10 = add_snapshot(db, r1, 0), s11 = add_snapshot(db, r1, 1);
  const auto s20 = add_snapshot(db, r2, 0);
  MetricStore store(db);
  const auto a = store.ensure_analysis("a", "v", {}).analysis_id;
  const auto b = store.ensure_analysis("b", "v", {}).analysis_id;
  store.write({sample_metrics(s11, a)});
  EXPECT_EQ(store.pending_snapshots(a, std::nullopt), (std::vector<std::int64_t>{s10, s20}));
  EXPECT_EQ(store.pending_snapshots(a, r1), (std::vector<std::int64_t>{s10}));
  EXPECT_EQ(store.pending_snapshots(b, r1), (std::vector<std::int64_t>{s10, s11}));
  EXPECT_EQ(store.pending_snapshots(b, r2), (std::vector<std::int64_t>{s20}));
}

TEST(MetricStore, AFailingBatchWritesNothing) {
  TempDir dir;
  Database db(dir.file("r.db"), OpenMode::ReadWrite);
  const auto run = RunStore(db).create("tapsim", 1, "test", {}, {});
  const auto s0 = add_snapshot(db, run, 0), s1 = add_snapshot(db, run, 1);
  MetricStore store(db);
  const auto a = store.ensure_analysis("a", "v", {}).analysis_id;
  store.write({sample_metrics(s1, a)});
  // s0 is new, the second row names no snapshot (a foreign-key failure): the whole batch is
  // rolled back.
  EXPECT_THROW(store.write({sample_metrics(s0, a), sample_metrics(s1 + 100, a)}), RuntimeError);
  EXPECT_FALSE(store.read(s0, a).has_value());
  EXPECT_EQ(store.pending_snapshots(a, std::nullopt), (std::vector<std::int64_t>{s0}));
}

TEST(MetricStore, ASnapshotStoredByAnotherWriterIsSkipped) {
  TempDir dir;
  Database db(dir.file("r.db"), OpenMode::ReadWrite);
  const auto run = RunStore(db).create("tapsim", 1, "test", {}, {});
  const auto s0 = add_snapshot(db, run, 0), s1 = add_snapshot(db, run, 1);
  MetricStore store(db);
  const auto a = store.ensure_analysis("a", "v", {}).analysis_id;
  EXPECT_EQ(store.write({sample_metrics(s1, a)}), 1u);
  // As when two `netan analyze` with the same parameters overlap: s1 is already stored.
  EXPECT_EQ(store.write({sample_metrics(s0, a), sample_metrics(s1, a)}), 1u);
  EXPECT_TRUE(store.read(s0, a).has_value());
  EXPECT_TRUE(store.pending_snapshots(a, std::nullopt).empty());
}

std::int64_t count(Database& db, const char* table) {
  Statement st(db, std::string("SELECT count(*) FROM ") + table);
  st.step();
  return st.column_int(0);
}

TEST(MetricStore, DeletingASnapshotOrAnAnalysisDeletesItsMetrics) {
  TempDir dir;
  Database db(dir.file("r.db"), OpenMode::ReadWrite);
  const auto run = RunStore(db).create("tapsim", 1, "test", {}, {});
  const auto s0 = add_snapshot(db, run, 0), s1 = add_snapshot(db, run, 1);
  MetricStore store(db);
  const auto a = store.ensure_analysis("a", "v", {}).analysis_id;
  const auto b = store.ensure_analysis("b", "v", {}).analysis_id;
  store.write({sample_metrics(s0, a), sample_metrics(s1, a), sample_metrics(s0, b)});
  EXPECT_EQ(count(db, "polygon_counts"), 9);
  db.exec(fmt::format("DELETE FROM snapshots WHERE snapshot_id = {}", s1));
  EXPECT_EQ(count(db, "network_metrics"), 2);
  EXPECT_EQ(count(db, "polygon_counts"), 6);
  db.exec(fmt::format("DELETE FROM analyses WHERE analysis_id = {}", a));
  EXPECT_EQ(count(db, "network_metrics"), 1);
  EXPECT_EQ(count(db, "force_networks"), 2);
  EXPECT_EQ(count(db, "force_histograms"), 2);
  EXPECT_TRUE(store.read(s0, b).has_value());
}

TEST(MetricStore, CensusViewGroupsSizesEightAndMore) {
  TempDir dir;
  Database db(dir.file("r.db"), OpenMode::ReadWrite);
  const auto run = RunStore(db).create("tapsim", 1, "test", {}, {});
  const auto s0 = add_snapshot(db, run, 0);
  MetricStore store(db);
  const auto a = store.ensure_analysis("a", "v", {}).analysis_id;
  SnapshotMetrics m = sample_metrics(s0, a);
  m.polygons = {{kContactNetworkFstar, 3, 5, 1.0},
                {kContactNetworkFstar, 8, 2, 1.0},
                {kContactNetworkFstar, 11, 3, 1.0},
                {kContactNetworkFstar, 7, 4, 1.0}};
  store.write({m});
  Statement st(db, "SELECT n3, n4, n7, n8plus FROM polygon_census WHERE fstar = -1");
  ASSERT_TRUE(st.step());
  EXPECT_EQ(st.column_double(0), 5.0);
  EXPECT_EQ(st.column_double(1), 0.0);
  EXPECT_EQ(st.column_double(2), 4.0);
  EXPECT_EQ(st.column_double(3), 5.0);
}

TEST(MetricStore, AVersionOneDatabaseIsMigratedKeepingItsSnapshots) {
  TempDir dir;
  const std::string path = dir.file("v1.db");
  {
    // Build a version-1 database by hand from schemas/001_initial.sql.
    std::ifstream in(std::string(GN_SOURCE_DIR) + "/schemas/001_initial.sql");
    const std::string sql{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    ASSERT_FALSE(sql.empty());
    sqlite3* raw = nullptr;
    ASSERT_EQ(sqlite3_open(path.c_str(), &raw), SQLITE_OK);
    ASSERT_EQ(sqlite3_exec(raw, sql.c_str(), nullptr, nullptr, nullptr), SQLITE_OK);
    ASSERT_EQ(sqlite3_exec(raw,
                           fmt::format("PRAGMA application_id = {}; PRAGMA user_version = 1;"
                                       " INSERT INTO runs VALUES (1, 'tapsim', 'u', 1, 'v', 't',"
                                       " NULL, 'running', '', 'h', 1);"
                                       " INSERT INTO snapshots (run_id, seq, gamma, phi, sim_time,"
                                       " steps, relax_time, n_particles, n_contacts, n_rattlers,"
                                       " flags, box_width) VALUES (1, 0, 0, 0.8, 0, 0, 0, 0, 0, 0,"
                                       " 0, 3.0)",
                                       kApplicationId)
                               .c_str(),
                           nullptr, nullptr, nullptr),
              SQLITE_OK);
    sqlite3_close(raw);
  }
  {
    // Read-only opening refuses to migrate.
    EXPECT_THROW(Database(path, OpenMode::ReadOnly), UsageError);
  }
  Database db(path, OpenMode::ReadWrite);
  EXPECT_EQ(db.schema_version(), 10);
  MetricStore store(db);
  const auto a = store.ensure_analysis("a", "v", {}).analysis_id;
  // 006 rebuilds `runs`: the run's snapshot survives it, and cascades work again afterwards.
  EXPECT_EQ(store.pending_snapshots(a, std::nullopt), (std::vector<std::int64_t>{1}));
  const auto imported = RunStore(db).create("import", 0, "v", {}, {});
  EXPECT_EQ(RunStore(db).get(imported)->tool, "import");
  db.exec("DELETE FROM runs WHERE run_id = 1");
  EXPECT_EQ(store.pending_snapshots(a, std::nullopt), (std::vector<std::int64_t>{}));
}

/// Runs `sql` on a raw connection (no gn::store: no checks, no migration).
void exec_raw(sqlite3* raw, const std::string& sql) {
  char* error = nullptr;
  const int rc = sqlite3_exec(raw, sql.c_str(), nullptr, nullptr, &error);
  const std::string message = error ? error : "";
  sqlite3_free(error);
  ASSERT_EQ(rc, SQLITE_OK) << message << " in: " << sql;
}

std::string schema_file(const char* name) {
  std::ifstream in(std::string(GN_SOURCE_DIR) + "/schemas/" + name);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(MetricStore, AVersionTwoDatabaseIsMigratedKeepingItsAnalysesValueForValue) {
  TempDir dir;
  // The rows, written by this build's stores into a current database.
  const std::string current = dir.file("current.db");
  std::vector<SnapshotMetrics> written;
  std::int64_t analysis = 0;
  {
    Database db(current, OpenMode::ReadWrite);
    const auto run = RunStore(db).create("tapsim", 1, "test", {{"gamma", "4"}}, {});
    const auto s0 = add_snapshot(db, run, 0), s1 = add_snapshot(db, run, 1);
    MetricStore store(db);
    analysis = store.ensure_analysis("fstar=0,0.5", "v1", {}).analysis_id;
    written = {sample_metrics(s0, analysis), sample_metrics(s1, analysis)};
    written[1].network.mean_degree = 0.1 + 0.2;  // a value of every bit pattern, not a copy
    written[1].polygons.pop_back();
    store.write(written);
  }
  // A version-2 database (schemas 001 and 002 by hand) holding the same rows: every column
  // that version 2 has, copied value for value from the current database.
  const std::string path = dir.file("v2.db");
  {
    sqlite3* raw = nullptr;
    ASSERT_EQ(sqlite3_open(path.c_str(), &raw), SQLITE_OK);
    exec_raw(raw, schema_file("001_initial.sql"));
    exec_raw(raw, schema_file("002_network.sql"));
    exec_raw(raw,
             fmt::format("PRAGMA application_id = {}; PRAGMA user_version = 2;", kApplicationId));
    exec_raw(raw, fmt::format("ATTACH '{}' AS cur", current));
    for (const char* table :
         {"runs", "run_params", "snapshots", "particles", "contacts", "analyses", "network_metrics",
          "polygon_counts", "force_networks", "force_histograms"}) {
      sqlite3_stmt* st = nullptr;
      ASSERT_EQ(sqlite3_prepare_v2(raw,
                                   fmt::format("SELECT group_concat(name, ', ') FROM "
                                               "pragma_table_info('{}', 'main')",
                                               table)
                                       .c_str(),
                                   -1, &st, nullptr),
                SQLITE_OK);
      ASSERT_EQ(sqlite3_step(st), SQLITE_ROW);
      const std::string columns = reinterpret_cast<const char*>(sqlite3_column_text(st, 0));
      sqlite3_finalize(st);
      exec_raw(raw,
               fmt::format("INSERT INTO main.{0} ({1}) SELECT {1} FROM cur.{0}", table, columns));
    }
    exec_raw(raw, "DETACH cur");
    sqlite3_close(raw);
  }
  Database db(path, OpenMode::ReadWrite);
  EXPECT_GT(db.schema_version(), 2);
  MetricStore store(db);
  for (SnapshotMetrics m : written) {
    // Every field bit for bit, but Sigma: a version-2 database holds Sigma of the old sign, so
    // 005_sigma_sign.sql negates it (exact: a sign flip); and the order, which version 2 did not
    // have: NULL after the migration (010_order.sql), not 0.
    for (double* v : {&m.network.sigma_xx, &m.network.sigma_xy, &m.network.sigma_yx,
                      &m.network.sigma_yy, &m.network.sigma_trace})
      *v = -*v;
    for (std::optional<double>* v : {&m.network.psi6_slab, &m.network.crystalline_slab,
                                     &m.network.psi6_bed, &m.network.crystalline_bed})
      v->reset();
    const auto read = store.read(m.snapshot_id, analysis);
    ASSERT_TRUE(read.has_value()) << "snapshot " << m.snapshot_id;
    EXPECT_EQ(*read, m) << "snapshot " << m.snapshot_id;
  }
  ASSERT_EQ(store.analyses().size(), 1u);
  EXPECT_EQ(store.analyses()[0].params, "fstar=0,0.5");
  EXPECT_TRUE(store.pending_snapshots(analysis, std::nullopt).empty());
  // The census view over the migrated rows: only the first snapshot kept its 9-gon at 0.5.
  Statement st(db, "SELECT snapshot_id, n8plus FROM polygon_census WHERE fstar = 0.5");
  ASSERT_TRUE(st.step());
  EXPECT_EQ(st.column_int(0), written[0].snapshot_id);
  EXPECT_EQ(st.column_double(1), 1.0);
  EXPECT_FALSE(st.step());
}

TEST(MetricStore, AVersionThreeDatabaseGetsSigmaCompressionPositiveAndKeepsEverythingElse) {
  // Versions 2-3 stored Sigma negative under compression; 005_sigma_sign.sql negates the stored
  // rows. A version-3 database built by hand from schemas/001..003 with one analysed snapshot.
  TempDir dir;
  const std::string path = dir.file("v3.db");
  NetworkMetricsRow old;
  old.n_nodes = 7;
  old.n_edges = 12;
  old.mean_degree = 24.0 / 7.0;
  old.n_components = 1;
  old.giant_size = 7;
  old.sum_dist = 30;
  old.n_pairs = 21;
  old.mean_path = 30.0 / 21.0;
  old.diameter = 2;
  old.mean_fn = 1.5;
  old.sigma_xx = -10.25;
  old.sigma_xy = 0.125;
  old.sigma_yx = -0.5;
  old.sigma_yy = -9.25;
  old.sigma_trace = -19.5;
  {
    std::string sql;
    for (const char* f : {"001_initial.sql", "002_network.sql", "003_compress.sql"}) {
      std::ifstream in(std::string(GN_SOURCE_DIR) + "/schemas/" + f);
      sql.append(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
      ASSERT_FALSE(sql.empty()) << f;
    }
    sqlite3* raw = nullptr;
    ASSERT_EQ(sqlite3_open(path.c_str(), &raw), SQLITE_OK);
    ASSERT_EQ(sqlite3_exec(raw, sql.c_str(), nullptr, nullptr, nullptr), SQLITE_OK);
    const std::string rows = fmt::format(
        "PRAGMA application_id = {}; PRAGMA user_version = 3;"
        " INSERT INTO runs (run_id, tool, uuid, seed, code_version, created_at, status,"
        " params_key, host, pid) VALUES (1, 'tapsim', 'u', 1, 'v', 't', 'finished', '', 'h', 1);"
        " INSERT INTO snapshots (run_id, seq, gamma, phi, sim_time, steps, relax_time,"
        " n_particles, n_contacts, n_rattlers, flags, box_width) VALUES (1, 0, 0, 0.8, 0, 0, 0,"
        " 0, 0, 0, 0, 3.0);"
        " INSERT INTO analyses VALUES (1, 'a', 't', 'v');"
        " INSERT INTO network_metrics VALUES (1, 1, {}, {}, {}, {}, {}, {}, {}, {}, {}, {}, {}, {},"
        " {}, {}, {})",
        kApplicationId, old.n_nodes, old.n_edges, old.mean_degree, old.n_components, old.giant_size,
        old.sum_dist, old.n_pairs, old.mean_path, old.diameter, old.mean_fn, old.sigma_xx,
        old.sigma_xy, old.sigma_yx, old.sigma_yy, old.sigma_trace);
    ASSERT_EQ(sqlite3_exec(raw, rows.c_str(), nullptr, nullptr, nullptr), SQLITE_OK);
    sqlite3_close(raw);
  }
  Database db(path, OpenMode::ReadWrite);
  EXPECT_GE(db.schema_version(), 5);
  const auto m = MetricStore(db).read(1, 1);
  ASSERT_TRUE(m.has_value());
  NetworkMetricsRow expected = old;
  expected.sigma_xx = 10.25;
  expected.sigma_xy = -0.125;
  expected.sigma_yx = 0.5;
  expected.sigma_yy = 9.25;
  expected.sigma_trace = 19.5;
  EXPECT_EQ(m->network, expected);
  // Analysed before the order was stored (schema 010): NULL, never 0.
  EXPECT_FALSE(m->network.psi6_slab.has_value());
  EXPECT_FALSE(m->network.crystalline_bed.has_value());
}

}  // namespace
}  // namespace gn::store
