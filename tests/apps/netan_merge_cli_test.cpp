// netan merge as a user runs it: exit codes, bad shards refused with the target byte-for-byte
// unchanged, idempotence, and a SIGKILL during the merge leaving the target as it was.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <thread>

#include "merge_fixture.hpp"
#include "process.hpp"
#include "temp_dir.hpp"

namespace gn::test {
namespace {

ProcessResult netan(const std::vector<std::string>& args, const std::string& log) {
  std::vector<std::string> argv = {GN_NETAN, "merge"};
  argv.insert(argv.end(), args.begin(), args.end());
  return run_process(argv, log);
}

/// The bytes of a database and of its WAL (empty if none).
std::string file_state(const std::string& db) {
  std::string s = std::filesystem::exists(db) ? read_bytes(db) : "<none>";
  if (std::filesystem::exists(db + "-wal")) s += "|wal:" + read_bytes(db + "-wal");
  return s;
}

struct Shards {
  TempDir dir;
  std::string a = dir.file("a.db"), b = dir.file("b.db"), target = dir.file("target.db");
  Shards() {
    {
      store::Database db(a, store::OpenMode::ReadWrite);
      synthetic_run(db, 8.0, 3);
    }
    copy_database(a, b);
    store::Database db(b, store::OpenMode::ReadWrite);
    synthetic_run(db, 2.0, 3, 1);
  }
};

TEST(NetanMerge, MergesAndMergingAgainAddsNothing) {
  Shards s;
  const auto first = netan({"--into", s.target, s.a, s.b}, s.dir.file("m1"));
  ASSERT_EQ(first.exit_code, 0) << first.err;
  EXPECT_NE(first.err.find("2 new run(s), 8 new snapshot(s)"), std::string::npos) << first.err;
  const auto rows = id_free_rows(s.target);
  EXPECT_EQ(rows, union_of({s.a, s.b}));
  const auto again = netan({"--into", s.target, s.b, s.a, s.b}, s.dir.file("m2"));
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_NE(again.err.find("0 new run(s), 0 new snapshot(s)"), std::string::npos) << again.err;
  EXPECT_EQ(id_free_rows(s.target), rows);
}

TEST(NetanMerge, RefusesBadShardsWithExit2AndTheTargetUnchanged) {
  Shards s;
  ASSERT_EQ(netan({"--into", s.target, s.a}, s.dir.file("m0")).exit_code, 0);
  auto variant = [&](const std::string& name, const std::string& sql) {
    const std::string path = s.dir.file(name);
    copy_database(s.b, path);
    store::Database db(path, store::OpenMode::ReadWrite);
    db.exec(sql);
    return path;
  };
  const std::string foreign = s.dir.file("foreign.db");
  {
    sqlite3* raw = nullptr;
    sqlite3_open(foreign.c_str(), &raw);
    sqlite3_exec(raw, "CREATE TABLE notes (x TEXT)", nullptr, nullptr, nullptr);
    sqlite3_close(raw);
  }
  const std::string corrupt = s.dir.file("corrupt.db");
  copy_database(s.b, corrupt);
  auto bytes = read_bytes(corrupt);
  for (std::size_t k = 2 * 4096; k < bytes.size(); ++k) bytes[k] = static_cast<char>(k * 7);
  write_bytes(corrupt, bytes);
  const std::string bad_shards[] = {foreign,
                                    variant("newer.db", "PRAGMA user_version = 99"),
                                    variant("older.db", "PRAGMA user_version = 2"),
                                    corrupt,
                                    s.dir.file("missing.db"),
                                    s.target};
  const std::string never = s.dir.file("never.db");
  for (const auto& bad : bad_shards) {
    const auto before = file_state(s.target);
    // The bad shard after a good one: the good one must not be merged either.
    const auto r = netan({"--into", s.target, s.b, bad}, s.dir.file("bad"));
    EXPECT_EQ(r.exit_code, 2) << bad << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_NE(r.err.find(bad), std::string::npos) << r.err;
    EXPECT_EQ(file_state(s.target), before) << bad;
    if (bad == s.target) continue;
    EXPECT_EQ(netan({"--into", never, bad}, s.dir.file("never")).exit_code, 2);
    EXPECT_FALSE(std::filesystem::exists(never)) << bad;
  }
  // A foreign target is refused too, and not written.
  const auto before = file_state(foreign);
  EXPECT_EQ(netan({"--into", foreign, s.b}, s.dir.file("ft")).exit_code, 2);
  EXPECT_EQ(file_state(foreign), before);
}

TEST(NetanMerge, AKillDuringTheMergeLeavesTheTargetAsItWas) {
  // Three shards of 60000 grain rows each, so that merging the last two takes far longer than
  // the 1 ms poll; the merge is killed once it has started on the second, i.e. inside its one
  // transaction.
  TempDir dir;
  const std::string target = dir.file("target.db");
  std::vector<std::string> shards;
  {
    store::Database db(dir.file("s1.db"), store::OpenMode::ReadWrite);
    db.exec("PRAGMA synchronous = OFF");  // test data only
    synthetic_run(db, 2.0, 100, 0, true, 200);
  }
  for (int k = 1; k <= 3; ++k) {
    const std::string path = dir.file(fmt::format("s{}.db", k));
    if (k > 1) {
      copy_database(dir.file("s1.db"), path);
      store::Database db(path, store::OpenMode::ReadWrite);
      db.exec(fmt::format("UPDATE runs SET uuid = '{}'", store::make_uuid()));
    }
    shards.push_back(path);
  }
  {
    store::Database db(dir.file("own.db"), store::OpenMode::ReadWrite);
    synthetic_run(db, 9.0, 2);
  }
  ASSERT_EQ(netan({"--into", target, dir.file("own.db")}, dir.file("m0")).exit_code, 0);
  const auto before = id_free_rows(target);

  std::vector<std::string> argv = {GN_NETAN, "merge", "--into", target};
  argv.insert(argv.end(), shards.begin(), shards.end());
  Process merge(argv, dir.file("killed"));
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (merge.running() && std::chrono::steady_clock::now() < deadline &&
         read_bytes(dir.file("killed.err")).find("shard 2/3") == std::string::npos)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  merge.kill_hard();
  const auto killed = merge.wait();
  ASSERT_EQ(killed.exit_code, -1) << "the merge ended before the kill: " << killed.err;
  EXPECT_EQ(id_free_rows(target), before);
  {
    store::Database db(target, store::OpenMode::ReadOnly);
    store::Statement check(db, "PRAGMA integrity_check");
    ASSERT_TRUE(check.step());
    EXPECT_EQ(check.column_text(0), "ok");
  }
  // Run again, it merges everything.
  const auto rerun = run_process(argv, dir.file("rerun"));
  ASSERT_EQ(rerun.exit_code, 0) << rerun.err;
  std::vector<std::string> all = shards;
  all.push_back(dir.file("own.db"));
  EXPECT_EQ(id_free_rows(target), union_of(all));
}

}  // namespace
}  // namespace gn::test
