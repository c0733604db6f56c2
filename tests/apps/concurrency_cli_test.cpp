// Concurrent writers on one database: tapsim processes started together on a database that
// does not exist yet (different and equal parameters; each run's rows equal to the same run
// done alone), and two netan analyze at once.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <sqlite3.h>

#include <algorithm>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "gn/store/database.hpp"
#include "process.hpp"
#include "temp_dir.hpp"

namespace gn {
namespace {

using test::Process;
using test::TempDir;

/// Repetitions of each race: the creation race lost about one try in three before it was fixed.
constexpr int kRepetitions = 8;

std::vector<std::string> tapsim(const std::string& db, const std::string& gamma) {
  return {GN_TAPSIM, "--db",    db,    "--n",    "12", "--width",
          "3.39",    "--gamma", gamma, "--taps", "1",  "-q"};
}

std::int64_t scalar(const std::string& db, const std::string& sql) {
  store::Database d(db, store::OpenMode::ReadOnly);
  store::Statement st(d, sql);
  EXPECT_TRUE(st.step());
  return st.column_int(0);
}

/// Starts every command at once and waits for all of them.
std::vector<test::ProcessResult> run_together(const std::vector<std::vector<std::string>>& argv,
                                              const TempDir& dir) {
  std::vector<std::unique_ptr<Process>> running;
  for (std::size_t k = 0; k < argv.size(); ++k)
    running.push_back(std::make_unique<Process>(argv[k], dir.file(fmt::format("p{}", k))));
  std::vector<test::ProcessResult> results;
  for (auto& p : running) results.push_back(p->wait());
  return results;
}

TEST(Concurrency, TapsimsWithDifferentParametersCreatingOneDatabaseAllFinish) {
  for (int rep = 0; rep < kRepetitions; ++rep) {
    TempDir dir;
    const std::string db = dir.file("new.db");
    const auto results =
        run_together({tapsim(db, "1"), tapsim(db, "2"), tapsim(db, "3"), tapsim(db, "4")}, dir);
    for (const auto& r : results)
      EXPECT_EQ(r.exit_code, 0) << "repetition " << rep << ": " << r.err;
    EXPECT_EQ(scalar(db, "SELECT count(*) FROM runs WHERE status = 'finished'"), 4);
    EXPECT_EQ(scalar(db, "SELECT count(*) FROM snapshots"), 8);
    for (const auto& e : std::filesystem::directory_iterator(dir.file("")))  // no temporary left
      EXPECT_EQ(e.path().filename().string().find(".new-"), std::string::npos) << e.path();
  }
}

/// Every stored row of the tapsim run with parameter gamma = `gamma` in `db`: its parameters,
/// snapshots, grains, contacts and metric rows, each row as text with the database's ids
/// (run, snapshot, analysis) left out and its snapshot's seq in front, sorted; doubles in the
/// shortest form that reads back to the same bits, so equal texts mean equal values.
std::vector<std::string> run_rows(const std::string& db, const std::string& gamma) {
  sqlite3* d = nullptr;
  EXPECT_EQ(sqlite3_open_v2(db.c_str(), &d, SQLITE_OPEN_READONLY, nullptr), SQLITE_OK) << db;
  std::vector<std::string> rows;
  // The rows of `sql` (with ?1 the run's id, if `run` is given), tagged with `table`.
  auto add = [&](const std::string& table, const std::string& sql,
                 std::optional<std::int64_t> run) {
    sqlite3_stmt* st = nullptr;
    EXPECT_EQ(sqlite3_prepare_v2(d, sql.c_str(), -1, &st, nullptr), SQLITE_OK) << sqlite3_errmsg(d);
    if (run) sqlite3_bind_int64(st, 1, *run);
    if (!run) sqlite3_bind_text(st, 1, gamma.c_str(), -1, SQLITE_TRANSIENT);
    while (sqlite3_step(st) == SQLITE_ROW) {
      std::string row = table;
      for (int c = 0; c < sqlite3_column_count(st); ++c) {
        const std::string name = sqlite3_column_name(st, c);
        if (run && (name == "run_id" || name == "snapshot_id" || name == "analysis_id")) continue;
        switch (sqlite3_column_type(st, c)) {
          case SQLITE_INTEGER:
            row += fmt::format(" {}={}", name, sqlite3_column_int64(st, c));
            break;
          case SQLITE_FLOAT:
            row += fmt::format(" {}={}", name, sqlite3_column_double(st, c));
            break;
          case SQLITE_NULL:
            row += fmt::format(" {}=NULL", name);
            break;
          default:
            row += fmt::format(" {}='{}'", name,
                               reinterpret_cast<const char*>(sqlite3_column_text(st, c)));
        }
      }
      rows.push_back(std::move(row));
    }
    sqlite3_finalize(st);
  };
  add("run",
      "SELECT run_id FROM run_params WHERE name = 'gamma' AND value = ?1"
      " AND run_id IN (SELECT run_id FROM runs WHERE tool = 'tapsim')",
      std::nullopt);
  EXPECT_EQ(rows.size(), 1u) << "runs with gamma " << gamma << " in " << db;
  const std::int64_t run = rows.empty() ? 0 : std::stoll(rows[0].substr(rows[0].find('=') + 1));
  rows.clear();
  add("run_params", "SELECT name, value FROM run_params WHERE run_id = ?1", run);
  add("snapshots", "SELECT * FROM snapshots WHERE run_id = ?1", run);
  for (const char* table : {"particles", "contacts", "network_metrics", "polygon_counts",
                            "force_networks", "force_histograms"})
    add(table,
        fmt::format("SELECT s.seq, t.* FROM {} t JOIN snapshots s USING (snapshot_id)"
                    " WHERE s.run_id = ?1",
                    table),
        run);
  sqlite3_close(d);
  std::sort(rows.begin(), rows.end());
  return rows;
}

TEST(Concurrency, WritersOnADatabaseThatDoesNotExistYetStoreWhatEachStoresAlone) {
  // Each run alone, in its own database, analysed by one netan.
  const std::vector<std::string> gammas = {"1", "3"};
  TempDir alone;
  std::vector<std::vector<std::string>> expected;
  for (const std::string& gamma : gammas) {
    const std::string db = alone.file(fmt::format("g{}.db", gamma));
    ASSERT_EQ(test::run_process(tapsim(db, gamma), alone.file("t")).exit_code, 0);
    ASSERT_EQ(test::run_process({GN_NETAN, "analyze", "--db", db, "-q", "-j", "1"}, alone.file("a"))
                  .exit_code,
              0);
    expected.push_back(run_rows(db, gamma));
    ASSERT_GT(expected.back().size(), 100u);  // parameters, 2 snapshots, grains, contacts, metrics
  }
  for (int rep = 0; rep < kRepetitions; ++rep) {
    TempDir dir;
    const std::string db = dir.file("new.db");
    // Two tapsims create the database together, then two netan analyze share the work.
    bool all_done = true;
    for (const auto& r : run_together({tapsim(db, gammas[0]), tapsim(db, gammas[1])}, dir)) {
      EXPECT_EQ(r.exit_code, 0) << "repetition " << rep << ": " << r.err;
      all_done = all_done && r.exit_code == 0;
    }
    if (!all_done) continue;  // the next repetition is another try at the race
    const std::vector<std::string> analyze = {GN_NETAN, "analyze", "--db", db, "-q", "-j", "1"};
    for (const auto& r : run_together({analyze, analyze}, dir))
      EXPECT_EQ(r.exit_code, 0) << "repetition " << rep << ": " << r.err;
    EXPECT_EQ(scalar(db, "SELECT count(*) FROM runs"), 2) << "repetition " << rep;
    EXPECT_EQ(scalar(db, "SELECT count(*) FROM analyses"), 1) << "repetition " << rep;
    for (std::size_t k = 0; k < gammas.size(); ++k)
      EXPECT_TRUE(run_rows(db, gammas[k]) == expected[k])
          << "repetition " << rep << ": the run with gamma " << gammas[k]
          << " differs from the same run done alone";
  }
}

TEST(Concurrency, IdenticalTapsimsStartTheRunOnce) {
  for (int rep = 0; rep < kRepetitions; ++rep) {
    TempDir dir;
    const std::string db = dir.file("new.db");
    const auto results = run_together({tapsim(db, "2"), tapsim(db, "2"), tapsim(db, "2")}, dir);
    int ok = 0;
    for (const auto& r : results) {
      // The one that starts the run finishes it; a twin either finds it being written (exit 1,
      // the environment) or already finished (exit 0, nothing to do), also when the run ends
      // between the twin's choice of it and its claim (once, under load, the twin took the run
      // over then and stored its snapshots a second time: a UNIQUE failure).
      if (r.exit_code == 0) {
        ++ok;
      } else {
        EXPECT_EQ(r.exit_code, 1) << r.err;
        EXPECT_TRUE(r.err.find("meanwhile") != std::string::npos ||
                    r.err.find("still being written") != std::string::npos)
            << r.err;
      }
    }
    EXPECT_GE(ok, 1) << "repetition " << rep;
    EXPECT_EQ(scalar(db, "SELECT count(*) FROM runs"), 1) << "repetition " << rep;
    EXPECT_EQ(scalar(db, "SELECT count(*) FROM runs WHERE status = 'finished'"), 1);
    EXPECT_EQ(scalar(db, "SELECT count(*) FROM snapshots"), 2);
  }
}

TEST(Concurrency, TwoIdenticalAnalysesAtOnceBothSucceedWithCompleteTables) {
  TempDir dir;
  const std::string db = dir.file("bed.db");
  ASSERT_EQ(test::run_process({GN_TAPSIM, "--db", db, "--n", "16", "--width", "4.39", "--gamma",
                               "3", "--taps", "12", "-q"},
                              dir.file("bed"))
                .exit_code,
            0);
  const std::string serial = dir.file("serial.db");
  std::filesystem::copy_file(db, serial);
  ASSERT_EQ(
      test::run_process({GN_NETAN, "analyze", "--db", serial, "-q", "-j", "1"}, dir.file("serial"))
          .exit_code,
      0);
  for (int rep = 0; rep < kRepetitions / 2; ++rep) {
    const std::string racy = dir.file(fmt::format("racy{}.db", rep));
    std::filesystem::copy_file(db, racy);
    const std::vector<std::string> analyze = {GN_NETAN, "analyze", "--db", racy, "-q", "-j", "1"};
    const auto results = run_together({analyze, analyze}, dir);
    for (const auto& r : results) EXPECT_EQ(r.exit_code, 0) << r.err;
    // The same rows as one analysis alone: one per snapshot, nothing twice, nothing missing.
    for (const char* table :
         {"network_metrics", "polygon_counts", "force_networks", "force_histograms"}) {
      const std::string count = fmt::format("SELECT count(*) FROM {}", table);
      EXPECT_EQ(scalar(racy, count), scalar(serial, count)) << table;
    }
    EXPECT_EQ(scalar(racy, "SELECT count(*) FROM analyses"), 1);
    EXPECT_EQ(scalar(racy, "SELECT count(*) FROM network_metrics"),
              scalar(racy, "SELECT count(*) FROM snapshots"));
  }
}

}  // namespace
}  // namespace gn
