// Bounded, deterministic fuzzing of the database reader: a small results database with bytes
// flipped, overwritten or cut off is either read or refused with gn::UsageError or
// gn::RuntimeError (exit 2 or 1 in the tools), never a crash or another exception (run under
// ASan/UBSan in CI).
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "gn/core/error.hpp"
#include "gn/core/rng.hpp"
#include "gn/store/database.hpp"
#include "gn/store/metric_store.hpp"
#include "gn/store/run_store.hpp"
#include "gn/store/snapshot_store.hpp"
#include "temp_dir.hpp"

namespace gn::store {
namespace {

using gn::test::TempDir;

/// Mutated files per run: each is written and opened, a few milliseconds under ASan.
constexpr int kIterations = 400;

std::string seed_database(const TempDir& dir) {
  const std::string path = dir.file("seed.db");
  {
    Database db(path, OpenMode::ReadWrite);
    const auto run = RunStore(db).create("tapsim", 1, "test", {{"gamma", "2"}}, {});
    for (int seq = 0; seq < 3; ++seq) {
      Snapshot s;
      s.meta.run_id = run;
      s.meta.seq = seq;
      s.meta.box_width = 4.0;
      for (int k = 0; k < 40; ++k)
        s.particles.push_back({k, 0.5 + k % 4, 0.5 + k / 4, 0.5, 0, 0, 0, 0, 0, 0, 0});
      for (int k = 0; k + 1 < 40; ++k) s.contacts.push_back({k, k + 1, 1.0 + k, 0, 0, 0, 0});
      s.meta.n_particles = 40;
      s.meta.n_contacts = 39;
      SnapshotStore(db).write(s);
    }
    MetricStore(db).ensure_analysis("fuzz", "test", {});
  }
  return gn::test::read_bytes(path);  // the connection closed: no -wal left
}

/// Everything a reader does: open, list runs and snapshots, read each, list pending work.
std::size_t read_everything(const std::string& path) {
  Database db(path, OpenMode::ReadOnly);
  RunStore runs(db);
  SnapshotStore snaps(db);
  std::size_t rows = 0;
  for (std::int64_t id = 1; id <= 3; ++id) {
    if (!runs.get(id)) continue;
    (void)runs.params(id);
    for (const SnapshotMeta& m : snaps.list(id)) {
      const Snapshot s = snaps.read(m.snapshot_id);
      rows += s.particles.size() + s.contacts.size();
    }
  }
  MetricStore metrics(db);
  for (const auto& a : metrics.analyses())
    rows += metrics.pending_snapshots(a.analysis_id, {}).size();
  return rows;
}

TEST(DatabaseFuzz, MutatedFilesAreReadOrRefusedNeverCrash) {
  TempDir dir;
  const std::string seed = seed_database(dir);
  ASSERT_GT(read_everything(dir.file("seed.db")), 0u);
  Rng rng(15);
  int read = 0, refused = 0;
  const std::string path = dir.file("mutant.db");
  for (int k = 0; k < kIterations; ++k) {
    std::string bytes = seed;
    switch (rng.next() % 3) {
      case 0:  // flip a few bytes anywhere (header included)
        for (int f = 1 + static_cast<int>(rng.next() % 8); f > 0; --f)
          bytes[rng.next() % bytes.size()] ^= static_cast<char>(1 + rng.next() % 255);
        break;
      case 1: {  // overwrite a window past the header with noise
        const std::size_t at = 100 + rng.next() % (bytes.size() - 164);
        for (std::size_t b = at; b < at + 64; ++b) bytes[b] = static_cast<char>(rng.next() & 0xff);
        break;
      }
      default:  // cut the file short
        bytes.resize(rng.next() % bytes.size());
        break;
    }
    for (const char* side : {"-wal", "-shm"}) std::filesystem::remove(path + side);
    gn::test::write_bytes(path, bytes);
    try {
      (void)read_everything(path);
      ++read;
    } catch (const UsageError&) {
      ++refused;
    } catch (const RuntimeError&) {
      ++refused;
    }
  }
  EXPECT_GT(read, 0);
  EXPECT_GT(refused, 0);
  RecordProperty("read", read);
  RecordProperty("refused", refused);
}

}  // namespace
}  // namespace gn::store
