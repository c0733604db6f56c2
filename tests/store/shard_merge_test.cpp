// Shard merge: runs stored once by uuid, ids remapped (init-run too), idempotence, overlapping
// shards, conflicting shards refused, bad shards refused before the target is touched.
#include "gn/store/shard_merge.hpp"

#include <gtest/gtest.h>

#include <set>

#include "gn/core/error.hpp"
#include "merge_fixture.hpp"
#include "temp_dir.hpp"

namespace gn::store {
namespace {

using gn::test::copy_database;
using gn::test::id_free_rows;
using gn::test::synthetic_metrics;
using gn::test::synthetic_run;
using gn::test::TempDir;
using gn::test::union_of;

std::int64_t scalar(Database& db, const std::string& sql) {
  Statement st(db, sql);
  st.step();
  return st.column_int(0);
}

/// The sweep of a cluster job: an anneal shard (one run, analysed), and two measurement shards
/// that start as copies of it and add one run each (both get run id 2 in their shard).
struct Sweep {
  TempDir dir;
  std::string anneal = dir.file("anneal.db"), b = dir.file("b.db"), c = dir.file("c.db");
  std::int64_t anneal_run = 0;
  Sweep() {
    {
      Database db(anneal, OpenMode::ReadWrite);
      anneal_run = synthetic_run(db, 8.0, 3);
      synthetic_metrics(db, anneal_run, "fstar=0");
    }
    copy_database(anneal, b);
    copy_database(anneal, c);
    Database db_b(b, OpenMode::ReadWrite);
    synthetic_run(db_b, 2.0, 4, anneal_run);
    Database db_c(c, OpenMode::ReadWrite);
    synthetic_run(db_c, 4.0, 5, anneal_run);
  }
};

TEST(ShardMerge, KnowsEveryTableOfTheSchema) {
  TempDir dir;
  Database db(dir.file("t.db"), OpenMode::ReadWrite);
  Statement st(db,
               "SELECT name FROM sqlite_schema WHERE type = 'table' AND name NOT LIKE 'sqlite_%'");
  std::set<std::string> schema;
  while (st.step()) schema.insert(st.column_text(0));
  const std::set<std::string> merged(merged_tables().begin(), merged_tables().end());
  EXPECT_EQ(schema, merged);
}

TEST(ShardMerge, StoresTheSharedAnnealOnceAndRemapsIds) {
  Sweep sw;
  // The target already has a run, a snapshot and an analysis of its own, so that every id of
  // the shards collides with one of the target's.
  const std::string target = sw.dir.file("target.db");
  {
    Database db(target, OpenMode::ReadWrite);
    const auto own = synthetic_run(db, 1.0, 2);
    synthetic_metrics(db, own, "fstar=1");
  }
  const auto before = id_free_rows(target);
  Database db(target, OpenMode::ReadWrite);
  const auto counts = merge_shards(db, {sw.b, sw.c});
  EXPECT_EQ(counts.runs, 3);               // anneal once, b's and c's runs
  EXPECT_EQ(counts.snapshots, 4 + 5 + 6);  // seq 0..taps of each
  EXPECT_EQ(counts.analyses, 1);           // fstar=0 (the target has fstar=1)
  EXPECT_EQ(counts.metrics, 4);            // the anneal's snapshots, once
  EXPECT_EQ(counts.finished, 0);
  std::vector<std::string> expected = before;
  for (auto& r : union_of({sw.b, sw.c})) expected.push_back(r);
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(id_free_rows(target), expected);

  // The measurement runs' init-run names the anneal's id in the target, and their params_key
  // is the canonical key of their rewritten parameters.
  const auto anneal_id = scalar(db, "SELECT run_id FROM runs WHERE params_key LIKE '%gamma=8%'");
  EXPECT_NE(anneal_id, sw.anneal_run);
  EXPECT_EQ(scalar(db, fmt::format("SELECT count(*) FROM run_params WHERE name = 'init-run' AND "
                                   "value = '{}'",
                                   anneal_id)),
            2);
  RunStore runs(db);
  for (std::int64_t id = 1; id <= 4; ++id)
    EXPECT_EQ(runs.get(id)->params_key, params_key(runs.params(id)));
  EXPECT_EQ(scalar(db, "SELECT count(*) FROM runs"), 4);
}

TEST(ShardMerge, MergingAgainAddsNothing) {
  Sweep sw;
  const std::string target = sw.dir.file("target.db");
  Database db(target, OpenMode::ReadWrite);
  merge_shards(db, {sw.b});
  const auto once = id_free_rows(target);
  const auto again = merge_shards(db, {sw.b, sw.b, sw.anneal});
  EXPECT_EQ(again.runs + again.snapshots + again.analyses + again.metrics + again.finished, 0);
  EXPECT_EQ(id_free_rows(target), once);
  EXPECT_EQ(once, id_free_rows(sw.b));
}

TEST(ShardMerge, AnOverlappingLaterShardAddsItsNewTapsAndFinishesTheRun) {
  // A task's shard copied back after 2 of its 4 taps (run still running), then the final one.
  TempDir dir;
  const std::string partial = dir.file("partial.db"), full = dir.file("full.db");
  {
    Database db(partial, OpenMode::ReadWrite);
    synthetic_run(db, 2.0, 2, 0, false);
  }
  copy_database(partial, full);
  {
    Database db(full, OpenMode::ReadWrite);
    SnapshotStore snaps(db);
    snaps.write(gn::test::synthetic_snapshot(1, 3, 2.0));
    snaps.write_final(gn::test::synthetic_snapshot(1, 4, 2.0));
  }
  const std::string target = dir.file("target.db");
  Database db(target, OpenMode::ReadWrite);
  const auto first = merge_shards(db, {partial});
  EXPECT_EQ(first.snapshots, 3);
  const auto second = merge_shards(db, {full, partial});
  EXPECT_EQ(second.runs, 0);
  EXPECT_EQ(second.snapshots, 2);
  EXPECT_EQ(second.finished, 1);
  EXPECT_EQ(id_free_rows(target), id_free_rows(full));
}

TEST(ShardMerge, RefusesAShardThatDisagreesAndLeavesTheTargetAsItWas) {
  Sweep sw;
  const std::string target = sw.dir.file("target.db"), bad = sw.dir.file("bad.db");
  copy_database(sw.b, bad);
  {
    Database db(bad, OpenMode::ReadWrite);
    db.exec("UPDATE snapshots SET phi = phi + 1e-12 WHERE seq = 1 AND run_id = 1");
  }
  Database db(target, OpenMode::ReadWrite);
  merge_shards(db, {sw.c});
  const auto before = id_free_rows(target);
  EXPECT_THROW(merge_shards(db, {sw.b, bad}), UsageError);
  EXPECT_EQ(id_free_rows(target), before);  // b's run was merged, then rolled back with bad's
  {
    Database other(bad, OpenMode::ReadWrite);
    other.exec("UPDATE snapshots SET phi = phi - 1e-12 WHERE seq = 1 AND run_id = 1");
    other.exec("UPDATE run_params SET value = '7' WHERE name = 'taps' AND run_id = 1");
  }
  EXPECT_THROW(merge_shards(db, {bad}), UsageError);  // same uuid, other parameters
  EXPECT_EQ(id_free_rows(target), before);
}

// Shards whose runs of the same parameters, and analyses of the same key, were made by code of
// different identities: kept apart (runs are keyed by uuid, analyses by key and identity), each
// with its identities and build and the metric rows of its own analysis. A run whose uuid the
// target holds with another model is refused: only a hand edit gives one.
TEST(ShardMerge, KeepsRunsAndAnalysesOfOtherIdentitiesApartAndCarriesTheIdentities) {
  TempDir dir;
  const std::string a = dir.file("a.db"), b = dir.file("b.db"), target = dir.file("t.db");
  for (const auto& [path, digit] : {std::pair{a, 'a'}, std::pair{b, 'b'}}) {
    Database db(path, OpenMode::ReadWrite);
    const std::string build = std::string(12, digit);
    const auto run =
        synthetic_run(db, 2.0, 2, 0, true, 6, {fmt::format("dem-00000000000{}", digit), build});
    synthetic_metrics(db, run, "fstar=0", {fmt::format("net-00000000000{}", digit), build});
  }
  Database db(target, OpenMode::ReadWrite);
  merge_shards(db, {a, b});
  {
    Statement runs(db,
                   "SELECT group_concat(model_identity || ' ' || build, ', ') FROM (SELECT * FROM "
                   "runs ORDER BY run_id)");
    ASSERT_TRUE(runs.step());
    EXPECT_EQ(runs.column_text(0), "dem-00000000000a aaaaaaaaaaaa, dem-00000000000b bbbbbbbbbbbb");
    EXPECT_EQ(scalar(db, "SELECT count(DISTINCT params_key) FROM runs"), 1);
    Statement analyses(
        db,
        "SELECT group_concat(analysis_identity || ' ' || build, ', ') FROM (SELECT * "
        "FROM analyses ORDER BY analysis_id)");
    ASSERT_TRUE(analyses.step());
    EXPECT_EQ(analyses.column_text(0),
              "net-00000000000a aaaaaaaaaaaa, net-00000000000b bbbbbbbbbbbb");
  }
  // Each analysis holds the metrics of the snapshots of its own shard's run, 3 each.
  EXPECT_EQ(scalar(db,
                   "SELECT count(*) FROM network_metrics m JOIN analyses a USING (analysis_id) "
                   "JOIN snapshots s USING (snapshot_id) JOIN runs r USING (run_id) WHERE "
                   "substr(a.analysis_identity, -1) = substr(r.model_identity, -1)"),
            6);
  EXPECT_EQ(scalar(db, "SELECT count(*) FROM network_metrics"), 6);
  EXPECT_EQ(merge_shards(db, {a, b}).runs, 0);  // merged again: nothing new

  const std::string edited = dir.file("edited.db");
  copy_database(a, edited);
  {
    Database e(edited, OpenMode::ReadWrite);
    e.exec("UPDATE runs SET model_identity = 'dem-00000000000e'");
  }
  const auto before = id_free_rows(target);
  EXPECT_THROW(merge_shards(db, {edited}), UsageError);  // the uuid of a's run, another model
  EXPECT_EQ(id_free_rows(target), before);
}

TEST(ShardMerge, CheckRefusesForeignNewerOlderAndCorruptShards) {
  Sweep sw;
  auto variant = [&](const std::string& name, const std::string& sql) {
    const std::string path = sw.dir.file(name);
    copy_database(sw.b, path);
    sqlite3* raw = nullptr;
    sqlite3_open(path.c_str(), &raw);
    sqlite3_exec(raw, sql.c_str(), nullptr, nullptr, nullptr);
    sqlite3_close(raw);
    return path;
  };
  EXPECT_NO_THROW(check_shard(sw.b));
  EXPECT_THROW(check_shard(variant("newer.db", "PRAGMA user_version = 99")), UsageError);
  EXPECT_THROW(check_shard(variant("older.db", "PRAGMA user_version = 2")), UsageError);
  EXPECT_THROW(check_shard(variant("foreign.db", "PRAGMA application_id = 7")), UsageError);
  const std::string text = sw.dir.file("text.db");
  gn::test::write_bytes(text, std::string(8192, 'x'));
  EXPECT_THROW(check_shard(text), UsageError);
  // Garbage over the pages after the first (the schema page stays readable).
  const std::string corrupt = sw.dir.file("corrupt.db");
  copy_database(sw.b, corrupt);
  auto bytes = gn::test::read_bytes(corrupt);
  ASSERT_GT(bytes.size(), 4 * 4096u);
  for (std::size_t k = 2 * 4096; k < bytes.size() - 4096; ++k) bytes[k] = static_cast<char>(k * 7);
  gn::test::write_bytes(corrupt, bytes);
  EXPECT_THROW(check_shard(corrupt), UsageError);
}

}  // namespace
}  // namespace gn::store
