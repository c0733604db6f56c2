// Concurrent writers on one database: tapsim processes started together on a database that
// does not exist yet (different and equal parameters), and two netan analyze at once.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <memory>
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

TEST(Concurrency, IdenticalTapsimsStartTheRunOnce) {
  for (int rep = 0; rep < kRepetitions; ++rep) {
    TempDir dir;
    const std::string db = dir.file("new.db");
    const auto results = run_together({tapsim(db, "2"), tapsim(db, "2"), tapsim(db, "2")}, dir);
    int ok = 0;
    for (const auto& r : results) {
      // The one that starts the run finishes it; a twin either finds it being written (exit 1,
      // the environment) or, if it comes last, already finished (exit 0, nothing to do).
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
  ASSERT_EQ(test::run_process({GN_NETAN, "analyze", "--db", serial, "-q", "-j", "1"},
                                 dir.file("serial"))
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
