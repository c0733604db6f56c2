// compress as a user runs it: bad input, what a run stores, resume after a kill, finished runs,
// and netan analysing the periodic packings it makes.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <thread>

#include "bad_input.hpp"
#include "db_dump.hpp"
#include "gn/store/database.hpp"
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
using test::TempDir;

/// A small, fast compression: 64 grains, ten times the default rate, a coarse probe grid.
std::vector<std::string> compress(const std::string& db, std::vector<std::string> extra) {
  std::vector<std::string> argv = {
      GN_COMPRESS, "--db",         db,     "--n",         "64",    "--rate", "1e-2", "--probe-from",
      "0.76",      "--probe-step", "0.02", "--phi-j-tol", "0.004", "-q"};
  argv.insert(argv.end(), extra.begin(), extra.end());
  return argv;
}

double query_double(store::Database& db, const std::string& sql) {
  store::Statement st(db, sql);
  EXPECT_TRUE(st.step()) << sql;
  return st.column_double(0);
}

std::int64_t query_int(store::Database& db, const std::string& sql) {
  store::Statement st(db, sql);
  EXPECT_TRUE(st.step()) << sql;
  return st.column_int(0);
}

/// P = Tr(sigma) / 2 of a stored periodic snapshot from its rows alone: sigma_ab =
/// (1/A) sum_c l_a F_b with l = r_i - r_j (minimum image) and F = fn n + ft t the force on i,
/// n = l / |l|, t perpendicular to n; so Tr(sigma) = (1/A) sum_c fn |l|.
double pressure_from_rows(const store::Snapshot& s) {
  const double side = s.meta.box_width;
  double sum = 0.0;
  for (const auto& c : s.contacts) {
    const auto& a = s.particles[static_cast<std::size_t>(c.i)];
    const auto& b = s.particles[static_cast<std::size_t>(c.j)];
    const double lx = std::remainder(a.x - b.x, side), ly = std::remainder(a.y - b.y, side);
    sum += c.fn * std::hypot(lx, ly);
  }
  return 0.5 * sum / (side * side);
}

class CompressBadInput : public ::testing::TestWithParam<BadInput> {};

TEST_P(CompressBadInput, ExitsTwoWithOneLineAndLeavesTheDatabaseUnchanged) {
  TempDir dir;
  const std::string db = dir.file("r.db");
  {
    store::Database created(db, store::OpenMode::ReadWrite);
    created.exec("PRAGMA wal_checkpoint(TRUNCATE)");
  }
  const std::string before = gn::test::read_bytes(db);
  std::vector<std::string> args = {GN_COMPRESS, "--db", db};
  args.insert(args.end(), GetParam().args.begin(), GetParam().args.end());
  const auto r = run_process(args, dir.file("bad"));
  test::expect_refused(r, GetParam(), db, before);
}

INSTANTIATE_TEST_SUITE_P(
    Cases, CompressBadInput,
    ::testing::Values(BadInput{{"--bogus", "1"}, "bogus"}, BadInput{{"--n", "-5"}, "-5"},
                      BadInput{{"--n", "4"}, "too few grains"},
                      BadInput{{"--ratio", "0.7"}, "--ratio"},
                      BadInput{{"--phi", "0.82,abc"}, "abc"}, BadInput{{"--phi", "0.3"}, "0.3"},
                      BadInput{{"--phi", "0.85,0.82,0.85"}, "twice"},
                      BadInput{{"--phi", "0.95"}, "0.95"}, BadInput{{"--mode", "fast"}, "fast"},
                      BadInput{{"--rate", "-1"}, "--rate"}, BadInput{{"--mu", "-0.5"}, "--mu"},
                      BadInput{{"--monodisperse", "--ratio", "1.4"}, "--monodisperse"},
                      BadInput{{"--resume", "7"}, "no compress run 7"}));

TEST(Compress, BadInputDoesNotCreateADatabase) {
  TempDir dir;
  const std::string db = dir.file("absent.db");
  const auto r = run_process({GN_COMPRESS, "--db", db, "--phi", "2"}, dir.file("run"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_FALSE(std::filesystem::exists(db));
}

TEST(Compress, HelpAndVersionExitZero) {
  TempDir dir;
  const auto help = run_process({GN_COMPRESS, "--help"}, dir.file("help"));
  EXPECT_EQ(help.exit_code, 0);
  for (const char* option : {"--phi", "--mode", "--rate", "--ratio", "--monodisperse", "--mu"})
    EXPECT_NE(help.out.find(option), std::string::npos) << option;
  const auto version = run_process({GN_COMPRESS, "--version"}, dir.file("version"));
  EXPECT_EQ(version.exit_code, 0);
  EXPECT_EQ(version.out.rfind("compress ", 0), 0u) << version.out;
}

TEST(Compress, StoresEachRequestedPhiTheJammingPointAndAnalysablePeriodicPackings) {
  TempDir dir;
  const std::string path = dir.file("c.db");
  const auto r =
      run_process(compress(path, {"--phi", "0.86,0.80", "--mu", "0", "--json"}), dir.file("run"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");  // -q: no messages
  {
    store::Database db(path, store::OpenMode::ReadOnly);
    // --json on stdout: the run, phi_J and each snapshot's phi and pressure, as stored (the
    // shortest round-trip form: the same doubles).
    EXPECT_EQ(r.out.rfind(fmt::format("{{\"run_id\": 1, \"phi_j\": {}, \"snapshots\": [\n",
                                      query_double(db, "SELECT phi_j FROM runs")),
                          0),
              0u)
        << r.out;
    for (const int seq : {1, 2}) {
      const std::string row = fmt::format(
          "\"seq\": {}, \"phi\": {}, \"pressure\": {}, ", seq,
          query_double(db, fmt::format("SELECT phi FROM snapshots WHERE seq = {}", seq)),
          query_double(db, fmt::format("SELECT pressure FROM snapshots WHERE seq = {}", seq)));
      EXPECT_NE(r.out.find(row), std::string::npos) << row << " in " << r.out;
    }
    EXPECT_EQ(r.out.substr(r.out.size() - 3), "]}\n");
    EXPECT_EQ(query_int(db,
                        "SELECT count(*) FROM runs WHERE tool = 'compress' AND status ="
                        " 'finished'"),
              1);
    EXPECT_EQ(query_int(db, "SELECT count(*) FROM snapshots"), 2);
    // The box side is set so that sum(pi r^2) / side^2 is the requested phi; recomputing it
    // from the stored radii and side differs only by rounding (a few ulp, far below 1e-12).
    for (const auto& [seq, phi] : {std::pair{1, 0.80}, std::pair{2, 0.86}}) {
      const double stored =
          query_double(db, fmt::format("SELECT phi FROM snapshots WHERE seq = {}", seq));
      EXPECT_NEAR(stored, phi, 1e-12 * phi) << "seq " << seq;
      const double recomputed = query_double(
          db, fmt::format("SELECT sum(r * r) * 3.141592653589793 / (box_width * box_height)"
                          " FROM particles JOIN snapshots USING (snapshot_id) WHERE seq = {}",
                          seq));
      EXPECT_NEAR(recomputed, phi, 1e-12 * phi) << "seq " << seq;
    }
    // The stored pressure is that of the stored contacts.
    store::SnapshotStore snaps(db);
    for (const auto& meta : snaps.list(1)) {
      const store::Snapshot s = snaps.read(meta.snapshot_id);
      ASSERT_TRUE(s.meta.pressure.has_value());
      const double p = pressure_from_rows(s);
      EXPECT_NEAR(*s.meta.pressure, p, 1e-12 * std::fabs(p)) << "seq " << meta.seq;
    }
    EXPECT_EQ(query_int(db,
                        "SELECT count(*) FROM snapshots WHERE box_height IS NULL OR"
                        " box_height != box_width OR pressure IS NULL OR z IS NULL"),
              0);
    // Z is 2 E / N of the stored contacts, all between grains.
    EXPECT_EQ(query_int(db, "SELECT count(*) FROM contacts WHERE j < 0"), 0);
    EXPECT_EQ(query_int(db,
                        "SELECT count(*) FROM snapshots s WHERE abs(z - 2.0 * (SELECT"
                        " count(*) FROM contacts c WHERE c.snapshot_id = s.snapshot_id)"
                        " / n_particles) > 1e-12"),
              0);
    // Frictionless phi_J of small bidisperse systems is near 0.84; a relaxed packing at 0.80
    // is far below it (pressure ~ 0) and one at 0.86 far above (pressure ~ kn (phi - phi_J)).
    const double phi_j = query_double(db, "SELECT phi_j FROM runs");
    EXPECT_GT(phi_j, 0.80);
    EXPECT_LT(phi_j, 0.86);
    EXPECT_LT(query_double(db, "SELECT pressure FROM snapshots WHERE seq = 1"), 1.0);
    EXPECT_GT(query_double(db, "SELECT pressure FROM snapshots WHERE seq = 2"), 100.0);
    EXPECT_GE(query_int(db, "SELECT count(*) FROM jamming_probes WHERE kind = 'bisect'"), 1);
    EXPECT_EQ(query_int(db, "SELECT count(*) FROM jamming_probes WHERE kind = 'grid' AND jammed"),
              1);
  }
  // netan analyses the periodic snapshots (whole box, faces on the torus).
  const auto a = run_process({GN_NETAN, "analyze", "--db", path, "-q"}, dir.file("analyze"));
  ASSERT_EQ(a.exit_code, 0) << a.err;
  store::Database db(path, store::OpenMode::ReadOnly);
  EXPECT_EQ(query_int(db, "SELECT count(*) FROM network_metrics"), 2);
  EXPECT_EQ(query_int(db,
                      "SELECT count(*) FROM network_metrics m JOIN snapshots s"
                      " USING (snapshot_id) WHERE m.n_nodes != s.n_particles"),
            0);
}

TEST(Compress, ResumeAfterAKillReproducesTheUninterruptedRunExactly) {
  TempDir dir;
  const std::vector<std::string> params = {"--phi", "0.7,0.74,0.78,0.8,0.82,0.84,0.86", "--seed",
                                           "3"};
  const std::string whole = dir.file("whole.db");
  ASSERT_EQ(run_process(compress(whole, params), dir.file("whole")).exit_code, 0);

  const std::string cut = dir.file("cut.db");
  {
    Process p(compress(cut, params), dir.file("cut1"));
    // Kill it (SIGKILL: no clean-up) once a few snapshots are stored, mid-run.
    while (p.running() && stored_snapshots(cut) < 3)
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    ASSERT_TRUE(p.running()) << "the run finished before it could be killed";
    p.kill_hard();
    p.wait();
  }
  EXPECT_LT(stored_snapshots(cut), 7);
  const auto resumed = run_process(compress(cut, params), dir.file("cut2"));
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_EQ(resumed.out, "1\n");  // the run id alone
  expect_identical(dump(whole), dump(cut));

  // The finished run is reported (the same run, 1) and not redone, with the same parameters
  // or by id: not a byte of the database changes.
  const std::string before = gn::test::read_bytes(cut);
  const auto again = run_process(compress(cut, params), dir.file("cut3"));
  EXPECT_EQ(again.exit_code, 0);
  EXPECT_EQ(again.out, "1\n");  // the run id alone: run 1, not redone
  EXPECT_EQ(gn::test::read_bytes(cut), before);
  const auto by_id = run_process({GN_COMPRESS, "--db", cut, "--resume", "1"}, dir.file("cut4"));
  EXPECT_EQ(by_id.exit_code, 0);
  EXPECT_EQ(by_id.out, "1\n");
  EXPECT_NE(by_id.err.find("run 1 is already finished"), std::string::npos) << by_id.err;
  EXPECT_EQ(gn::test::read_bytes(cut), before);
  EXPECT_EQ(stored_snapshots(cut), 7);
}

TEST(Compress, ContinuousModeStoresTheMovingPackingOnTheCompressionTrajectory) {
  TempDir dir;
  const std::string path = dir.file("c.db");
  // 0.81 and 0.815: no probe-grid point (0.76, 0.78, ...) between them, so the trajectory
  // goes from one to the other in one run of compression steps.
  const auto r =
      run_process(compress(path, {"--phi", "0.81,0.815", "--mode", "continuous"}), dir.file("run"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  store::Database db(path, store::OpenMode::ReadOnly);
  EXPECT_EQ(query_int(db,
                      "SELECT count(*) FROM run_params WHERE name = 'mode' AND"
                      " value = 'continuous'"),
            1);
  store::SnapshotStore snaps(db);
  const auto list = snaps.list(1);
  ASSERT_EQ(list.size(), 2u);
  for (const auto& [meta, phi] : {std::pair{list[0], 0.81}, std::pair{list[1], 0.815}}) {
    const store::Snapshot s = snaps.read(meta.snapshot_id);
    EXPECT_EQ(s.meta.relax_time, 0.0);
    EXPECT_EQ(s.meta.flags, 0);
    // phi exactly as requested (the last compression step lands on it) and as the stored radii
    // and side give it: rounding only.
    EXPECT_NEAR(s.meta.phi, phi, 1e-12 * phi);
    double area = 0.0;
    for (const auto& p : s.particles) area += std::numbers::pi * p.r * p.r;
    EXPECT_NEAR(area / (s.meta.box_width * s.meta.box_width), phi, 1e-12 * phi);
    // Not relaxed: grains still move faster than any relaxed packing (v_tol = 1e-3).
    double v2 = 0.0;
    for (const auto& p : s.particles) v2 = std::max(v2, p.vx * p.vx + p.vy * p.vy);
    EXPECT_GT(std::sqrt(v2), 1e-3) << "phi " << phi;
    // The stored pressure is that of the stored contacts (dynamic ones included).
    ASSERT_TRUE(s.meta.pressure.has_value());
    const double p = pressure_from_rows(s);
    EXPECT_NEAR(*s.meta.pressure, p, 1e-12 * std::fabs(p)) << "phi " << phi;
  }
  // Between the snapshots only compression steps, each shrinking the side by 1 - rate dt
  // (rate 1e-2, dt 1e-4), the last landing on the target: ceil(ln(L2 / L1) / ln(1 - rate dt))
  // with L ~ phi^-1/2. Repeated rounding of the side (~1e-12 relative after 3000 steps) can
  // move the count by one only if the quotient is that close to an integer.
  const double rate_dt = 1e-2 * 1e-4;
  const double expected = std::ceil(0.5 * std::log(0.81 / 0.815) / std::log1p(-rate_dt));
  EXPECT_NEAR(static_cast<double>(list[1].steps - list[0].steps), expected, 1.0);
  EXPECT_GT(expected, 3000.0);
}

}  // namespace
}  // namespace gn
