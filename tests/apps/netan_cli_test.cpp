// netan on results databases as a user runs it: analyze (idempotence, jobs, exact values on a
// hand-made snapshot, bad input), summary, export (round trip through netan file), render.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <numbers>
#include <sstream>
#include <tuple>

#include "bad_input.hpp"
#include "gn/network/json_report.hpp"
#include "gn/network/snapshot_analysis.hpp"
#include "gn/store/database.hpp"
#include "gn/store/metric_store.hpp"
#include "gn/store/run_store.hpp"
#include "gn/store/snapshot_store.hpp"
#include "hexatic_reference.hpp"
#include "process.hpp"
#include "temp_dir.hpp"

namespace gn {
namespace {

using test::BadInput;
using test::count_lines;
using test::run_process;

using gn::test::TempDir;

std::string bytes_of(const std::string& path) { return gn::test::read_bytes(path); }

test::ProcessResult netan(const TempDir& dir, std::vector<std::string> args) {
  args.insert(args.begin(), GN_NETAN);
  return run_process(args, dir.file("netan"));
}

/// A tapped bed of 24 grains, 8 taps (9 snapshots), made once and copied by each test.
class NetanDb : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    shared_ = new TempDir;
    const auto r = run_process({GN_TAPSIM, "--db", shared_->file("bed.db"), "--n", "24", "--width",
                                "4.39", "--gamma", "4", "--taps", "8", "-q"},
                               shared_->file("tapsim"));
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  static void TearDownTestSuite() {
    delete shared_;
    shared_ = nullptr;
  }
  /// A fresh copy of the shared bed in this test's directory.
  std::string copy_of_bed(const std::string& name = "bed.db") const {
    const std::string path = dir_.file(name);
    std::filesystem::copy_file(shared_->file("bed.db"), path);
    return path;
  }
  static TempDir* shared_;
  TempDir dir_;
};
TempDir* NetanDb::shared_ = nullptr;

std::int64_t count_rows(const std::string& db_path, const std::string& sql) {
  store::Database db(db_path, store::OpenMode::ReadOnly);
  store::Statement st(db, sql);
  EXPECT_TRUE(st.step());
  return st.column_int(0);
}

std::vector<std::int64_t> snapshot_ids(store::Database& db) {
  store::Statement st(db, "SELECT snapshot_id FROM snapshots ORDER BY snapshot_id");
  std::vector<std::int64_t> ids;
  while (st.step()) ids.push_back(st.column_int(0));
  return ids;
}

// --- analyze -------------------------------------------------------------------------------

TEST_F(NetanDb, AnalyzeTwiceIsANoOpAndNewParametersMakeASecondAnalysis) {
  const std::string db = copy_of_bed();
  auto r = netan(dir_, {"analyze", "--db", db, "--jobs", "2"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(count_rows(db, "SELECT count(*) FROM network_metrics"), 9);
  // 31 thresholds per snapshot, one row each.
  EXPECT_EQ(count_rows(db, "SELECT count(*) FROM force_networks"), 9 * 31);
  const std::int64_t polygons = count_rows(db, "SELECT count(*) FROM polygon_counts");
  const std::int64_t bins = count_rows(db, "SELECT count(*) FROM force_histograms");
  const std::string before = bytes_of(db);

  r = netan(dir_, {"analyze", "--db", db});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("nothing to do"), std::string::npos) << r.err;
  EXPECT_EQ(bytes_of(db), before);
  r = netan(dir_, {"analyze", "--db", db, "--fstar", "0:30:1", "--bin-width", "0.5"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(count_rows(db, "SELECT count(*) FROM analyses"), 2);
  EXPECT_EQ(count_rows(db, "SELECT count(*) FROM network_metrics WHERE analysis_id = 1"), 9);
  EXPECT_EQ(count_rows(db, "SELECT count(*) FROM network_metrics WHERE analysis_id = 2"), 9);
  EXPECT_EQ(count_rows(db, "SELECT count(*) FROM polygon_counts WHERE analysis_id = 1"), polygons);
  EXPECT_EQ(count_rows(db, "SELECT count(*) FROM force_histograms WHERE analysis_id = 1"), bins);
  EXPECT_EQ(count_rows(db, "SELECT count(*) FROM force_networks WHERE analysis_id = 2"), 9 * 31);

  // The same grid spelt differently (a reversed list) is the same analysis.
  r = netan(dir_, {"analyze", "--db", db, "--fstar",
                   "30,29,28,27,26,25,24,23,22,21,20,19,18,"
                   "17,16,15,14,13,12,11,10,9,8,7,6,5,4,3,2,1,0",
                   "--bin-width", "0.5"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("nothing to do"), std::string::npos) << r.err;
  EXPECT_EQ(count_rows(db, "SELECT count(*) FROM analyses"), 2);
}

TEST_F(NetanDb, AnalyzeOneRunThenTheRestCompletesWithoutDuplicates) {
  const std::string db = copy_of_bed();
  // A second run in the same database.
  auto r = run_process(
      {GN_TAPSIM, "--db", db, "--n", "24", "--width", "4.39", "--gamma", "2", "--taps", "2", "-q"},
      dir_.file("tapsim2"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = netan(dir_, {"analyze", "--db", db, "--run", "2", "-q"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(count_rows(db, "SELECT count(*) FROM network_metrics"), 3);
  EXPECT_EQ(count_rows(db,
                       "SELECT count(*) FROM network_metrics JOIN snapshots USING "
                       "(snapshot_id) WHERE run_id = 2"),
            3);
  r = netan(dir_, {"analyze", "--db", db, "-q"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(count_rows(db, "SELECT count(*) FROM network_metrics"), 12);
  EXPECT_EQ(count_rows(db, "SELECT count(*) FROM analyses"), 1);
}

TEST_F(NetanDb, ResultsDoNotDependOnTheNumberOfJobs) {
  const std::string db1 = copy_of_bed("j1.db"), db2 = copy_of_bed("j2.db");
  ASSERT_EQ(netan(dir_, {"analyze", "--db", db1, "--jobs", "1", "-q"}).exit_code, 0);
  ASSERT_EQ(netan(dir_, {"analyze", "--db", db2, "--jobs", "2", "-q"}).exit_code, 0);
  store::Database a(db1, store::OpenMode::ReadOnly), b(db2, store::OpenMode::ReadOnly);
  store::MetricStore ma(a), mb(b);
  const auto ids = snapshot_ids(a);
  ASSERT_EQ(ids.size(), 9u);
  for (std::int64_t id : ids) {
    const auto ra = ma.read(id, 1), rb = mb.read(id, 1);
    ASSERT_TRUE(ra.has_value() && rb.has_value()) << id;
    EXPECT_EQ(*ra, *rb) << "snapshot " << id;  // every row, every double bit for bit
    EXPECT_EQ(ra->force_networks.size(), 31u);
  }
}

TEST_F(NetanDb, AnalyzeStoresTheHexaticOrderOfThePhiSlabAndTheBed) {
  const std::string db = copy_of_bed();
  ASSERT_EQ(netan(dir_, {"analyze", "--db", db, "-q"}).exit_code, 0);
  store::Database d(db, store::OpenMode::ReadOnly);
  store::SnapshotStore snapshots(d);
  store::MetricStore metrics(d);
  int slab_smaller = 0;
  for (const std::int64_t id : snapshot_ids(d)) {
    // Recomputed here from the stored grains, over every pair, and the phi slab by its
    // definition: column_height / 2 high (the height tapsim stored), centred on the centre of
    // mass weighted by area (r^2, the grains' mass).
    const store::Snapshot s = snapshots.read(id);
    test::Disks disks;
    double area = 0.0, moment = 0.0;
    for (const store::ParticleRow& p : s.particles) {
      disks.x.push_back(p.x);
      disks.y.push_back(p.y);
      disks.r.push_back(p.r);
      area += p.r * p.r;
      moment += p.r * p.r * p.y;
    }
    ASSERT_TRUE(s.meta.column_height.has_value());
    const double lo = moment / area - *s.meta.column_height / 4.0;
    const double hi = moment / area + *s.meta.column_height / 4.0;
    const test::ReferenceOrder order = test::hexatic_by_all_pairs(disks, 1.2);
    const auto slab =
        test::reference_region(order, [&](int i) { return disks.y[i] >= lo && disks.y[i] <= hi; });
    const auto bed = test::reference_region(order, [](int) { return true; });
    ASSERT_TRUE(slab && bed) << id;
    int in_slab = 0;
    for (const double y : disks.y) in_slab += y >= lo && y <= hi;
    slab_smaller += in_slab < static_cast<int>(disks.y.size());

    const auto m = metrics.read(id, 1);
    ASSERT_TRUE(m.has_value()) << id;
    // The same grains (the slab's bounds come from the DEM's arithmetic in netan and from this one
    // here: they differ by rounding at most, and no grain lies that close to a bound). psi6 by
    // two formulas for exp(6 i theta) (the reference's trigonometry, netan's powers of the unit
    // bond), which round by a few 1e-16 a term: 1e-13 is far above that, far below any real
    // difference. The crystalline fractions count the same grains: exact.
    ASSERT_TRUE(m->network.psi6_slab && m->network.psi6_bed) << id;
    EXPECT_NEAR(*m->network.psi6_slab, slab->mean_psi6, 1e-13) << id;
    EXPECT_EQ(m->network.crystalline_slab, slab->crystalline) << id;
    EXPECT_NEAR(*m->network.psi6_bed, bed->mean_psi6, 1e-13) << id;
    EXPECT_EQ(m->network.crystalline_bed, bed->crystalline) << id;
  }
  EXPECT_EQ(slab_smaller, 9) << "the slab of every snapshot leaves grains out";
}

/// A hexagon of 7 touching grains (centre + 6 around) at height 10, spokes carrying F_n = 2,
/// rim contacts F_n = 1, plus a floor contact of grain 1 with F_n = 3 (not an edge, but in Sigma).
store::Snapshot hexagon_snapshot(std::int64_t run) {
  store::Snapshot s;
  s.meta.run_id = run;
  s.meta.seq = 1;
  s.meta.gamma = 1.0;
  s.meta.phi = 0.8;
  s.meta.n_particles = 7;
  s.meta.box_width = 4.0;
  s.meta.column_height = 11.0;
  const double cx = 2.0, cy = 10.0;
  s.particles.push_back({0, cx, cy, 0.5, 0, 0, 0, 0, 0, 0, 0});
  for (int k = 0; k < 6; ++k) {
    const double a = k * std::numbers::pi / 3.0;
    s.particles.push_back({k + 1, cx + std::cos(a), cy + std::sin(a), 0.5, 0, 0, 0, 0, 0, 0, 0});
  }
  auto contact = [&](int i, int j, double fn) {
    const auto& p = s.particles[i];
    const auto& q = s.particles[j];
    s.contacts.push_back({i, j, fn, 0.0, 0.0, 0.5 * (p.x + q.x), 0.5 * (p.y + q.y)});
  };
  for (int k = 1; k <= 6; ++k) contact(0, k, 2.0);
  for (int k = 1; k <= 6; ++k) contact(std::min(k, k % 6 + 1), std::max(k, k % 6 + 1), 1.0);
  const auto& g = s.particles[1];
  s.contacts.push_back({1, -1, 3.0, 0.0, 0.0, g.x, g.y - 0.5});
  s.meta.n_contacts = static_cast<std::int64_t>(s.contacts.size());
  return s;
}

TEST(NetanAnalyze, HexagonMatchesAnIndependentComputation) {
  TempDir dir;
  const std::string path = dir.file("hex.db");
  store::Snapshot hex;
  std::int64_t id = 0;
  {
    store::Database db(path, store::OpenMode::ReadWrite);
    const auto run = store::RunStore(db).create("tapsim", 1, "test", {}, {});
    hex = hexagon_snapshot(run);
    id = store::SnapshotStore(db).write(hex);
  }
  const auto r = netan(dir, {"analyze", "--db", path, "--fstar", "0,1", "--jobs", "1"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  store::Database db(path, store::OpenMode::ReadOnly);
  const auto m = store::MetricStore(db).read(id, 1);
  ASSERT_TRUE(m.has_value());
  const store::NetworkMetricsRow& n = m->network;
  EXPECT_EQ(n.n_nodes, 7);
  EXPECT_EQ(n.n_edges, 12);  // the floor contact is not an edge
  EXPECT_EQ(n.mean_degree, 24.0 / 7.0);
  EXPECT_EQ(n.n_components, 1);
  EXPECT_EQ(n.giant_size, 7);
  // 12 pairs at distance 1, the other 9 rim pairs at distance 2 through the centre.
  EXPECT_EQ(n.sum_dist, 12 + 9 * 2);
  EXPECT_EQ(n.n_pairs, 21);
  EXPECT_EQ(n.mean_path, 30.0 / 21.0);
  EXPECT_EQ(n.diameter, 2);
  EXPECT_EQ(n.mean_fn, 18.0 / 12.0);  // the hexagon is in the default force slab 5..15

  // Sigma from its definition: each grain of the region, each of its contacts, -r (x) F
  // (compression positive).
  double sxx = 0, sxy = 0, syx = 0, syy = 0;
  for (const store::ContactRow& c : hex.contacts) {
    for (const std::int64_t g : {c.i, c.j}) {
      if (g < 0) continue;
      const auto& p = hex.particles[g];
      // n from j (or the wall) to i; the force on i is fn n, on j -fn n.
      double nx, ny;
      if (c.j >= 0) {
        nx = hex.particles[c.i].x - hex.particles[c.j].x;
        ny = hex.particles[c.i].y - hex.particles[c.j].y;
      } else {
        nx = p.x - c.cx;
        ny = p.y - c.cy;
      }
      const double len = std::hypot(nx, ny);
      const double sign = g == c.i ? 1.0 : -1.0;
      const double fx = sign * c.fn * nx / len, fy = sign * c.fn * ny / len;
      const double rx = c.cx - p.x, ry = c.cy - p.y;
      sxx -= rx * fx;
      sxy -= rx * fy;
      syx -= ry * fx;
      syy -= ry * fy;
    }
  }
  EXPECT_NEAR(n.sigma_xx, sxx, 1e-12);
  EXPECT_NEAR(n.sigma_xy, sxy, 1e-12);
  EXPECT_NEAR(n.sigma_yx, syx, 1e-12);
  EXPECT_NEAR(n.sigma_yy, syy, 1e-12);
  EXPECT_NEAR(n.sigma_trace, (6 * 2.0 + 6 * 1.0) + 1.5, 1e-12);  // sum fn |r|, |r| = 1/2
  EXPECT_EQ(n.sigma_trace, n.sigma_xx + n.sigma_yy);

  // Polygons: 6 triangles, each with two spokes and one rim edge.
  std::vector<store::PolygonCountRow> contact_polys, star_polys;
  for (const auto& p : m->polygons) {
    if (p.fstar == store::kContactNetworkFstar) contact_polys.push_back(p);
    if (p.fstar == 1.0) star_polys.push_back(p);
  }
  ASSERT_EQ(contact_polys.size(), 1u);
  EXPECT_EQ(contact_polys[0].sides, 3);
  EXPECT_EQ(contact_polys[0].count, 6);
  EXPECT_NEAR(contact_polys[0].mean_fn, 5.0 / 3.0, 1e-15);
  EXPECT_TRUE(star_polys.empty());  // at f* = 1 only the spokes (2 > 1.5) remain: a star

  ASSERT_EQ(m->force_networks.size(), 2u);
  const auto& f0 = m->force_networks[0];
  EXPECT_EQ(f0.fstar, 0.0);
  EXPECT_EQ(f0.n_edges, 12);
  EXPECT_EQ(f0.sum_dist, 30);
  const auto& f1 = m->force_networks[1];
  EXPECT_EQ(f1.fstar, 1.0);
  EXPECT_EQ(f1.threshold, 1.5);
  EXPECT_EQ(f1.n_edges, 6);
  EXPECT_EQ(f1.n_nodes, 7);
  EXPECT_EQ(f1.giant_size, 7);
  EXPECT_EQ(f1.n_clusters, 1);
  EXPECT_EQ(f1.sum_dist, 6 * 1 + 15 * 2);  // star: centre-leaf pairs 1, leaf-leaf pairs 2
  EXPECT_EQ(f1.n_pairs, 21);
  EXPECT_EQ(f1.diameter, 2);

  // P(f_n): f_n = 2/1.5 (6 contacts) and 1/1.5 (6 contacts), bins of 0.1.
  std::int64_t total = 0;
  for (const auto& h : m->histogram) {
    total += h.count;
    if (h.count > 0) {
      EXPECT_TRUE(h.bin == 6 || h.bin == 13) << h.bin;
      EXPECT_EQ(h.count, 6);
      EXPECT_NEAR(h.density, 6.0 / (12 * 0.1), 1e-12);
    }
  }
  EXPECT_EQ(total, 12);
  EXPECT_EQ(m->histogram.back().bin, 13);
}

TEST(NetanAnalyze, ASlabRegionKeepsOnlyTheGrainsWhoseCentresLieInIt) {
  TempDir dir;
  const std::string path = dir.file("hex.db");
  {
    store::Database db(path, store::OpenMode::ReadWrite);
    const auto run = store::RunStore(db).create("tapsim", 1, "test", {}, {});
    store::SnapshotStore(db).write(hexagon_snapshot(run));
  }
  // y in [9.5, 10.5]: the centre and grains 1 and 4 (on the x axis) — a path of 3 nodes.
  const auto r = netan(dir, {"analyze", "--db", path, "--fstar", "0", "--contact-region",
                             "9.5:10.5", "--force-region", "20:30", "-q"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(count_rows(path, "SELECT n_nodes FROM network_metrics"), 3);
  EXPECT_EQ(count_rows(path, "SELECT n_edges FROM network_metrics"), 2);
  EXPECT_EQ(count_rows(path, "SELECT diameter FROM network_metrics"), 2);
  EXPECT_EQ(count_rows(path,
                       "SELECT count(*) FROM network_metrics WHERE mean_fn = 0 AND"
                       " sigma_trace = 0"),
            1);  // nothing in the force region
}

TEST(NetanAnalyze, AnEulerViolationFailsNamingTheSnapshotAndKeepsEarlierOnes) {
  TempDir dir;
  const std::string path = dir.file("bad.db");
  std::int64_t bad = 0;
  {
    store::Database db(path, store::OpenMode::ReadWrite);
    const auto run = store::RunStore(db).create("tapsim", 1, "test", {}, {});
    store::SnapshotStore snaps(db);
    snaps.write(hexagon_snapshot(run));
    // Two crossing contacts: a square's diagonals, 0-2 and 1-3, plus its sides.
    store::Snapshot s;
    s.meta.run_id = run;
    s.meta.seq = 2;
    s.meta.n_particles = 4;
    s.meta.box_width = 4.0;
    s.particles = {{0, 1, 1, 0.75, 0, 0, 0, 0, 0, 0, 0},
                   {1, 2, 1, 0.75, 0, 0, 0, 0, 0, 0, 0},
                   {2, 2, 2, 0.75, 0, 0, 0, 0, 0, 0, 0},
                   {3, 1, 2, 0.75, 0, 0, 0, 0, 0, 0, 0}};
    for (auto [i, j] : {std::pair{0, 1}, {1, 2}, {2, 3}, {0, 3}, {0, 2}, {1, 3}})
      s.contacts.push_back({i, j, 1.0, 0.0, 0.0, 0.0, 0.0});
    s.meta.n_contacts = 6;
    bad = snaps.write(s);
  }
  const auto r = netan(dir, {"analyze", "--db", path, "--fstar", "0", "--jobs", "2", "-q"});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find(fmt::format("snapshot {}", bad)), std::string::npos) << r.err;
  EXPECT_EQ(count_lines(r.err), 1) << r.err;
  EXPECT_EQ(count_rows(path, "SELECT count(*) FROM network_metrics"), 1);
}

TEST(NetanAnalyze, APeriodicSnapshotUsesTheTorusAndTheWholeBox) {
  // A 4 x 4 square lattice of touching grains in a 4 x 4 periodic box: 32 contacts, 16 squares
  // on the torus.
  TempDir dir;
  const std::string path = dir.file("torus.db");
  std::int64_t id = 0;
  {
    store::Database db(path, store::OpenMode::ReadWrite);
    const auto run = store::RunStore(db).create("compress", 1, "test", {}, {});
    store::Snapshot s;
    s.meta.run_id = run;
    s.meta.n_particles = 16;
    s.meta.box_width = 4.0;
    s.meta.box_height = 4.0;
    for (int k = 0; k < 16; ++k)
      s.particles.push_back({k, 0.5 + k % 4, 0.5 + k / 4, 0.5, 0, 0, 0, 0, 0, 0, 0});
    for (int k = 0; k < 16; ++k) {
      const int right = (k % 4 + 1) % 4 + 4 * (k / 4), up = (k + 4) % 16;
      for (const auto& [j, dx, dy] : {std::tuple{right, 0.5, 0.0}, std::tuple{up, 0.0, 0.5}}) {
        const auto& p = s.particles[k];
        s.contacts.push_back({std::min(k, j), std::max(k, j), 1.0, 0.0, 0.0, p.x + dx, p.y + dy});
      }
    }
    s.meta.n_contacts = 32;
    id = store::SnapshotStore(db).write(s);
  }
  // The slab options are ignored for a periodic box: every grain counts.
  const auto r =
      netan(dir, {"analyze", "--db", path, "--fstar", "0", "--contact-region", "0:1", "-q"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  store::Database db(path, store::OpenMode::ReadOnly);
  const auto m = store::MetricStore(db).read(id, 1);
  ASSERT_TRUE(m.has_value());
  EXPECT_EQ(m->network.n_nodes, 16);
  EXPECT_EQ(m->network.n_edges, 32);
  EXPECT_EQ(m->network.diameter, 4);  // torus distance 2 + 2
  EXPECT_EQ(m->network.mean_fn, 1.0);
  ASSERT_FALSE(m->polygons.empty());
  EXPECT_EQ(m->polygons[0].fstar, store::kContactNetworkFstar);
  EXPECT_EQ(m->polygons[0].sides, 4);
  EXPECT_EQ(m->polygons[0].count, 16);
  // Each contact gives fn n (x) n (both grains, |r| = 1/2): 16 along x, 16 along y.
  EXPECT_NEAR(m->network.sigma_xx, 16.0, 1e-12);
  EXPECT_NEAR(m->network.sigma_yy, 16.0, 1e-12);
  EXPECT_NEAR(m->network.sigma_xy, 0.0, 1e-12);
  // The order on the torus: four neighbours at right angles, psi6 = |1 - 1 + 1 - 1| / 4 = 0
  // (exactly: the sixth powers of bonds along the axes are); no crystal. A periodic box has no
  // phi slab: the slab's values are the whole box's.
  EXPECT_EQ(m->network.psi6_bed, 0.0);
  EXPECT_EQ(m->network.crystalline_bed, 0.0);
  EXPECT_EQ(m->network.psi6_slab, m->network.psi6_bed);
  EXPECT_EQ(m->network.crystalline_slab, m->network.crystalline_bed);
}

// The arguments come after "netan"; "DB" stands for the fixture database's path.
class NetanBadInput : public NetanDb, public ::testing::WithParamInterface<BadInput> {};

TEST_P(NetanBadInput, ExitsTwoWithOneLineAndLeavesTheDatabaseUnchanged) {
  const std::string db = copy_of_bed();
  ASSERT_EQ(netan(dir_, {"analyze", "--db", db, "--fstar", "0,1", "-q"}).exit_code, 0);
  const std::string before = bytes_of(db);
  std::vector<std::string> args = GetParam().args;
  for (auto& a : args) {
    if (a == "DB") a = db;
  }
  const auto r = netan(dir_, args);
  test::expect_refused(r, GetParam(), db, before);
}

INSTANTIATE_TEST_SUITE_P(
    Analyze, NetanBadInput,
    ::testing::Values(BadInput{{"analyze", "--db", "DB", "--run", "99"}, "run 99"},
                      BadInput{{"analyze", "--db", "DB", "--fstar", "0:x"}, "0:x"},
                      BadInput{{"analyze", "--db", "DB", "--fstar", "-1"}, "-1"},
                      BadInput{{"analyze", "--db", "DB", "--bin-width", "0"}, "--bin-width"},
                      BadInput{{"analyze", "--db", "DB", "--jobs", "0"}, "--jobs"},
                      BadInput{{"analyze", "--db", "DB", "--contact-region", "3:1"}, "3:1"},
                      BadInput{{"analyze", "--db", "DB", "--force-region", "top"}, "top"},
                      BadInput{{"analyze", "--db", "DB", "--bogus"}, "bogus"}));

INSTANTIATE_TEST_SUITE_P(
    Summary, NetanBadInput,
    ::testing::Values(BadInput{{"summary", "--db", "DB", "--analysis", "7"}, "analysis 7"},
                      BadInput{{"summary", "--db", "DB", "--discard", "2"}, "discard"},
                      BadInput{{"summary", "--db", "DB", "--role", "warmup"}, "warmup"}));

INSTANTIATE_TEST_SUITE_P(
    Transient, NetanBadInput,
    ::testing::Values(BadInput{{"transient", "--db", "DB", "--discard", "-1"}, "--discard"},
                      BadInput{{"transient", "--db", "DB"}, "discard"},
                      BadInput{{"transient", "--db", "DB", "--discard", "2", "--run", "99"},
                               "run 99"}));

INSTANTIATE_TEST_SUITE_P(
    Label, NetanBadInput,
    ::testing::Values(
        BadInput{{"label", "--db", "DB", "--sweep", "s", "--role", "warmup", "--run", "1"},
                 "warmup"},
        BadInput{{"label", "--db", "DB", "--sweep", "s", "--role", "warmup", "--replace"},
                 "warmup"},
        BadInput{{"label", "--db", "DB", "--sweep", "", "--role", "measurement", "--run", "1"},
                 "sweep"},
        BadInput{{"label", "--db", "DB", "--sweep", "s", "--role", "anneal", "--run", "1"},
                 "stage"},
        BadInput{{"label", "--db", "DB", "--sweep", "s", "--role", "anneal", "--stage", "0",
                  "--run", "1"},
                 "stage"},
        BadInput{{"label", "--db", "DB", "--sweep", "s", "--role", "measurement", "--stage", "2",
                  "--run", "1"},
                 "stage"},
        BadInput{{"label", "--db", "DB", "--sweep", "s", "--role", "measurement", "--discard", "-3",
                  "--run", "1"},
                 "--discard"},
        BadInput{{"label", "--db", "DB", "--sweep", "s", "--role", "measurement", "--run", "99"},
                 "run 99"},
        BadInput{{"label", "--db", "DB", "--sweep", "s", "--role", "measurement"}, "--run"},
        BadInput{{"label", "--db", "DB", "--role", "measurement", "--run", "1"}, "sweep"}));

INSTANTIATE_TEST_SUITE_P(
    Export, NetanBadInput,
    ::testing::Values(
        BadInput{{"export", "--db", "DB", "--snapshot", "99", "--format", "csv"}, "snapshot 99"},
        BadInput{{"export", "--db", "DB", "--snapshot", "1", "--format", "pdb"}, "pdb"},
        BadInput{{"export", "--db", "DB", "--format", "csv"}, "snapshot"}));

TEST(NetanAnalyze, MissingForeignAndNewerDatabasesExitTwoUnchanged) {
  TempDir dir;
  const std::string missing = dir.file("missing.db");
  auto r = netan(dir, {"analyze", "--db", missing});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("does not exist"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(missing));

  const std::string text = dir.file("notes.db");
  std::ofstream(text) << "not a database\n";
  r = netan(dir, {"analyze", "--db", text});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(bytes_of(text), "not a database\n");

  const std::string newer = dir.file("newer.db");
  {
    store::Database db(newer, store::OpenMode::ReadWrite);
    db.exec("PRAGMA user_version = 99");
  }
  const std::string before = bytes_of(newer);
  r = netan(dir, {"analyze", "--db", newer});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("newer"), std::string::npos) << r.err;
  EXPECT_EQ(bytes_of(newer), before);
}

// --- summary -------------------------------------------------------------------------------

std::vector<std::string> split(const std::string& line, char sep) {
  std::vector<std::string> out;
  std::stringstream in(line);
  std::string item;
  while (std::getline(in, item, sep)) out.push_back(item);
  if (!line.empty() && line.back() == sep) out.emplace_back();
  return out;
}

/// CSV text -> one map column -> value per data row.
std::vector<std::map<std::string, std::string>> parse_csv(const std::string& text) {
  std::stringstream in(text);
  std::string line;
  std::getline(in, line);
  const auto header = split(line, ',');
  std::vector<std::map<std::string, std::string>> rows;
  while (std::getline(in, line)) {
    const auto cells = split(line, ',');
    EXPECT_EQ(cells.size(), header.size()) << line;
    std::map<std::string, std::string> row;
    for (std::size_t k = 0; k < std::min(cells.size(), header.size()); ++k)
      row[header[k]] = cells[k];
    rows.push_back(row);
  }
  return rows;
}

TEST_F(NetanDb, SummaryMeansAndIntervalsMatchTheStoredRows) {
  const std::string db = copy_of_bed();
  ASSERT_EQ(netan(dir_, {"analyze", "--db", db, "-q"}).exit_code, 0);
  // Without a recorded transient a run's first 500 taps are its transient: no state here.
  auto r = netan(dir_, {"summary", "--db", db, "--csv"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(parse_csv(r.out).empty()) << r.out;

  ASSERT_EQ(netan(dir_, {"transient", "--db", db, "--discard", "2"}).exit_code, 0);
  r = netan(dir_, {"summary", "--db", db, "--csv"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto rows = parse_csv(r.out);
  ASSERT_EQ(rows.size(), 1u) << r.out;
  const auto& row = rows[0];
  EXPECT_EQ(row.at("state_kind"), "tapped");
  EXPECT_EQ(row.at("state_run"), "1");
  EXPECT_EQ(row.at("gamma"), "4");
  EXPECT_EQ(row.at("discard"), "2");
  EXPECT_EQ(row.at("n"), "6");  // taps 3..8
  EXPECT_EQ(row.at("first_seq"), "3");
  EXPECT_EQ(row.at("last_seq"), "8");
  // The same statistics computed here from the stored rows.
  store::Database d(db, store::OpenMode::ReadOnly);
  store::Statement st(d,
                      "SELECT s.phi, m.mean_degree, m.mean_path, m.diameter, m.sigma_trace,"
                      " (SELECT total(count) FROM polygon_counts p WHERE p.snapshot_id ="
                      " m.snapshot_id AND p.analysis_id = 1 AND p.fstar = -1 AND p.sides = 4),"
                      " (SELECT total(count) FROM polygon_counts p WHERE p.snapshot_id ="
                      " m.snapshot_id AND p.analysis_id = 1 AND p.fstar = -1 AND p.sides >= 8),"
                      " m.psi6_slab, m.crystalline_slab, m.psi6_bed, m.crystalline_bed"
                      " FROM network_metrics m JOIN snapshots s USING (snapshot_id)"
                      " WHERE m.analysis_id = 1 AND s.seq > 2 ORDER BY s.seq");
  const std::vector<std::string> names = {
      "phi",    "mean_degree", "mean_path",        "diameter", "sigma_trace",    "n4",
      "n8plus", "psi6_slab",   "crystalline_slab", "psi6_bed", "crystalline_bed"};
  std::vector<std::vector<double>> values(names.size());
  while (st.step()) {
    for (std::size_t q = 0; q < names.size(); ++q)
      values[q].push_back(st.column_double(static_cast<int>(q)));
  }
  ASSERT_EQ(values[0].size(), 6u);
  for (std::size_t q = 0; q < names.size(); ++q) {
    double mean = 0, ss = 0;
    for (double v : values[q]) mean += v / 6.0;
    for (double v : values[q]) ss += (v - mean) * (v - mean);
    const double ci_paper = 1.96 * std::sqrt(ss / 5.0) / std::sqrt(6.0);
    const double tol = 1e-12 * (1.0 + std::abs(mean));
    EXPECT_NEAR(std::stod(row.at(names[q] + "_mean")), mean, tol) << names[q];
    if (ss == 0.0) {  // the same in every snapshot: no CI (empty), not 0
      EXPECT_EQ(row.at(names[q] + "_ci_paper"), "") << names[q];
      continue;
    }
    EXPECT_NEAR(std::stod(row.at(names[q] + "_ci_paper")), ci_paper, tol) << names[q];
    // The correlation-aware CI is the paper's times sqrt(2 tau), tau >= 1/2; six taps are far
    // too few to trust it (n_eff < 40).
    const double tau = std::stod(row.at(names[q] + "_tau"));
    EXPECT_GE(tau, 0.5) << names[q];
    EXPECT_NEAR(std::stod(row.at(names[q] + "_ci")), ci_paper * std::sqrt(2.0 * tau), tol)
        << names[q];
    EXPECT_NEAR(std::stod(row.at(names[q] + "_n_eff")), 6.0 / (2.0 * tau), tol) << names[q];
    EXPECT_EQ(row.at(names[q] + "_reliable"), "0") << names[q];
  }

  // The halves for the stationarity check: taps 3..5 and 6..8, each with its own mean.
  store::Statement halves(d,
                          "SELECT part, n, first_seq, last_seq, phi_mean FROM state_part_summary"
                          " WHERE analysis_id = 1 AND part > 0 ORDER BY part");
  for (int part = 1; part <= 2; ++part) {
    ASSERT_TRUE(halves.step());
    EXPECT_EQ(halves.column_int(0), part);
    EXPECT_EQ(halves.column_int(1), 3);
    EXPECT_EQ(halves.column_int(2), 3 * part);
    EXPECT_EQ(halves.column_int(3), 3 * part + 2);
    const double mean =
        (values[0][3 * part - 3] + values[0][3 * part - 2] + values[0][3 * part - 1]) / 3.0;
    EXPECT_NEAR(halves.column_double(4), mean, 1e-12);
  }
  EXPECT_FALSE(halves.step());

  // A new transient replaces the old one: taps 6..8.
  ASSERT_EQ(netan(dir_, {"transient", "--db", db, "--discard", "5", "--run", "1"}).exit_code, 0);
  r = netan(dir_, {"summary", "--db", db, "--csv"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto shorter = parse_csv(r.out);
  ASSERT_EQ(shorter.size(), 1u) << r.out;
  EXPECT_EQ(shorter[0].at("n"), "3");
  EXPECT_EQ(shorter[0].at("first_seq"), "6");

  // The table names the analysis and every quantity.
  r = netan(dir_, {"summary", "--db", db});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* label : {"analysis 1", "φ", "⟨k⟩", "⟨l⟩", "D", "8+ polygons", "Tr Σ",
                            "ψ6 (φ slab)", "crystalline (bed)", "paper"})
    EXPECT_NE(r.out.find(label), std::string::npos) << label;
}

TEST_F(NetanDb, SummaryOfAnAnalysisWithoutTheOrderShowsNoValueNotZero) {
  // An analysis made before the order was stored (schema 010) has NULL there; as if so.
  const std::string db = copy_of_bed();
  ASSERT_EQ(netan(dir_, {"analyze", "--db", db, "-q"}).exit_code, 0);
  {
    store::Database d(db, store::OpenMode::Update);
    d.exec(
        "UPDATE network_metrics SET psi6_slab = NULL, crystalline_slab = NULL, psi6_bed = NULL,"
        " crystalline_bed = NULL");
  }
  ASSERT_EQ(netan(dir_, {"transient", "--db", db, "--discard", "2"}).exit_code, 0);
  auto r = netan(dir_, {"summary", "--db", db, "--csv"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto rows = parse_csv(r.out);
  ASSERT_EQ(rows.size(), 1u) << r.out;
  EXPECT_NE(rows[0].at("mean_degree_mean"), "");
  for (const char* q : {"psi6_slab", "crystalline_slab", "psi6_bed", "crystalline_bed"})
    for (const char* c : {"_mean", "_ci", "_ci_paper", "_tau", "_n_eff", "_reliable"})
      EXPECT_EQ(rows[0].at(std::string(q) + c), "") << q << c;
  r = netan(dir_, {"summary", "--db", db, "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("\"psi6_slab_mean\": null"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"crystalline_bed_reliable\": null"), std::string::npos) << r.out;
  r = netan(dir_, {"summary", "--db", db});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto line = r.out.find("ψ6 (φ slab)");
  ASSERT_NE(line, std::string::npos) << r.out;
  EXPECT_EQ(r.out.substr(line, r.out.find('\n', line) - line).find('0'), std::string::npos)
      << "no number where the order is missing: " << r.out;
}

/// The rows of sweep_runs as text, in run order (NULL as "-").
std::string labels_of(const std::string& db) {
  store::Database d(db, store::OpenMode::ReadOnly);
  store::Statement st(d,
                      "SELECT run_id, coalesce(sweep, '-'), coalesce(role, '-'),"
                      " coalesce(stage, '-'), coalesce(discard, '-') FROM sweep_runs"
                      " ORDER BY run_id");
  std::string out;
  while (st.step())
    out += fmt::format("{} {} {} {} {}\n", st.column_int(0), st.column_text(1), st.column_text(2),
                       st.column_text(3), st.column_text(4));
  return out;
}

TEST_F(NetanDb, LabelRecordsSweepRoleAndTransientAndSummarySelectsByThem) {
  const std::string db = copy_of_bed();
  ASSERT_EQ(netan(dir_, {"analyze", "--db", db, "-q"}).exit_code, 0);
  const std::vector<std::string> label = {"label",  "--db",        db,          "--sweep", "quick",
                                          "--role", "measurement", "--discard", "2",       "--run",
                                          "1"};
  auto r = netan(dir_, label);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(labels_of(db), "1 quick measurement - 2\n");
  // Labelling again with the same arguments changes nothing.
  ASSERT_EQ(netan(dir_, label).exit_code, 0);
  EXPECT_EQ(labels_of(db), "1 quick measurement - 2\n");

  // netan summary selects the state by its sweep and role: taps 3..8.
  r = netan(dir_, {"summary", "--db", db, "--csv", "--sweep", "quick", "--role", "measurement"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto rows = parse_csv(r.out);
  ASSERT_EQ(rows.size(), 1u) << r.out;
  EXPECT_EQ(rows[0].at("sweep"), "quick");
  EXPECT_EQ(rows[0].at("role"), "measurement");
  EXPECT_EQ(rows[0].at("n"), "6");
  for (const std::vector<std::string>& other :
       {std::vector<std::string>{"--sweep", "paper"}, {"--role", "anneal"}}) {
    std::vector<std::string> args = {"summary", "--db", db, "--csv"};
    args.insert(args.end(), other.begin(), other.end());
    r = netan(dir_, args);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(parse_csv(r.out).empty()) << other[1] << ": " << r.out;
  }
  r = netan(dir_, {"summary", "--db", db, "--sweep", "quick"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("[sweep quick, measurement]"), std::string::npos) << r.out;

  // A refused label (bad role) exits 2 and leaves the labels as they were.
  r = netan(dir_, {"label", "--db", db, "--sweep", "other", "--role", "measured", "--run", "1"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(labels_of(db), "1 quick measurement - 2\n");

  // A new label replaces the role and keeps the transient; --stage numbers the chain.
  ASSERT_EQ(netan(dir_, {"label", "--db", db, "--sweep", "quick", "--role", "anneal", "--stage",
                         "3", "--run", "1"})
                .exit_code,
            0);
  EXPECT_EQ(labels_of(db), "1 quick anneal 3 2\n");
  // --replace without runs clears the sweep's runs of that role; the transient stays.
  ASSERT_EQ(netan(dir_, {"label", "--db", db, "--sweep", "quick", "--role", "anneal", "--replace"})
                .exit_code,
            0);
  EXPECT_EQ(labels_of(db), "1 - - - 2\n");
  r = netan(dir_, {"summary", "--db", db, "--csv"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  rows = parse_csv(r.out);
  ASSERT_EQ(rows.size(), 1u) << r.out;
  EXPECT_EQ(rows[0].at("sweep"), "");
  EXPECT_EQ(rows[0].at("n"), "6");
}

// --- export --------------------------------------------------------------------------------

/// The netan file JSON rebuilt from the rows netan analyze stored for one snapshot.
std::string json_from_rows(const store::SnapshotMetrics& m) {
  network::SnapshotReport r;
  const store::NetworkMetricsRow& n = m.network;
  r.contact.n_nodes = static_cast<int>(n.n_nodes);
  r.contact.n_edges = static_cast<int>(n.n_edges);
  r.contact.mean_degree = n.mean_degree;
  r.contact.n_components = static_cast<int>(n.n_components);
  r.contact.giant_size = static_cast<int>(n.giant_size);
  r.contact.paths = {static_cast<std::uint64_t>(n.sum_dist), static_cast<std::uint64_t>(n.n_pairs),
                     static_cast<int>(n.diameter)};
  auto census = [&](double fstar) {
    network::PolygonCounts c;
    for (const auto& p : m.polygons) {
      if (p.fstar == fstar)
        c.by_class[network::PolygonCounts::class_of(static_cast<int>(p.sides))].count +=
            static_cast<int>(p.count);
    }
    return c;
  };
  r.polygons = census(store::kContactNetworkFstar);
  for (const auto& f : m.force_networks) {
    network::ForceNetworkRow row;
    row.fstar = f.fstar;
    row.n_edges = static_cast<int>(f.n_edges);
    row.giant_size = static_cast<int>(f.giant_size);
    row.n_clusters = static_cast<int>(f.n_clusters);
    row.paths = {static_cast<std::uint64_t>(f.sum_dist), static_cast<std::uint64_t>(f.n_pairs),
                 static_cast<int>(f.diameter)};
    row.polygons = census(f.fstar);
    r.force_networks.push_back(row);
  }
  return network::to_json(r);
}

TEST_F(NetanDb, ExportedCsvAnalysedByNetanFileGivesTheStoredAnalysis) {
  const std::string db = copy_of_bed();
  ASSERT_EQ(netan(dir_, {"analyze", "--db", db, "--contact-region", "whole", "--force-region",
                         "whole", "-q"})
                .exit_code,
            0);
  store::Database d(db, store::OpenMode::ReadOnly);
  for (const std::int64_t id : {std::int64_t{1}, std::int64_t{9}}) {
    const std::string prefix = dir_.file(fmt::format("s{}", id));
    auto r = netan(dir_, {"export", "--db", db, "--snapshot", std::to_string(id), "--format", "csv",
                          "-o", prefix});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    r = netan(dir_,
              {"file", "--disks", prefix + "_disks.csv", "--contacts", prefix + "_contacts.csv"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto stored = store::MetricStore(d).read(id, 1);
    ASSERT_TRUE(stored.has_value());
    ASSERT_GT(stored->network.n_edges, 20);
    EXPECT_EQ(r.out, json_from_rows(*stored)) << "snapshot " << id;
  }
}

TEST(NetanFile, PeriodicBoxGivesTheTorusNetwork) {
  // The 4 x 4 square lattice of touching unit grains in a 4 x 4 periodic box, as CSV: every
  // grain has 4 contacts, 8 of them through the boundary. On the torus: 32 edges, one
  // component, 16 square faces; distances dx + dy with dx, dy in {0, 1, 2, 1}, so per grain
  // 4 (0 + 1 + 2 + 1) * 2 = 32 and over the 120 unordered pairs 16 * 32 / 2 = 256; D = 4.
  TempDir dir;
  const std::string disks = dir.file("disks.csv"), contacts = dir.file("contacts.csv");
  {
    std::ofstream d(disks), c(contacts);
    d << "id,x,y,r\n";
    c << "i,j,fn\n";
    for (int k = 0; k < 16; ++k) {
      d << k << ',' << 0.5 + k % 4 << ',' << 0.5 + k / 4 << ",0.5\n";
      const int right = (k % 4 + 1) % 4 + 4 * (k / 4), up = (k + 4) % 16;
      for (const int j : {right, up}) c << std::min(k, j) << ',' << std::max(k, j) << ",1\n";
    }
  }
  const auto r = netan(dir, {"file", "--disks", disks, "--contacts", contacts, "--periodic", "4",
                             "4", "--fstar", "0"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.rfind("{\"n_nodes\": 16, \"n_edges\": 32, \"mean_degree\": 4, "
                        "\"n_components\": 1, \"giant_size\": 16, \"sum_dist\": 256, "
                        "\"n_pairs\": 120, \"mean_path\": 2.1333333333333333, \"diameter\": 4, "
                        "\"polygons\": {\"3\": 0, \"4\": 16, \"5\": 0, \"6\": 0,",
                        0),
            0u)
      << r.out;
  for (const auto& bad : {std::vector<std::string>{"--periodic", "4"},
                          std::vector<std::string>{"--periodic", "4", "0"}}) {
    std::vector<std::string> args = {"file", "--disks", disks, "--contacts", contacts};
    args.insert(args.end(), bad.begin(), bad.end());
    const auto b = netan(dir, args);
    EXPECT_EQ(b.exit_code, 2) << b.err;
    EXPECT_EQ(count_lines(b.err), 1) << b.err;
    EXPECT_NE(b.err.find("--periodic"), std::string::npos) << b.err;
  }
}

std::vector<std::string> lines_of(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

TEST_F(NetanDb, ExtxyzAndLammpsFilesHaveOneLinePerGrainAndContact) {
  const std::string db = copy_of_bed();
  store::Database d(db, store::OpenMode::ReadOnly);
  const store::Snapshot s = store::SnapshotStore(d).read(5);
  std::size_t pairs = 0;
  for (const auto& c : s.contacts) pairs += c.j >= 0 ? 1 : 0;
  ASSERT_LT(pairs, s.contacts.size());  // the bed has wall contacts, left out of dump local

  const std::string prefix = dir_.file("s5");
  ASSERT_EQ(
      netan(dir_, {"export", "--db", db, "--snapshot", "5", "--format", "extxyz", "-o", prefix})
          .exit_code,
      0);
  const auto xyz = lines_of(prefix + ".extxyz");
  ASSERT_EQ(xyz.size(), 2 + s.particles.size());
  EXPECT_EQ(xyz[0], "24");
  EXPECT_NE(xyz[1].find("Lattice=\"4.39 0 0 0 "), std::string::npos) << xyz[1];
  EXPECT_NE(xyz[1].find("Properties=id:I:1:pos:R:3:radius:R:1:"), std::string::npos);
  // id x y z radius: the grain's stored values, read back exactly.
  const auto first = split(xyz[2], ' ');
  ASSERT_EQ(first.size(), 12u);
  EXPECT_EQ(std::stod(first[1]), s.particles[0].x);
  EXPECT_EQ(std::stod(first[2]), s.particles[0].y);
  EXPECT_EQ(std::stod(first[4]), s.particles[0].r);

  ASSERT_EQ(
      netan(dir_, {"export", "--db", db, "--snapshot", "5", "--format", "lammps", "-o", prefix})
          .exit_code,
      0);
  const auto grains = lines_of(prefix + "_grains.dump");
  ASSERT_EQ(grains.size(), 9 + s.particles.size());
  EXPECT_EQ(grains[0], "ITEM: TIMESTEP");
  EXPECT_EQ(grains[1], std::to_string(s.meta.seq));
  EXPECT_EQ(grains[3], "24");
  EXPECT_EQ(grains[4], "ITEM: BOX BOUNDS ff ff pp");
  EXPECT_EQ(grains[8], "ITEM: ATOMS id type x y z radius vx vy fx fy");
  EXPECT_EQ(split(grains[9], ' ')[0], "1");  // LAMMPS ids start at 1
  const auto local = lines_of(prefix + "_contacts.dump");
  ASSERT_EQ(local.size(), 9 + pairs);
  EXPECT_EQ(local[2], "ITEM: NUMBER OF ENTRIES");
  EXPECT_EQ(local[3], std::to_string(pairs));
  EXPECT_EQ(local[8], "ITEM: ENTRIES id1 id2 fn ft");  // the names netan import reads
  const auto entry = split(local[9], ' ');
  ASSERT_EQ(entry.size(), 4u);
  const auto pair = std::find_if(s.contacts.begin(), s.contacts.end(),
                                 [](const store::ContactRow& c) { return c.j >= 0; });
  EXPECT_EQ(std::stoll(entry[0]), pair->i + 1);
  EXPECT_EQ(std::stoll(entry[1]), pair->j + 1);
  EXPECT_EQ(std::stod(entry[2]), pair->fn);
}

// --- render --------------------------------------------------------------------------------

std::size_t occurrences(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto pos = text.find(what); pos != std::string::npos; pos = text.find(what, pos + 1)) ++n;
  return n;
}

TEST_F(NetanDb, RenderDrawsEveryGrainContactAndPolygon) {
  const std::string db = copy_of_bed();
  ASSERT_EQ(netan(dir_, {"analyze", "--db", db, "--contact-region", "whole", "-q"}).exit_code, 0);
  const std::string svg_path = dir_.file("s6.svg");
  auto r = netan(dir_, {"render", "--db", db, "--snapshot", "6", "-o", svg_path});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string svg = bytes_of(svg_path);
  store::Database d(db, store::OpenMode::ReadOnly);
  const store::Snapshot s = store::SnapshotStore(d).read(6);
  std::size_t pairs = 0;
  double sum_fn = 0.0;
  for (const auto& c : s.contacts) {
    if (c.j >= 0) {
      ++pairs;
      sum_fn += c.fn;
    }
  }
  const auto stored = store::MetricStore(d).read(6, 1);
  ASSERT_TRUE(stored.has_value());
  std::int64_t polygons = 0;
  for (const auto& p : stored->polygons) {
    if (p.fstar == store::kContactNetworkFstar) polygons += p.count;
  }
  ASSERT_GT(polygons, 0);

  // Well formed: one root, every group and text closed, no stray brackets.
  EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
  EXPECT_EQ(occurrences(svg, "<svg "), 1u);
  EXPECT_EQ(svg.substr(svg.size() - 7), "</svg>\n");
  EXPECT_EQ(occurrences(svg, "<g "), occurrences(svg, "</g>"));
  EXPECT_EQ(occurrences(svg, "<text "), occurrences(svg, "</text>"));
  EXPECT_EQ(occurrences(svg, "<"), occurrences(svg, ">"));
  EXPECT_EQ(occurrences(svg, "<circle "), s.particles.size());
  EXPECT_EQ(occurrences(svg, "<line "), pairs);  // wall contacts are not edges
  EXPECT_EQ(occurrences(svg, "<polygon "), static_cast<std::size_t>(polygons));

  // y is flipped: the lowest grain has the largest SVG cy.
  const auto lowest = std::min_element(
      s.particles.begin(), s.particles.end(),
      [](const store::ParticleRow& a, const store::ParticleRow& b) { return a.y < b.y; });
  std::vector<double> cys;
  for (auto pos = svg.find("<circle cx="); pos != std::string::npos;
       pos = svg.find("<circle cx=", pos + 1)) {
    cys.push_back(std::stod(svg.substr(svg.find("cy=\"", pos) + 4)));
  }
  ASSERT_EQ(cys.size(), s.particles.size());
  EXPECT_EQ(cys[lowest - s.particles.begin()], *std::max_element(cys.begin(), cys.end()));
  EXPECT_GT(cys[lowest - s.particles.begin()], *std::min_element(cys.begin(), cys.end()));

  // --fstar 1 adds one red line per contact above the mean force.
  r = netan(dir_, {"render", "--db", db, "--snapshot", "6", "--fstar", "1", "-o", svg_path});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string with_force = bytes_of(svg_path);
  std::size_t strong = 0;
  for (const auto& c : s.contacts)
    strong += c.j >= 0 && c.fn > sum_fn / static_cast<double>(pairs) ? 1 : 0;
  ASSERT_GT(strong, 0u);
  EXPECT_LT(strong, pairs);
  EXPECT_EQ(occurrences(with_force, "<line class=\"force\""), strong);
  EXPECT_EQ(occurrences(with_force, "<line class=\"contact\""), pairs);
}

}  // namespace
}  // namespace gn
