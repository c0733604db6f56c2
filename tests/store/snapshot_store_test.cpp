// Runs and snapshots: exact round trips, atomic writes, parameter matching, ownership.
#include "gn/store/snapshot_store.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "gn/core/error.hpp"
#include "gn/store/run_store.hpp"
#include "temp_dir.hpp"

namespace gn::store {
namespace {

using gn::test::TempDir;

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

Snapshot sample_snapshot(std::int64_t run_id, std::int64_t seq) {
  Snapshot s;
  s.meta.run_id = run_id;
  s.meta.seq = seq;
  s.meta.gamma = 4.0;
  s.meta.phi = 0.8123456789012345;
  s.meta.sim_time = 12.3;
  s.meta.steps = 123000;
  s.meta.relax_time = 9.87;
  s.meta.n_particles = 3;
  s.meta.n_contacts = 2;
  s.meta.box_width = 13.39;
  s.meta.column_height = 2.5;
  // Values whose last bits matter: a subnormal, 1/3, tiny and large exponents.
  const double third = 1.0 / 3.0;
  s.particles = {{0, third, 0.5, 0.5, 1e-17, 1e-310, -2.5e-7, 3.0e3, 0.1, -0.2, 1e-300},
                 {1, 1.5, 0.5, 0.5, 0.0, 0.0, 0.0, 0.0, 0.0, -1.0, 0.0},
                 {2, 1.0, 1.366, 0.5, 2.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0}};
  s.contacts = {{0, 1, 1.25, -0.0625, 1e-9, 1.0, 0.5}, {0, -1, 2.0, 0.01, -3e-12, third, 0.0}};
  return s;
}

TEST(SnapshotStore, RoundTripIsBitExact) {
  TempDir dir;
  Database db(dir.file("r.db"), OpenMode::ReadWrite);
  const auto run = RunStore(db).create("tapsim", 1, "test", {{"gamma", "4"}}, {});
  SnapshotStore store(db);
  const Snapshot in = sample_snapshot(run, 0);
  const auto id = store.write(in);
  const Snapshot out = store.read(id);
  EXPECT_EQ(out.meta.seq, 0);
  EXPECT_TRUE(same_bits(out.meta.phi, in.meta.phi));
  ASSERT_EQ(out.particles.size(), in.particles.size());
  for (std::size_t k = 0; k < in.particles.size(); ++k) {
    const auto& a = in.particles[k];
    const auto& b = out.particles[k];
    EXPECT_EQ(a.id, b.id);
    for (auto field : {&ParticleRow::x, &ParticleRow::y, &ParticleRow::r, &ParticleRow::theta,
                       &ParticleRow::vx, &ParticleRow::vy, &ParticleRow::omega, &ParticleRow::fx,
                       &ParticleRow::fy, &ParticleRow::torque})
      EXPECT_TRUE(same_bits(a.*field, b.*field)) << "particle " << k;
  }
  ASSERT_EQ(out.contacts.size(), 2u);
  // Read back ordered by (i, j): the wall contact (j = -1) comes first.
  EXPECT_EQ(out.contacts[0].j, -1);
  EXPECT_TRUE(same_bits(out.contacts[0].xi, -3e-12));
  EXPECT_TRUE(same_bits(out.contacts[1].ft, -0.0625));
  EXPECT_FALSE(out.meta.pressure.has_value());
  EXPECT_FALSE(out.meta.box_height.has_value());
}

TEST(SnapshotStore, PeriodicBoxPressureAndZComeBack) {
  TempDir dir;
  Database db(dir.file("p.db"), OpenMode::ReadWrite);
  const auto run = RunStore(db).create("compress", 1, "test", {{"n", "3"}}, {});
  SnapshotStore store(db);
  Snapshot in = sample_snapshot(run, 1);
  in.meta.box_height = 13.39;
  in.meta.column_height.reset();
  in.meta.pressure = 1.0 / 7.0;
  in.meta.z = 4.0 / 3.0;
  const Snapshot out = store.read(store.write(in));
  ASSERT_TRUE(out.meta.box_height && out.meta.pressure && out.meta.z);
  EXPECT_TRUE(same_bits(*out.meta.pressure, 1.0 / 7.0));
  EXPECT_TRUE(same_bits(*out.meta.z, 4.0 / 3.0));
  EXPECT_FALSE(out.meta.column_height.has_value());
}

// SQLite stores a REAL with an integral value as an integer, so -0.0 comes back as +0.0.
// That cannot change a trajectory: the sign of a zero reaches no non-zero result in the DEM
// arithmetic (sums, products, comparisons, copysign only of non-zero forces).
TEST(SnapshotStore, NegativeZeroComesBackAsZero) {
  TempDir dir;
  Database db(dir.file("r.db"), OpenMode::ReadWrite);
  const auto run = RunStore(db).create("tapsim", 1, "test", {}, {});
  SnapshotStore store(db);
  Snapshot in = sample_snapshot(run, 0);
  in.particles[0].theta = -0.0;
  const Snapshot out = store.read(store.write(in));
  EXPECT_EQ(out.particles[0].theta, 0.0);
  EXPECT_FALSE(std::signbit(out.particles[0].theta));
}

TEST(SnapshotStore, AFailedWriteLeavesNoPartialSnapshot) {
  TempDir dir;
  Database db(dir.file("r.db"), OpenMode::ReadWrite);
  const auto run = RunStore(db).create("tapsim", 1, "test", {}, {});
  SnapshotStore store(db);
  Snapshot bad = sample_snapshot(run, 1);
  bad.contacts.push_back(bad.contacts.front());  // duplicate primary key: fails at the end
  EXPECT_THROW(store.write(bad), RuntimeError);
  for (const char* table : {"snapshots", "particles", "contacts"}) {
    Statement st(db, std::string("SELECT count(*) FROM ") + table);
    ASSERT_TRUE(st.step());
    EXPECT_EQ(st.column_int(0), 0) << table;
  }
  EXPECT_FALSE(store.last(run).has_value());
}

TEST(SnapshotStore, LastIsTheHighestSeqAndWriteFinalFinishesTheRun) {
  TempDir dir;
  Database db(dir.file("r.db"), OpenMode::ReadWrite);
  RunStore runs(db);
  const auto run = runs.create("tapsim", 1, "test", {}, {});
  SnapshotStore store(db);
  store.write(sample_snapshot(run, 0));
  store.write(sample_snapshot(run, 1));
  EXPECT_EQ(runs.get(run)->status, "running");
  store.write_final(sample_snapshot(run, 2));
  EXPECT_EQ(store.last(run)->meta.seq, 2);
  EXPECT_EQ(store.list(run).size(), 3u);
  EXPECT_EQ(runs.get(run)->status, "finished");
  EXPECT_TRUE(runs.get(run)->finished_at.has_value());
}

TEST(RunStore, FindsARunByExactlyItsParameters) {
  TempDir dir;
  Database db(dir.file("r.db"), OpenMode::ReadWrite);
  RunStore runs(db);
  const Params a{{"gamma", "4"}, {"n", "512"}};
  const Params b{{"gamma", "4.5"}, {"n", "512"}};
  const auto id_a = runs.create("tapsim", 1, "test", a, {});
  runs.create("tapsim", 1, "test", b, {});
  EXPECT_EQ(runs.find("tapsim", a, "")->run_id, id_a);
  EXPECT_EQ(runs.params(id_a), a);
  EXPECT_FALSE(runs.find("tapsim", Params{{"gamma", "4"}}, "").has_value());
  EXPECT_FALSE(runs.find("compress", a, "").has_value());
  EXPECT_EQ(params_key(a), "gamma=4;n=512");
}

TEST(RunStore, FindsTheRunsOfAToolWithOneParameterValue) {
  TempDir dir;
  Database db(dir.file("r.db"), OpenMode::ReadWrite);
  RunStore runs(db);
  const auto first =
      runs.create("import", 0, "test", {{"content_sha256", "ab"}, {"files", "x"}}, {});
  runs.create("import", 0, "test", {{"content_sha256", "cd"}}, {});
  runs.create("tapsim", 1, "test", {{"content_sha256", "ab"}}, {});
  const auto second =
      runs.create("import", 0, "test", {{"content_sha256", "ab"}, {"files", "y"}}, {});
  const auto found = runs.find_by_param("import", "content_sha256", "ab");
  ASSERT_EQ(found.size(), 2U);
  EXPECT_EQ(found[0].run_id, first);
  EXPECT_EQ(found[1].run_id, second);
  EXPECT_TRUE(runs.find_by_param("import", "content_sha256", "ef").empty());
}

TEST(RunStore, ClaimRefusesARunOwnedByALiveProcessOnThisHost) {
  TempDir dir;
  Database db(dir.file("r.db"), OpenMode::ReadWrite);
  RunStore runs(db);
  const auto id = runs.create("tapsim", 1, "test", {}, {});
  // The parent process (the test runner's parent) is alive: pretend it owns the run.
  Statement up(db, "UPDATE runs SET pid = ? WHERE run_id = ?");
  up.bind(1, static_cast<std::int64_t>(getppid())).bind(2, id);
  up.run();
  EXPECT_THROW((void)runs.claim(id), RuntimeError);
  // A dead owner (no such pid) is taken over.
  up.bind(1, std::int64_t{std::numeric_limits<int>::max()}).bind(2, id);
  up.run();
  EXPECT_TRUE(runs.claim(id));
  EXPECT_EQ(runs.get(id)->pid, getpid());
}

TEST(RunStore, ClaimOfARunFinishedMeanwhileTakesNothingOver) {
  // A twin found the run 'running'; its owner then finished it and exited. Taking it over
  // would make the twin write the run's snapshots again.
  TempDir dir;
  Database db(dir.file("r.db"), OpenMode::ReadWrite);
  RunStore runs(db);
  const auto id = runs.create("tapsim", 1, "test", {}, {});
  const std::int64_t dead = std::numeric_limits<int>::max();
  Statement up(db, "UPDATE runs SET pid = ? WHERE run_id = ?");
  up.bind(1, dead).bind(2, id);
  up.run();
  runs.mark_finished(id);
  EXPECT_FALSE(runs.claim(id));
  EXPECT_EQ(runs.get(id)->pid, dead);
  EXPECT_EQ(runs.get(id)->status, "finished");
}

TEST(RunStore, UuidsAreVersion4AndDistinct) {
  const std::string a = make_uuid(), b = make_uuid();
  EXPECT_NE(a, b);
  ASSERT_EQ(a.size(), 36u);
  EXPECT_EQ(a[14], '4');
  EXPECT_NE(std::string("89ab").find(a[19]), std::string::npos);
}

}  // namespace
}  // namespace gn::store
