// tapsim as a user runs it: bad input, resume after a kill, finished runs, concurrent writers.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <thread>

#include "gn/store/database.hpp"
#include "gn/store/run_store.hpp"
#include "gn/store/snapshot_store.hpp"
#include "db_dump.hpp"
#include "process.hpp"
#include "temp_dir.hpp"

namespace gn {
namespace {

using testing::dump;
using testing::expect_identical;
using testing::Process;
using testing::stored_snapshots;
using testing::run_process;

using gn::testing::TempDir;

std::string bytes_of(const std::string& path) { return gn::testing::read_bytes(path); }

/// A small, fast bed: 24 grains in a 4.39 d wide box.
std::vector<std::string> tapsim(const std::string& db, std::vector<std::string> extra) {
  std::vector<std::string> argv = {GN_TAPSIM, "--db", db, "--n", "24", "--width", "4.39", "-q"};
  argv.insert(argv.end(), extra.begin(), extra.end());
  return argv;
}

int count_lines(const std::string& s) {
  return static_cast<int>(std::count(s.begin(), s.end(), '\n'));
}

struct BadInput {
  std::vector<std::string> args;
  std::string mentions;  ///< the message must name the offending value or option
};

void PrintTo(const BadInput& b, std::ostream* os) {
  for (const auto& a : b.args) *os << a << ' ';
}

class TapsimBadInput : public ::testing::TestWithParam<BadInput> {};

TEST_P(TapsimBadInput, ExitsTwoWithOneLineAndLeavesTheDatabaseUnchanged) {
  TempDir dir;
  const std::string db = dir.file("r.db");
  // An existing database with one finished run: its bytes must not change.
  ASSERT_EQ(run_process(tapsim(db, {"--gamma", "1", "--taps", "1"}), dir.file("setup")).exit_code,
            0);
  const std::string before = bytes_of(db);
  std::vector<std::string> args = {GN_TAPSIM, "--db", db};
  args.insert(args.end(), GetParam().args.begin(), GetParam().args.end());
  const auto r = run_process(args, dir.file("bad"));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(count_lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find(GetParam().mentions), std::string::npos) << r.err;
  EXPECT_EQ(bytes_of(db), before);
}

INSTANTIATE_TEST_SUITE_P(
    Cases, TapsimBadInput,
    ::testing::Values(BadInput{{"--gamma", "4", "--bogus", "1"}, "bogus"},
                      BadInput{{"--gamma", "4", "--n", "0"}, "--n"},
                      BadInput{{"--gamma", "4", "--n", "-5"}, "-5"},
                      BadInput{{"--gamma", "-1"}, "--gamma"},
                      BadInput{{"--gamma", "4", "--width", "0.9"}, "0.9"},
                      BadInput{{"--gamma", "4", "--taps", "-1"}, "--taps"},
                      BadInput{{"--gamma", "four"}, "gamma"},
                      BadInput{{"--gamma", "4", "--dt", "0"}, "--dt"},
                      BadInput{{"--gamma", "4", "--polydispersity", "0.5"}, "--polydispersity"},
                      BadInput{{"--gamma", "4", "--polydispersity", "0.2", "--width", "1.1"},
                               "1.1"},
                      BadInput{{"--gamma", "2", "--init-run", "-1"}, "--init-run must be"},
                      BadInput{{"--gamma", "2", "--init-run", "9"}, "no tapsim run 9"},
                      // run 1 has 24 grains in a 4.39 d box
                      BadInput{{"--gamma", "2", "--init-run", "1"}, "N = 24"}));

TEST(Tapsim, RefusesFilesThatAreNotItsDatabaseWithoutTouchingThem) {
  TempDir dir;
  const std::string text = dir.file("notes.csv");
  std::ofstream(text) << "id,x,y,r\n0,1,2,0.5\n";
  const std::string newer = dir.file("newer.db");
  {
    store::Database db(newer, store::OpenMode::ReadWrite);
    db.exec("PRAGMA user_version = 99");
    db.exec("PRAGMA wal_checkpoint(TRUNCATE)");
  }
  for (const auto& path : {text, newer}) {
    const std::string before = bytes_of(path);
    const auto r = run_process({GN_TAPSIM, "--db", path, "--gamma", "1", "--taps", "1", "-q"},
                               dir.file("run"));
    EXPECT_EQ(r.exit_code, 2) << path << ": " << r.err;
    EXPECT_EQ(count_lines(r.err), 1) << r.err;
    EXPECT_NE(r.err.find(path), std::string::npos) << r.err;
    EXPECT_EQ(bytes_of(path), before) << path;
  }
}

TEST(Tapsim, BadInputDoesNotCreateADatabase) {
  TempDir dir;
  const std::string db = dir.file("absent.db");
  const auto r = run_process({GN_TAPSIM, "--db", db, "--gamma", "-2"}, dir.file("run"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_FALSE(std::filesystem::exists(db));
}

TEST(Tapsim, HelpAndVersionExitZero) {
  TempDir dir;
  const auto help = run_process({GN_TAPSIM, "--help"}, dir.file("help"));
  EXPECT_EQ(help.exit_code, 0);
  for (const char* option : {"--gamma", "--taps", "--stable-steps", "--v-tol", "--max-relax"})
    EXPECT_NE(help.out.find(option), std::string::npos) << option;
  const auto version = run_process({GN_TAPSIM, "--version"}, dir.file("version"));
  EXPECT_EQ(version.exit_code, 0);
  EXPECT_EQ(version.out.rfind("tapsim ", 0), 0u) << version.out;
}

TEST(Tapsim, ResumeAfterAKillReproducesTheUninterruptedRunExactly) {
  TempDir dir;
  const std::vector<std::string> params = {"--gamma", "4", "--taps", "30", "--seed", "5"};
  const std::string whole = dir.file("whole.db");
  ASSERT_EQ(run_process(tapsim(whole, params), dir.file("whole")).exit_code, 0);

  const std::string cut = dir.file("cut.db");
  {
    Process p(tapsim(cut, params), dir.file("cut1"));
    // Kill it (SIGKILL: no clean-up) once a few taps are stored, mid-run.
    while (p.running() && stored_snapshots(cut) < 8)
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    ASSERT_TRUE(p.running()) << "the run finished before it could be killed";
    p.kill_hard();
    p.wait();
  }
  const auto stored = stored_snapshots(cut);
  EXPECT_GE(stored, 8);
  EXPECT_LT(stored, 31);
  const auto resumed = run_process(tapsim(cut, params), dir.file("cut2"));
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_EQ(resumed.out, "1\n");  // the run id alone
  EXPECT_EQ(resumed.err, "");     // -q: no messages
  expect_identical(dump(whole), dump(cut));

  // The finished run is reported and not redone.
  const std::string before = bytes_of(cut);
  const auto again = run_process(tapsim(cut, params), dir.file("cut3"));
  EXPECT_EQ(again.exit_code, 0);
  EXPECT_EQ(again.out, "1\n");
  EXPECT_EQ(stored_snapshots(cut), 31);
}

TEST(Tapsim, ExplicitResumeUsesTheStoredParameters) {
  TempDir dir;
  const std::string whole = dir.file("whole.db");
  ASSERT_EQ(run_process(tapsim(whole, {"--gamma", "2", "--taps", "20"}), dir.file("a")).exit_code,
            0);
  const std::string cut = dir.file("cut.db");
  {
    Process p(tapsim(cut, {"--gamma", "2", "--taps", "20"}), dir.file("b"));
    while (p.running() && stored_snapshots(cut) < 4)
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    ASSERT_TRUE(p.running());
    p.kill_hard();
    p.wait();
  }
  // --resume 1 with no other parameters: Gamma, N, width and taps come from run_params.
  const auto r = run_process({GN_TAPSIM, "--db", cut, "--resume", "1", "-q"}, dir.file("c"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  expect_identical(dump(whole), dump(cut));
  const auto missing = run_process({GN_TAPSIM, "--db", cut, "--resume", "9"}, dir.file("d"));
  EXPECT_EQ(missing.exit_code, 2);
}

TEST(Tapsim, TwoProcessesWritingOneDatabaseBothFinish) {
  TempDir dir;
  const std::string db = dir.file("shared.db");
  Process a(tapsim(db, {"--gamma", "1", "--taps", "25"}), dir.file("a"));
  Process b(tapsim(db, {"--gamma", "8", "--taps", "25"}), dir.file("b"));
  const auto ra = a.wait();
  const auto rb = b.wait();
  EXPECT_EQ(ra.exit_code, 0) << ra.err;
  EXPECT_EQ(rb.exit_code, 0) << rb.err;
  store::Database check(db, store::OpenMode::ReadOnly);
  store::Statement st(check,
                      "SELECT r.status, count(s.snapshot_id) FROM runs r JOIN snapshots s"
                      " USING (run_id) GROUP BY r.run_id ORDER BY r.run_id");
  int runs = 0;
  while (st.step()) {
    ++runs;
    EXPECT_EQ(st.column_text(0), "finished");
    EXPECT_EQ(st.column_int(1), 26);
  }
  EXPECT_EQ(runs, 2);
}

TEST(Tapsim, PolydisperseRunStoresItsRadiiAndTheParameterOnlyWhenSet) {
  TempDir dir;
  const std::string db = dir.file("poly.db");
  ASSERT_EQ(run_process(tapsim(db, {"--gamma", "2", "--taps", "1"}), dir.file("a")).exit_code, 0);
  const auto r = run_process(tapsim(db, {"--gamma", "2", "--taps", "1", "--polydispersity", "0.1"}),
                             dir.file("b"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "2\n");  // a different run from run 1
  store::Database check(db, store::OpenMode::ReadOnly);
  store::Statement param(check, "SELECT run_id, value FROM run_params WHERE name = 'polydispersity'");
  ASSERT_TRUE(param.step());
  EXPECT_EQ(param.column_int(0), 2);
  EXPECT_EQ(param.column_text(1), "0.1");
  EXPECT_FALSE(param.step());  // run 1 (monosized) does not store it
  store::Statement radii(check,
                         "SELECT min(r), max(r), count(DISTINCT r) FROM particles p JOIN snapshots s "
                         "ON p.snapshot_id = s.snapshot_id WHERE s.run_id = ?");
  radii.bind(1, std::int64_t{2});
  ASSERT_TRUE(radii.step());
  EXPECT_GE(radii.column_double(0), 0.45);
  EXPECT_LE(radii.column_double(1), 0.55);
  EXPECT_EQ(radii.column_int(2), 24);
  radii.reset();
  radii.bind(1, std::int64_t{1});
  ASSERT_TRUE(radii.step());
  EXPECT_EQ(radii.column_double(0), 0.5);
  EXPECT_EQ(radii.column_double(1), 0.5);
}

TEST(Tapsim, InitRunStartsFromTheLastSnapshotOfAnotherRunAndStoresIt) {
  TempDir dir;
  const std::string db = dir.file("chain.db");
  ASSERT_EQ(run_process(tapsim(db, {"--gamma", "8", "--taps", "4"}), dir.file("a")).exit_code, 0);
  const auto r =
      run_process(tapsim(db, {"--gamma", "2", "--taps", "3", "--init-run", "1"}), dir.file("b"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "2\n");
  store::Database check(db, store::OpenMode::ReadOnly);
  store::Statement param(check,
                         "SELECT value FROM run_params WHERE run_id = 2 AND name = 'init-run'");
  ASSERT_TRUE(param.step());
  EXPECT_EQ(param.column_text(0), "1");
  // A run from a deposit does not store the parameter (so runs of earlier versions resume).
  store::Statement none(check, "SELECT count(*) FROM run_params WHERE name = 'init-run'");
  none.step();
  EXPECT_EQ(none.column_int(0), 1);
  // Snapshot 0 of run 2 is the last snapshot of run 1, grain for grain and contact for contact.
  store::SnapshotStore snaps(check);
  const auto from = snaps.last(1);
  const auto start = snaps.read(snaps.list(2).front().snapshot_id);
  ASSERT_TRUE(from);
  EXPECT_EQ(from->meta.seq, 4);
  EXPECT_EQ(start.meta.seq, 0);
  EXPECT_EQ(start.meta.phi, from->meta.phi);
  EXPECT_EQ(start.meta.steps, 0);
  ASSERT_EQ(start.particles.size(), from->particles.size());
  for (std::size_t k = 0; k < start.particles.size(); ++k) {
    EXPECT_EQ(start.particles[k].x, from->particles[k].x);
    EXPECT_EQ(start.particles[k].vy, from->particles[k].vy);
  }
  ASSERT_EQ(start.contacts.size(), from->contacts.size());
  for (std::size_t k = 0; k < start.contacts.size(); ++k)
    EXPECT_EQ(start.contacts[k].xi, from->contacts[k].xi);
  EXPECT_EQ(snaps.list(2).size(), 4u);
}

TEST(Tapsim, InitRunResumesBitExactlyAndIsPartOfTheRunsIdentity) {
  TempDir dir;
  const std::vector<std::string> base = {"--gamma", "8", "--taps", "3"};
  const std::vector<std::string> params = {"--gamma", "3", "--taps", "25", "--init-run", "1"};
  const std::string whole = dir.file("whole.db");
  ASSERT_EQ(run_process(tapsim(whole, base), dir.file("w1")).exit_code, 0);
  ASSERT_EQ(run_process(tapsim(whole, params), dir.file("w2")).exit_code, 0);
  const std::string cut = dir.file("cut.db");
  ASSERT_EQ(run_process(tapsim(cut, base), dir.file("c1")).exit_code, 0);
  {
    Process p(tapsim(cut, params), dir.file("c2"));
    while (p.running() && stored_snapshots(cut) < 4 + 6)
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    ASSERT_TRUE(p.running()) << "the run finished before it could be killed";
    p.kill_hard();
    p.wait();
  }
  const auto resumed = run_process(tapsim(cut, params), dir.file("c3"));
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_EQ(resumed.out, "2\n");
  expect_identical(dump(whole), dump(cut));
  // The same Gamma and taps from a deposit is another run.
  const auto other = run_process(tapsim(cut, {"--gamma", "3", "--taps", "1"}), dir.file("c4"));
  EXPECT_EQ(other.exit_code, 0);
  EXPECT_EQ(other.out, "3\n");
}

TEST(Tapsim, InitRunRefusesAnUnfinishedRunWithoutTouchingTheDatabase) {
  TempDir dir;
  const std::string db = dir.file("r.db");
  {
    // A run that was created but never finished (as after a crash before its first snapshot).
    store::Database d(db, store::OpenMode::ReadWrite);
    store::RunStore(d).create("tapsim", 1, "test", {{"gamma", "4"}});
    d.exec("PRAGMA wal_checkpoint(TRUNCATE)");
  }
  const std::string before = bytes_of(db);
  const auto r =
      run_process(tapsim(db, {"--gamma", "2", "--taps", "2", "--init-run", "1"}), dir.file("run"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(count_lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("run 1 is not finished"), std::string::npos) << r.err;
  EXPECT_EQ(bytes_of(db), before);
}

}  // namespace
}  // namespace gn
