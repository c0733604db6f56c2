// tapsim as a user runs it: bad input, resume after a kill, finished runs, concurrent writers.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <thread>

#include "bad_input.hpp"
#include "db_dump.hpp"
#include "gn/store/database.hpp"
#include "gn/store/run_store.hpp"
#include "gn/store/snapshot_store.hpp"
#include "process.hpp"
#include "temp_dir.hpp"

namespace gn {
namespace {

using test::BadInput;
using test::count_lines;
using test::dump;
using test::expect_identical;
using test::Process;
using test::run_process;
using test::stored_snapshots;

using gn::test::TempDir;

std::string bytes_of(const std::string& path) { return gn::test::read_bytes(path); }

/// A small, fast bed: 24 grains in a 4.39 d wide box.
std::vector<std::string> tapsim(const std::string& db, std::vector<std::string> extra) {
  std::vector<std::string> argv = {GN_TAPSIM, "--db", db, "--n", "24", "--width", "4.39", "-q"};
  argv.insert(argv.end(), extra.begin(), extra.end());
  return argv;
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
  test::expect_refused(r, GetParam(), db, before);
}

INSTANTIATE_TEST_SUITE_P(
    Cases, TapsimBadInput,
    ::testing::Values(
        BadInput{{"--gamma", "4", "--bogus", "1"}, "bogus"},
        BadInput{{"--gamma", "4", "--n", "0"}, "--n"},
        BadInput{{"--gamma", "4", "--n", "-5"}, "-5"}, BadInput{{"--gamma", "-1"}, "--gamma"},
        BadInput{{"--gamma", "4", "--width", "0.9"}, "0.9"},
        BadInput{{"--gamma", "4", "--taps", "-1"}, "--taps"},
        BadInput{{"--gamma", "four"}, "gamma"}, BadInput{{"--gamma", "4", "--dt", "0"}, "--dt"},
        BadInput{{"--gamma", "4", "--polydispersity", "0.5"}, "--polydispersity"},
        BadInput{{"--gamma", "4", "--polydispersity", "0.2", "--width", "1.1"}, "1.1"},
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

// The tap tapsim runs: --nu (default 0.25) reaches run_params and the simulation. Snapshot 1's
// steps less snapshot 0's and less its relaxation (relax_time / dt) are the steps of box
// motion, counted by hand in tap_protocol_test (dt = 1e-4): 1/(2 nu) / dt rounded up, i.e.
// 20000 for nu = 0.25, 10000 for nu = 0.5, 3184 for nu = pi/2. A tapsim that ignored --nu
// (or stored one nu and tapped with another) fails here.
TEST(Tapsim, NuReachesRunParamsAndSetsTheStepsOfBoxMotion) {
  struct Case {
    std::vector<std::string> args;
    std::string stored;
    std::int64_t motion_steps;
  };
  const std::vector<Case> cases = {{{}, "0.25", 20000},
                                   {{"--nu", "0.5"}, "0.5", 10000},
                                   {{"--nu", "1.5707963267948966"}, "1.5707963267948966", 3184}};
  TempDir dir;
  for (const Case& c : cases) {
    SCOPED_TRACE(c.stored);
    const std::string db = dir.file("nu" + c.stored + ".db");
    std::vector<std::string> args = {"--gamma", "0.5", "--taps", "1"};
    args.insert(args.end(), c.args.begin(), c.args.end());
    const auto r = run_process(tapsim(db, args), dir.file("nu" + c.stored));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    store::Database check(db, store::OpenMode::ReadOnly);
    EXPECT_EQ(store::RunStore(check).params(1).at("nu"), c.stored);
    const auto snaps = store::SnapshotStore(check).list(1);
    ASSERT_EQ(snaps.size(), 2u);
    const double dt = 1e-4;  // tapsim's default, the hand count's
    EXPECT_EQ(store::RunStore(check).params(1).at("dt"), "0.0001");
    EXPECT_EQ(snaps[1].steps - snaps[0].steps - std::llround(snaps[1].relax_time / dt),
              c.motion_steps);
  }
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

  // The finished run is reported (the same run, 1) and not redone: not a byte changes.
  const std::string before = bytes_of(cut);
  const auto again = run_process(tapsim(cut, params), dir.file("cut3"));
  EXPECT_EQ(again.exit_code, 0);
  EXPECT_EQ(again.out, "1\n");  // the run id alone: run 1, not redone
  EXPECT_EQ(bytes_of(cut), before);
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

TEST(Tapsim, TwoProcessesWritingOneDatabaseStoreWhatEachStoresAlone) {
  TempDir dir;
  const std::vector<std::string> first = {"--gamma", "1", "--taps", "25"};
  const std::vector<std::string> second = {"--gamma", "8", "--taps", "25"};
  // Alone: one run after the other in one database (runs 1 and 2).
  const std::string alone = dir.file("alone.db");
  ASSERT_EQ(run_process(tapsim(alone, first), dir.file("alone1")).exit_code, 0);
  ASSERT_EQ(run_process(tapsim(alone, second), dir.file("alone2")).exit_code, 0);
  // Together: the second starts once the first has created the database, its run 1 and the
  // deposit (so the run ids are those above), while the first still has all its taps to do.
  const std::string db = dir.file("shared.db");
  Process a(tapsim(db, first), dir.file("a"));
  while (a.running() && stored_snapshots(db) < 1)
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  ASSERT_TRUE(a.running()) << "the first run finished before the second started";
  Process b(tapsim(db, second), dir.file("b"));
  const auto ra = a.wait();
  const auto rb = b.wait();
  EXPECT_EQ(ra.exit_code, 0) << ra.err;
  EXPECT_EQ(rb.exit_code, 0) << rb.err;
  // Every stored value of each run is what it stores alone, bit for bit.
  expect_identical(dump(alone), dump(db));
  store::Database check(db, store::OpenMode::ReadOnly);
  store::Statement st(check, "SELECT count(*) FROM runs WHERE status = 'finished'");
  ASSERT_TRUE(st.step());
  EXPECT_EQ(st.column_int(0), 2);
  // The writes did interleave: run 2 stored a snapshot before run 1 stored its last.
  store::Statement order(check,
                         "SELECT (SELECT min(snapshot_id) FROM snapshots WHERE run_id = 2) <"
                         " (SELECT max(snapshot_id) FROM snapshots WHERE run_id = 1)");
  ASSERT_TRUE(order.step());
  EXPECT_EQ(order.column_int(0), 1);
}

/// Area of the disk of centre height yc and radius r between heights lo < hi: the integral of
/// the chord 2 sqrt(r^2 - u^2) over u = y - yc, with the antiderivative
/// u sqrt(r^2 - u^2) + r^2 asin(u / r) (written here, independently of gn::dem).
double band_area(double yc, double r, double lo, double hi) {
  const auto antiderivative = [r](double u) {
    u = std::clamp(u, -r, r);
    return u * std::sqrt(r * r - u * u) + r * r * std::asin(u / r);
  };
  return antiderivative(hi - yc) - antiderivative(lo - yc);
}

/// What a stored tapsim snapshot's phi, column_height and n_rattlers must be, from its stored
/// grains and contacts alone. The box is at rest (floor at y = 0) when a snapshot is taken.
/// Column height H: top of the highest grain; the slab: height H/2 centred at the centre of
/// mass (masses ~ r^2, uniform density); phi: exact disk area in the slab / (width H/2);
/// rattlers: grains whose only contact is the floor (j = -1).
struct FromRows {
  double phi, column_height;
  std::int64_t rattlers;
};
FromRows from_rows(const store::Snapshot& s) {
  double top = -1e300, mass = 0.0, moment = 0.0;
  for (const auto& p : s.particles) {
    top = std::max(top, p.y + p.r);
    mass += p.r * p.r;
    moment += p.r * p.r * p.y;
  }
  const double height = top, cm = moment / mass;
  double area = 0.0;
  for (const auto& p : s.particles)
    area += band_area(p.y, p.r, cm - 0.25 * height, cm + 0.25 * height);
  std::vector<int> count(s.particles.size(), 0), floor(s.particles.size(), 0);
  for (const auto& c : s.contacts) {
    ++count[static_cast<std::size_t>(c.i)];
    if (c.j >= 0) ++count[static_cast<std::size_t>(c.j)];
    if (c.j == -1) floor[static_cast<std::size_t>(c.i)] = 1;
  }
  std::int64_t rattlers = 0;
  for (std::size_t k = 0; k < count.size(); ++k) rattlers += count[k] == 1 && floor[k];
  return {area / (s.meta.box_width * 0.5 * height), height, rattlers};
}

/// Checks every snapshot of `run` against from_rows; returns the total of n_rattlers.
std::int64_t expect_stored_state_matches_rows(const std::string& path, std::int64_t run) {
  store::Database db(path, store::OpenMode::ReadOnly);
  store::SnapshotStore snaps(db);
  std::int64_t rattlers = 0;
  for (const auto& meta : snaps.list(run)) {
    const store::Snapshot s = snaps.read(meta.snapshot_id);
    const FromRows r = from_rows(s);
    // The same sums up to the asin/acos forms of the segment area: ~1e-16 per grain.
    EXPECT_NEAR(s.meta.phi, r.phi, 1e-12 * r.phi) << "seq " << meta.seq;
    EXPECT_NEAR(s.meta.column_height.value_or(0.0), r.column_height, 1e-12 * r.column_height)
        << "seq " << meta.seq;
    EXPECT_EQ(s.meta.n_rattlers, r.rattlers) << "seq " << meta.seq;
    EXPECT_EQ(s.meta.n_contacts, static_cast<std::int64_t>(s.contacts.size()));
    rattlers += s.meta.n_rattlers;
  }
  return rattlers;
}

TEST(Tapsim, ARelaxationStoppedAtMaxRelaxIsFlaggedAndWarnedAbout) {
  TempDir dir;
  const std::string db = dir.file("capped.db");
  // 0.015 time units = 150 steps: far too short to settle, and not a multiple of the 100-step
  // check interval (the stored state is the one at the cap, not at the last check).
  const auto r = run_process(tapsim(db, {"--gamma", "2", "--taps", "3", "--max-relax", "0.015"}),
                             dir.file("run"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (int seq = 0; seq <= 3; ++seq)
    EXPECT_NE(r.err.find(fmt::format("warning: snapshot {} did not reach equilibrium", seq)),
              std::string::npos)
        << r.err;
  EXPECT_EQ(count_lines(r.err), 4) << r.err;
  {
    store::Database check(db, store::OpenMode::ReadOnly);
    store::SnapshotStore snaps(check);
    const auto list = snaps.list(1);
    ASSERT_EQ(list.size(), 4u);
    for (const auto& m : list) {
      EXPECT_EQ(m.flags & store::kFlagRelaxCapped, store::kFlagRelaxCapped) << "seq " << m.seq;
      EXPECT_NEAR(m.relax_time, 0.015, 1e-12) << "seq " << m.seq;
    }
  }
  expect_stored_state_matches_rows(db, 1);

  // The same bed relaxed to equilibrium: nothing flagged, nothing said.
  const auto settled = run_process(tapsim(db, {"--gamma", "2", "--taps", "3"}), dir.file("ok"));
  ASSERT_EQ(settled.exit_code, 0) << settled.err;
  EXPECT_EQ(settled.err, "");
  store::Database check(db, store::OpenMode::ReadOnly);
  store::Statement st(check, "SELECT count(*), total(flags) FROM snapshots WHERE run_id = 2");
  ASSERT_TRUE(st.step());
  EXPECT_EQ(st.column_int(0), 4);
  EXPECT_EQ(st.column_double(1), 0.0);
}

TEST(Tapsim, StoredPhiColumnHeightAndRattlersAreThoseOfTheStoredGrainsAndContacts) {
  TempDir dir;
  const std::string db = dir.file("loose.db");
  // A sparse polydisperse layer (8 grains on a 12 d floor): free rollers, unequal masses.
  const std::vector<std::string> bed = {
      GN_TAPSIM,          "--db", db,  "--n", "8", "--width", "12", "--gamma", "2", "--taps", "4",
      "--polydispersity", "0.2",  "-q"};
  const auto r = run_process(bed, dir.file("run"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_GT(expect_stored_state_matches_rows(db, 1), 0);  // the rattler count is exercised
  // The same bed with every relaxation cut at ~2 time units, long after the last check
  // (every 10000 steps, i.e. at 1): grains are still landing, so the state at the cap is not
  // the state of the last check, and it is the one stored.
  std::vector<std::string> capped = bed;
  capped.insert(capped.end(), {"--check-every", "10000", "--max-relax", "1.9999"});
  const auto c = run_process(capped, dir.file("capped"));
  ASSERT_EQ(c.exit_code, 0) << c.err;
  expect_stored_state_matches_rows(db, 2);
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
  store::Statement param(check,
                         "SELECT run_id, value FROM run_params WHERE name = 'polydispersity'");
  ASSERT_TRUE(param.step());
  EXPECT_EQ(param.column_int(0), 2);
  EXPECT_EQ(param.column_text(1), "0.1");
  EXPECT_FALSE(param.step());  // run 1 (monosized) does not store it
  store::Statement radii(
      check,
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
    store::RunStore(d).create("tapsim", 1, "test", {{"gamma", "4"}}, {});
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

/// The numbers of a tapsim-relax-check table row: the text after the name, split at spaces.
std::vector<std::string> relax_check_row(const std::string& out, const std::string& name) {
  const auto at = out.find("\n" + name + " ");
  if (at == std::string::npos) return {};
  const auto begin = at + 1 + name.size(), end = out.find('\n', begin);
  std::istringstream line(out.substr(begin, end - begin));
  std::vector<std::string> fields;
  for (std::string f; line >> f;) fields.push_back(f);
  return fields;
}

TEST(TapsimRelaxCheck, RelaxesEachStoredSnapshotWithTheRunsParametersAndReportsTheChange) {
  TempDir dir;
  const std::string db = dir.file("one.db");
  // A run of one grain in a 4.39 d box; then snapshots 1 and 2 are replaced by the grain held
  // at rest in mid-air at the box's centre line (centre heights 1.5 and 2), with stored phi
  // 0.25 and 0.5 and no contacts. Relaxing them, under any of the stricter criteria, drops
  // the grain straight down (vx = omega = 0 stay exactly 0) to rest on the floor with
  // overlap m g / kn = 1e-5: the phi of that state is known, so every dphi is.
  const auto made = run_process(
      {GN_TAPSIM, "--db", db, "--n", "1", "--width", "4.39", "--gamma", "1", "--taps", "2", "-q"},
      dir.file("run"));
  ASSERT_EQ(made.exit_code, 0) << made.err;
  {
    store::Database d(db, store::OpenMode::ReadWrite);
    d.exec(
        "UPDATE particles SET x = 2.195, theta = 0, vx = 0, vy = 0, omega = 0, fx = 0, fy = -1,"
        " torque = 0, y = (SELECT CASE seq WHEN 1 THEN 1.5 ELSE 2.0 END FROM snapshots s"
        " WHERE s.snapshot_id = particles.snapshot_id)"
        " WHERE snapshot_id IN (SELECT snapshot_id FROM snapshots WHERE seq IN (1, 2))");
    d.exec(
        "DELETE FROM contacts WHERE snapshot_id IN"
        " (SELECT snapshot_id FROM snapshots WHERE seq IN (1, 2))");
    d.exec(
        "UPDATE snapshots SET phi = CASE seq WHEN 1 THEN 0.25 ELSE 0.5 END"
        " WHERE seq IN (1, 2)");
  }
  // Without a recorded transient the state starts after the paper's 500 taps: nothing to check.
  const auto none = run_process({GN_RELAX_CHECK, "--db", db, "--run", "1"}, dir.file("none"));
  EXPECT_EQ(none.exit_code, 2);
  EXPECT_NE(none.err.find("fewer than two snapshots after its transient of 500 taps"),
            std::string::npos)
      << none.err;
  // A transient of 0 taps (what netan transient --discard 0 records) still leaves out the
  // start packing (seq 0): the state is seq 1 and 2.
  store::Database(db, store::OpenMode::ReadWrite)
      .exec("INSERT INTO sweep_runs (run_id, discard) VALUES (1, 0)");
  const auto r = run_process({GN_RELAX_CHECK, "--db", db, "--run", "1"}, dir.file("check"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // Stored phi 0.25 and 0.5: mean 0.375, the paper's 95% CI 1.96 s / sqrt(2) with
  // s = 0.25 / sqrt(2); two values are anti-correlated (rho(1) = -1/2), so tau is its floor 1/2
  // and the correlation-aware CI is the same, from n_eff = 2: unreliable.
  EXPECT_NE(r.out.find("run 1 (Gamma 1), 2 snapshots; phi = 0.3750 +- 0.2450 (95% CI of the mean "
                       "allowing for correlated taps: tau 0.50, n_eff 2.0, unreliable; the "
                       "paper's CI 0.2450)"),
            std::string::npos)
      << r.out;
  const double rest = 0.5 - 1e-5, height = rest + 0.5;
  const double phi =
      band_area(rest, 0.5, rest - 0.25 * height, rest + 0.25 * height) / (4.39 * 0.5 * height);
  const double d1 = phi - 0.25, d2 = phi - 0.5;
  for (const char* name : {"stable-steps x10", "v-tol /10", "check-every /10", "all three"}) {
    const auto f = relax_check_row(r.out, name);
    ASSERT_EQ(f.size(), 8u) << name << "\n" << r.out;
    // Printed with three significant digits: half a unit of the third is <= 0.5% of the value.
    EXPECT_NEAR(std::stod(f[0]), 0.5 * (d1 + d2), 5e-3 * std::fabs(0.5 * (d1 + d2))) << name;
    EXPECT_NEAR(std::stod(f[1]), 0.5 * (std::fabs(d1) + std::fabs(d2)),
                5e-3 * 0.5 * (std::fabs(d1) + std::fabs(d2)))
        << name;
    EXPECT_NEAR(std::stod(f[2]), std::fabs(d2), 5e-3 * std::fabs(d2)) << name;
    EXPECT_EQ(std::stod(f[3]), 0.0) << name;  // one grain: no grain-grain contact, <k> = 0
    EXPECT_EQ(std::stod(f[4]), 0.0) << name;
    EXPECT_EQ(f[5], "2/2") << name;           // no contact before, the floor after: both changed
    EXPECT_EQ(f[6], "0") << name;             // none capped
    EXPECT_GT(std::stod(f[7]), 0.5) << name;  // it fell (sqrt(2) to the floor from 1.5)
  }
  const auto bad = run_process({GN_RELAX_CHECK, "--db", db, "--run", "9"}, dir.file("bad"));
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_EQ(count_lines(bad.err), 1) << bad.err;
  EXPECT_NE(bad.err.find("no tapsim run 9"), std::string::npos) << bad.err;
}

}  // namespace
}  // namespace gn
