// netan import as a user runs it: the round trip export -> import -> analyze in every format,
// importing twice, bad input, and a bed made by LAMMPS itself (tests/data/lammps) checked
// against contacts counted here from the dump files.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>

#include "gn/network/force_moment.hpp"
#include "gn/network/snapshot_analysis.hpp"
#include "gn/store/database.hpp"
#include "gn/store/metric_store.hpp"
#include "gn/store/snapshot_store.hpp"
#include "process.hpp"
#include "temp_dir.hpp"

namespace gn {
namespace {

using gn::test::TempDir;
using test::run_process;

test::ProcessResult netan(const TempDir& dir, std::vector<std::string> args) {
  args.insert(args.begin(), GN_NETAN);
  return run_process(args, dir.file("netan"));
}

std::int64_t count_rows(const std::string& db_path, const std::string& sql) {
  store::Database db(db_path, store::OpenMode::ReadOnly);
  store::Statement st(db, sql);
  EXPECT_TRUE(st.step());
  return st.column_int(0);
}

/// The stored snapshot as a network packing, optionally without its wall contacts.
network::Packing packing_of(const store::Snapshot& s, bool walls) {
  network::Packing p;
  for (const store::ParticleRow& g : s.particles) {
    p.x.push_back(g.x);
    p.y.push_back(g.y);
    p.r.push_back(g.r);
  }
  for (const store::ContactRow& c : s.contacts) {
    if (c.j < 0 && !walls) continue;
    p.contacts.push_back(
        {static_cast<int>(c.i), static_cast<int>(c.j), c.fn, c.ft, Vec2(c.cx, c.cy)});
  }
  return p;
}

/// A tapped bed of 24 grains, 4 taps, made once.
class NetanImport : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    shared_ = new TempDir;
    const auto r = run_process({GN_TAPSIM, "--db", shared_->file("bed.db"), "--n", "24", "--width",
                                "4.39", "--gamma", "4", "--taps", "4", "-q"},
                               shared_->file("tapsim"));
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  static void TearDownTestSuite() {
    delete shared_;
    shared_ = nullptr;
  }
  std::string copy_of_bed() const {
    const std::string path = dir_.file("bed.db");
    std::filesystem::copy_file(shared_->file("bed.db"), path);
    return path;
  }
  static TempDir* shared_;
  TempDir dir_;
};
TempDir* NetanImport::shared_ = nullptr;

/// Exports snapshot `original` of `db` in every format and imports each file set back; returns
/// the imported snapshot id by format. `csv_box` is the --box of the CSV import (CSV has none).
std::map<std::string, std::int64_t> export_and_import(const TempDir& dir, const std::string& db,
                                                      std::int64_t original,
                                                      const std::vector<std::string>& csv_box) {
  const std::map<std::string, std::vector<std::string>> inputs = {
      {"csv", {"_disks.csv", "_contacts.csv"}},
      {"extxyz", {".extxyz", "_contacts.csv"}},
      {"lammps", {"_grains.dump", "_contacts.dump"}}};
  std::map<std::string, std::int64_t> imported;
  for (const auto& [format, suffixes] : inputs) {
    const std::string prefix = dir.file("s_" + format);
    auto r = netan(dir, {"export", "--db", db, "--snapshot", std::to_string(original), "--format",
                         format, "-o", prefix});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    std::vector<std::string> args = {"import", "--db", db, "--format", format, "-q"};
    if (format == "csv") args.insert(args.end(), csv_box.begin(), csv_box.end());
    for (const std::string& s : suffixes) args.push_back(prefix + s);
    r = netan(dir, args);
    EXPECT_EQ(r.exit_code, 0) << format << ": " << r.err;
    imported[format] = count_rows(db, "SELECT max(snapshot_id) FROM snapshots");
  }
  return imported;
}

/// Expects the metric rows of analysis 1 of `got` to equal those of `want`, Sigma within `tol`
/// (absolute) of `sigma` instead when `sigma` is given.
void expect_same_rows(store::MetricStore& metrics, std::int64_t want_id, std::int64_t got_id,
                      const std::string& what, const std::optional<Mat2>& sigma = std::nullopt,
                      double tol = 0.0) {
  const auto want = metrics.read(want_id, 1);
  auto got = metrics.read(got_id, 1);
  ASSERT_TRUE(want.has_value() && got.has_value()) << what;
  ASSERT_GT(want->network.n_edges, 20);
  ASSERT_GT(want->polygons.size(), 2u);
  got->snapshot_id = want_id;
  if (sigma) {
    EXPECT_NEAR(got->network.sigma_xx, (*sigma)(0, 0), tol) << what;
    EXPECT_NEAR(got->network.sigma_xy, (*sigma)(0, 1), tol) << what;
    EXPECT_NEAR(got->network.sigma_yx, (*sigma)(1, 0), tol) << what;
    EXPECT_NEAR(got->network.sigma_yy, (*sigma)(1, 1), tol) << what;
    got->network.sigma_xx = want->network.sigma_xx;
    got->network.sigma_xy = want->network.sigma_xy;
    got->network.sigma_yx = want->network.sigma_yx;
    got->network.sigma_yy = want->network.sigma_yy;
    got->network.sigma_trace = want->network.sigma_trace;
  }
  EXPECT_EQ(got->network, want->network) << what;
  EXPECT_EQ(got->polygons, want->polygons) << what;
  EXPECT_EQ(got->force_networks, want->force_networks) << what;
  EXPECT_EQ(got->histogram, want->histogram) << what;
}

TEST_F(NetanImport, ExportThenImportThenAnalyzeGivesTheSameMetricRowsInEveryFormat) {
  const std::string db = copy_of_bed();
  // Force region: a slab through the middle of the bed, so that Sigma has wall contacts and
  // pairs that cross the slab's edges (whose terms depend on the contact point).
  const std::vector<std::string> analyze = {"analyze", "--db", db, "--force-region", "1.5:4", "-q"};
  ASSERT_EQ(netan(dir_, analyze).exit_code, 0);
  const std::int64_t original = 5;  // seq 4, after the last tap
  // CSV states no box: the walls are at x = 0 and 4.39, the floor at y = 0.
  const auto imported = export_and_import(dir_, db, original, {"--box", "0:4.39:0:100"});
  EXPECT_EQ(count_rows(db, "SELECT count(*) FROM runs WHERE tool = 'import'"), 3);
  ASSERT_EQ(netan(dir_, analyze).exit_code, 0);  // the same analysis: id 1

  store::Database d(db, store::OpenMode::ReadOnly);
  store::MetricStore metrics(d);
  expect_same_rows(metrics, original, imported.at("csv"), "csv");
  expect_same_rows(metrics, original, imported.at("extxyz"), "extxyz");
  // dump local holds grain pairs only, so Sigma lacks the wall terms: it must equal the
  // original's Sigma without them. Tolerance: the importer recomputes each contact point from
  // the centres (one rounding per coordinate, relative 1e-16 of |r| ~ 0.5 in each term).
  const store::Snapshot s = store::SnapshotStore(d).read(original);
  const network::Packing no_walls = packing_of(s, false);
  network::ForceMomentTensor sigma(no_walls, network::Region::slab(1.5, 4));
  sigma.run();
  const double scale = std::abs(metrics.read(original, 1)->network.sigma_trace);
  EXPECT_GT(std::abs(sigma.trace() - metrics.read(original, 1)->network.sigma_trace), 1e-6 * scale)
      << "the walls carry load: leaving them out must show";
  expect_same_rows(metrics, original, imported.at("lammps"), "lammps", sigma.sigma(),
                   1e-12 * scale);
  // The imported snapshot has the original's grains and phi (same slab, same walls).
  const store::Snapshot b = store::SnapshotStore(d).read(imported.at("extxyz"));
  EXPECT_EQ(b.meta.phi, s.meta.phi);
  EXPECT_EQ(b.meta.gamma, s.meta.gamma);
  ASSERT_EQ(b.particles.size(), s.particles.size());
  EXPECT_EQ(b.particles[7].x, s.particles[7].x);
}

TEST_F(NetanImport, PeriodicPackingsComeBackPeriodic) {
  const std::string db = dir_.file("c.db");
  auto r =
      run_process({GN_COMPRESS, "--db", db, "--n", "64", "--rate", "1e-2", "--probe-from", "0.76",
                   "--probe-step", "0.02", "--phi-j-tol", "0.004", "--phi", "0.85", "-q"},
                  dir_.file("compress"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  ASSERT_EQ(netan(dir_, {"analyze", "--db", db, "-q"}).exit_code, 0);
  store::Snapshot s;
  {
    store::Database d(db, store::OpenMode::ReadOnly);
    s = store::SnapshotStore(d).read(1);
  }
  ASSERT_TRUE(s.meta.box_height.has_value());
  const std::string side = fmt::format("{}", s.meta.box_width);
  const auto imported =
      export_and_import(dir_, db, 1, {"--box", fmt::format("0:{}:0:{}", side, side), "--periodic"});
  ASSERT_EQ(netan(dir_, {"analyze", "--db", db, "-q"}).exit_code, 0);
  store::Database d(db, store::OpenMode::ReadOnly);
  store::MetricStore metrics(d);
  const double scale = std::abs(metrics.read(1, 1)->network.sigma_trace);
  for (const auto& [format, id] : imported) {
    const store::Snapshot b = store::SnapshotStore(d).read(id);
    EXPECT_EQ(b.meta.box_height, s.meta.box_height) << format;
    EXPECT_EQ(b.meta.phi, s.meta.phi) << format;
    // Sigma within rounding for LAMMPS (recomputed contact points, as above; compress packings
    // have no wall contacts); exact otherwise.
    if (format == "lammps") {
      const store::NetworkMetricsRow w = metrics.read(1, 1)->network;
      Mat2 sigma;
      sigma << w.sigma_xx, w.sigma_xy, w.sigma_yx, w.sigma_yy;
      expect_same_rows(metrics, 1, id, format, sigma, 1e-12 * scale);
    } else {
      expect_same_rows(metrics, 1, id, format);
    }
  }
}

TEST_F(NetanImport, ImportingTheSameContentsAgainAddsNothing) {
  const std::string db = dir_.file("r.db");
  const std::string data = std::string(GN_SOURCE_DIR) + "/tests/data/lammps/";
  const std::vector<std::string> base = {
      "import", "--db", db, "--format", "lammps", "--pair-columns", "id1,id2,fx,fy,-,fx,fy,-"};
  auto args = base;
  args.insert(args.end(), {data + "bed_grains.dump", data + "bed_pairs.dump"});
  auto r = netan(dir_, args);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(count_rows(db, "SELECT count(*) FROM snapshots"), 2);  // two timesteps
  // The same files under other names and in the other order: nothing new.
  std::filesystem::copy_file(data + "bed_grains.dump", dir_.file("g.dump"));
  args = base;
  args.insert(args.end(), {data + "bed_pairs.dump", dir_.file("g.dump")});
  r = netan(dir_, args);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("nothing to do"), std::string::npos) << r.err;
  EXPECT_EQ(count_rows(db, "SELECT count(*) FROM snapshots"), 2);
  EXPECT_EQ(count_rows(db, "SELECT count(*) FROM runs"), 1);
  EXPECT_EQ(count_rows(db, "SELECT count(*) FROM run_params WHERE name = 'content_sha256'"), 1);
}

TEST_F(NetanImport, RefusesATriclinicBoxWithExit2AndWritesNothing) {
  const std::string db = dir_.file("r.db");
  {
    std::ofstream g(dir_.file("g.dump"));
    g << "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n1\nITEM: BOX BOUNDS xy xz yz ff ff pp\n"
         "0 4 0.5\n0 6 0\n-0.5 0.5 0\nITEM: ATOMS id x y radius\n1 1 1 0.5\n";
  }
  const auto r = netan(dir_, {"import", "--db", db, "--format", "lammps", dir_.file("g.dump")});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("triclinic box"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(std::filesystem::exists(db));
}

/// One timestep of the committed LAMMPS bed, parsed here independently of netan's reader.
struct LmpFrame {
  std::map<long, std::array<double, 3>> grains;  // id -> x, y, radius
  std::vector<std::pair<long, long>> pairs;      // every row of dump local
};

std::vector<LmpFrame> read_lmp_bed(const std::string& dir) {
  std::vector<LmpFrame> frames;
  std::ifstream g(dir + "bed_grains.dump"), p(dir + "bed_pairs.dump");
  std::string line;
  // The files are as bed.lmp writes them: 9 header lines, then the rows; the ATOMS columns are
  // id type x y z radius ..., the ENTRIES columns patom1 patom2 ...
  while (std::getline(g, line)) {
    std::string n_line;
    for (int k = 0; k < 3; ++k) std::getline(g, k == 2 ? n_line : line);
    const int n = std::stoi(n_line);
    for (int k = 0; k < 5; ++k) std::getline(g, line);
    LmpFrame f;
    for (int k = 0; k < n; ++k) {
      std::getline(g, line);
      std::istringstream row(line);
      long id = 0, type = 0;
      double x = 0, y = 0, z = 0, r = 0;
      row >> id >> type >> x >> y >> z >> r;
      f.grains[id] = {x, y, r};
    }
    for (int k = 0; k < 4; ++k) std::getline(p, k == 3 ? n_line : line);
    const int m = std::stoi(n_line);
    for (int k = 0; k < 5; ++k) std::getline(p, line);
    for (int k = 0; k < m; ++k) {
      std::getline(p, line);
      std::istringstream row(line);
      long a = 0, b = 0;
      row >> a >> b;
      f.pairs.emplace_back(a, b);
    }
    frames.push_back(f);
  }
  return frames;
}

TEST_F(NetanImport, LammpsBedHasTheContactsCountedFromItsDumps) {
  const std::string data = std::string(GN_SOURCE_DIR) + "/tests/data/lammps/";
  const std::string db = dir_.file("r.db");
  auto r = netan(
      dir_, {"import", "--db", db, "--format", "lammps", "--pair-columns",
             "id1,id2,fx,fy,-,fx,fy,-", data + "bed_grains.dump", data + "bed_pairs.dump", "-q"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = netan(dir_, {"analyze", "--db", db, "--force-region", "whole", "-q"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::vector<LmpFrame> frames = read_lmp_bed(data);
  ASSERT_EQ(frames.size(), 2u);
  store::Database d(db, store::OpenMode::ReadOnly);
  store::MetricStore metrics(d);
  for (std::size_t f = 0; f < frames.size(); ++f) {
    // Contacts counted here: pairs of dump local whose disks overlap, as grain indices by id.
    network::Packing p;
    std::map<long, int> index;
    for (const auto& [id, g] : frames[f].grains) {
      index[id] = p.size();
      p.x.push_back(g[0]);
      p.y.push_back(g[1]);
      p.r.push_back(g[2]);
    }
    for (const auto& [a, b] : frames[f].pairs) {
      const auto& ga = frames[f].grains.at(a);
      const auto& gb = frames[f].grains.at(b);
      if (std::hypot(ga[0] - gb[0], ga[1] - gb[1]) < ga[2] + gb[2])
        p.contacts.push_back({index[a], index[b], 1.0, 0.0, std::nullopt});
    }
    ASSERT_EQ(p.size(), 42);  // 45 made, 3 deleted (ids 4, 11, 23)
    ASSERT_GT(p.contacts.size(), 40u);
    network::AnalysisConfig config;
    config.fstars = {};
    network::SnapshotAnalysis want(p, config);
    want.run();
    const auto got = metrics.read(static_cast<std::int64_t>(f) + 1, 1);
    ASSERT_TRUE(got.has_value());
    const auto& w = want.report().contact;
    EXPECT_EQ(got->network.n_nodes, 42);
    EXPECT_EQ(got->network.n_edges, static_cast<std::int64_t>(p.contacts.size()));
    EXPECT_EQ(got->network.mean_degree, 2.0 * static_cast<double>(p.contacts.size()) / 42.0);
    EXPECT_EQ(got->network.n_components, w.n_components);
    EXPECT_EQ(got->network.giant_size, w.giant_size);
    std::map<std::int64_t, std::int64_t> sides;
    for (const auto& row : got->polygons)
      if (row.fstar == store::kContactNetworkFstar) sides[row.sides] = row.count;
    std::map<std::int64_t, std::int64_t> want_sides;
    for (const auto& [n, stat] : want.report().polygons.by_size)
      if (stat.count > 0) want_sides[n] = stat.count;
    EXPECT_EQ(sides, want_sides) << "frame " << f;
    EXPECT_GT(want_sides.size(), 1u);

    // The sign convention of dump local: for every grain away from the walls, the stored pair
    // forces on it (F_n n + F_t t, n from the other grain to it) plus gravity give the total
    // force LAMMPS dumped for it. LAMMPS gives a grain of radius r the mass (4/3) pi r^3 (set
    // density 1, a sphere's mass even in 2D). Tolerance: forces are O(1) and printed with 17
    // digits; a grain sums a few terms, so rounding stays below 1e-13. That holds for timestep
    // 60000, dumped at the setup of a run, where both dumps see the same velocities. At 62000,
    // the end of a step, pair/local re-evaluates the damped force with the end-of-step
    // velocities, the per-atom force was made with the half-step ones: they differ by
    // gamma_n |a| dt / 2 <= 40 * 1e-4 * 2.5e-4 = 1e-6 (|a| <= 1e-4 in the settled bed).
    const double tol = f == 0 ? 1e-13 : 1e-6;
    const store::Snapshot snap = store::SnapshotStore(d).read(static_cast<std::int64_t>(f) + 1);
    std::vector<Vec2> total(snap.particles.size(), Vec2::Zero());
    for (const store::ContactRow& c : snap.contacts) {
      ASSERT_GE(c.j, 0);  // dump local has grain pairs only
      const auto& a = snap.particles[static_cast<std::size_t>(c.i)];
      const auto& b = snap.particles[static_cast<std::size_t>(c.j)];
      const Vec2 n = Vec2(a.x - b.x, a.y - b.y).normalized();
      const Vec2 on_i = c.fn * n + c.ft * Vec2(-n.y(), n.x());
      total[static_cast<std::size_t>(c.i)] += on_i;
      total[static_cast<std::size_t>(c.j)] -= on_i;
    }
    int checked = 0;
    for (std::size_t k = 0; k < snap.particles.size(); ++k) {
      const auto& g = snap.particles[k];
      if (g.x - g.r < 1e-3 || g.x + g.r > 6.5 - 1e-3 || g.y - g.r < 1e-3) continue;
      const double weight = 4.0 / 3.0 * std::numbers::pi * g.r * g.r * g.r;
      EXPECT_NEAR(total[k].x(), g.fx, tol) << "grain " << k;
      EXPECT_NEAR(total[k].y() - weight, g.fy, tol) << "grain " << k;
      ++checked;
    }
    EXPECT_GT(checked, 20);
  }
}

}  // namespace
}  // namespace gn
