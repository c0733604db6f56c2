// When a database may be created or written, read-only archives, and strict command lines: a
// refused command creates and changes nothing; readers read what cannot be written.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <sqlite3.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "gn/store/database.hpp"
#include "gn/store/run_store.hpp"
#include "process.hpp"
#include "temp_dir.hpp"

namespace gn {
namespace {

using test::count_lines;
using test::run_process;
using test::TempDir;

std::vector<std::string> tapsim(const std::string& db, std::vector<std::string> extra) {
  std::vector<std::string> argv = {GN_TAPSIM, "--db", db, "--n", "16", "--width", "4.39", "-q"};
  argv.insert(argv.end(), extra.begin(), extra.end());
  return argv;
}

/// A finished tapsim run (2 taps) analysed by netan, its WAL merged: the file alone holds it.
std::string make_bed(const TempDir& dir, const std::string& name = "bed.db") {
  const std::string db = dir.file(name);
  EXPECT_EQ(run_process(tapsim(db, {"--gamma", "2", "--taps", "2"}), dir.file("bed")).exit_code, 0);
  EXPECT_EQ(run_process({GN_NETAN, "analyze", "--db", db, "-q"}, dir.file("bed")).exit_code, 0);
  return db;
}

std::vector<std::string> files_in(const std::string& dir) {
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

struct Refusal {
  std::vector<std::string> argv;  ///< {} DB is replaced by the database path
  std::string db_state;           ///< "absent", "empty" (0 bytes) or "bed"
  std::string mentions;
};

void PrintTo(const Refusal& r, std::ostream* os) {
  for (const auto& a : r.argv) *os << a << ' ';
  *os << "(" << r.db_state << ")";
}

class RefusedCommand : public ::testing::TestWithParam<Refusal> {};

TEST_P(RefusedCommand, CreatesAndChangesNothing) {
  TempDir dir;
  const Refusal& c = GetParam();
  std::string db = dir.file("r.db");
  if (c.db_state == "empty") gn::test::write_bytes(db, "");
  if (c.db_state == "bed") db = make_bed(dir, "r.db");
  const bool existed = std::filesystem::exists(db);
  const std::string before = existed ? gn::test::read_bytes(db) : "";
  const auto files_before = files_in(dir.file(""));
  std::vector<std::string> argv;
  for (const auto& a : c.argv) argv.push_back(a == "{DB}" ? db : a == "{DIR}" ? dir.file("") : a);
  TempDir logs;  // not in `dir`, whose listing must not change
  const auto r = run_process(argv, logs.file("run"));
  test::expect_refusal(r, c.mentions);
  EXPECT_EQ(std::filesystem::exists(db), existed);
  if (existed) {
    EXPECT_TRUE(gn::test::read_bytes(db) == before) << "the database changed";
  }
  EXPECT_EQ(files_in(dir.file("")), files_before);  // no side files, no outputs
}

INSTANTIATE_TEST_SUITE_P(
    Cases, RefusedCommand,
    ::testing::Values(
        // Commands that need an existing database do not create one.
        Refusal{{GN_TAPSIM, "--db", "{DB}", "--resume", "2"}, "absent", "--resume 2"},
        Refusal{tapsim("{DB}", {"--gamma", "1", "--taps", "1", "--init-run", "99"}), "absent",
                "--init-run 99"},
        Refusal{{GN_COMPRESS, "--db", "{DB}", "--resume", "2"}, "absent", "--resume 2"},
        Refusal{{GN_NETAN, "analyze", "--db", "{DB}"}, "absent", "does not exist"},
        Refusal{{GN_NETAN, "summary", "--db", "{DB}"}, "absent", "does not exist"},
        Refusal{
            {GN_NETAN, "transient", "--db", "{DB}", "--discard", "1"}, "absent", "does not exist"},
        Refusal{{GN_NETAN, "label", "--db", "{DB}", "--sweep", "s", "--role", "reference", "--run",
                 "1"},
                "absent",
                "does not exist"},
        // Commands that may create one do not when their input is refused.
        Refusal{{GN_NETAN, "import", "--db", "{DB}", "--format", "csv", "/nonexistent/d.csv",
                 "/nonexistent/c.csv"},
                "absent",
                "cannot open input file"},
        Refusal{{GN_NETAN, "merge", "--into", "{DB}", "/nonexistent/shard.db"},
                "absent",
                "does not exist"},
        // A 0-byte file is not a results database: nobody writes a schema into it but a
        // command that starts a run.
        Refusal{{GN_NETAN, "analyze", "--db", "{DB}"}, "empty", "is empty"},
        Refusal{{GN_NETAN, "summary", "--db", "{DB}"}, "empty", "is empty"},
        Refusal{{GN_NETAN, "export", "--db", "{DB}", "--snapshot", "1", "--format", "csv"},
                "empty",
                "is empty"},
        Refusal{{GN_TAPSIM, "--db", "{DB}", "--resume", "1"}, "empty", "is empty"},
        Refusal{{GN_NETAN, "transient", "--db", "{DB}", "--discard", "1"}, "empty", "is empty"},
        // A refused label: the run does not exist, or the role is unknown.
        Refusal{{GN_NETAN, "label", "--db", "{DB}", "--sweep", "s", "--role", "measurement",
                 "--run", "1", "99"},
                "bed",
                "--run 99"},
        Refusal{
            {GN_NETAN, "label", "--db", "{DB}", "--sweep", "s", "--role", "measured", "--run", "1"},
            "bed",
            "--role 'measured'"},
        // An unusable output path is the user's: exit 2, nothing written.
        Refusal{tapsim("/nonexistent/dir/x.db", {"--taps", "1"}), "absent",
                "cannot create database '/nonexistent/dir/x.db': no directory"},
        Refusal{
            {GN_NETAN, "render", "--db", "{DB}", "--snapshot", "1", "-o", "/nonexistent/dir/x.svg"},
            "bed",
            "/nonexistent/dir"},
        Refusal{
            {GN_NETAN, "export", "--db", "{DB}", "--snapshot", "1", "--format", "csv", "-o", "-"},
            "bed",
            "--table"},
        // Strict command lines: stray words, a directory as --config, a missing --config.
        Refusal{tapsim("{DB}", {"--gamma", "4", "8"}), "absent", "unexpected word '8'"},
        Refusal{tapsim("{DB}", {"--gamma", "4", "8"}), "bed", "unexpected word '8'"},
        Refusal{{GN_COMPRESS, "--db", "{DB}", "--n", "64", "extra"}, "absent", "'extra'"},
        Refusal{{GN_NETAN, "analyze", "--db", "{DB}", "extra"}, "bed", "'extra'"},
        Refusal{{GN_NETAN, "summary", "--db", "{DB}", "extra"}, "bed", "'extra'"},
        Refusal{{GN_NETAN, "render", "--db", "{DB}", "--snapshot", "1", "extra"}, "bed", "'extra'"},
        Refusal{
            {GN_NETAN, "transient", "--db", "{DB}", "--discard", "1", "extra"}, "bed", "'extra'"},
        Refusal{tapsim("{DB}", {"--config", "{DIR}"}), "absent", "not a regular file"},
        Refusal{{GN_COMPRESS, "--db", "{DB}", "--config", "{DIR}"}, "bed", "not a regular file"},
        Refusal{tapsim("{DB}", {"--config", "/nonexistent/x.cfg"}), "absent", "no such file"},
        // Words that wrap or are cut short by a lenient parser.
        Refusal{{GN_TAPSIM, "--db", "{DB}", "--n", "4294967360"}, "absent", "--n 4294967360"},
        Refusal{tapsim("{DB}", {"--seed", "-1"}), "bed", "--seed '-1'"},
        Refusal{tapsim("{DB}", {"--check-every", "-1"}), "bed", "--check-every '-1'"},
        Refusal{tapsim("{DB}", {"--stable-steps", "-1"}), "bed", "--stable-steps '-1'"},
        // An echoed word is escaped and capped: one short line whatever it holds.
        Refusal{tapsim("{DB}", {"--gamma", "4\n\x1b[2J" + std::string(5000, 'x')}), "bed",
                "--gamma '4\\x0a\\x1b[2J"}));

TEST(DatabaseRule, ResumingADamagedDatabaseIsRefusedBeforeAnythingIsWritten) {
  TempDir dir;
  const std::string db = dir.file("r.db");
  ASSERT_EQ(run_process(tapsim(db, {"--gamma", "2", "--taps", "3"}), dir.file("a")).exit_code, 0);
  {
    // Make the run unfinished and owned by a process that no longer exists, as after a crash.
    store::Database d(db, store::OpenMode::ReadWrite);
    d.exec("UPDATE runs SET status = 'running', finished_at = NULL, pid = 999999999");
    d.exec("PRAGMA wal_checkpoint(TRUNCATE)");
  }
  // Damage the last page (particle or contact rows), not the header or the runs table.
  std::string bytes = gn::test::read_bytes(db);
  ASSERT_GT(bytes.size(), 8u * 4096u);
  std::fill(bytes.end() - 4096, bytes.end() - 16, '\xa5');
  gn::test::write_bytes(db, bytes);
  const auto r = run_process({GN_TAPSIM, "--db", db, "--resume", "1", "-q"}, dir.file("b"));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(count_lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("is damaged"), std::string::npos) << r.err;
  EXPECT_TRUE(gn::test::read_bytes(db) == bytes)
      << "the database changed";  // host and pid not rewritten
}

TEST(DatabaseRule, ARunWhoseFirstSnapshotCannotBeWrittenIsNotLeftRunning) {
  TempDir dir;
  const std::string db = dir.file("r.db");
  ASSERT_EQ(run_process(tapsim(db, {"--gamma", "2", "--taps", "1"}), dir.file("a")).exit_code, 0);
  {
    // Every snapshot write fails, as on a full disk.
    store::Database d(db, store::OpenMode::ReadWrite);
    d.exec(
        "CREATE TRIGGER no_room BEFORE INSERT ON snapshots BEGIN SELECT RAISE(ABORT, "
        "'database or disk is full'); END");
  }
  const auto r = run_process(tapsim(db, {"--gamma", "3", "--taps", "1"}), dir.file("b"));
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_EQ(count_lines(r.err), 1) << r.err;
  store::Database d(db, store::OpenMode::ReadOnly);
  store::Statement st(d, "SELECT count(*), sum(status = 'running') FROM runs");
  ASSERT_TRUE(st.step());
  EXPECT_EQ(st.column_int(0), 1);  // only the first, finished run
  EXPECT_EQ(st.column_int(1), 0);
}

TEST(DatabaseRule, TheAdviceForAnUnstampedSchemaWorks) {
  TempDir dir;
  const std::string db = make_bed(dir);
  {
    store::Database d(db, store::OpenMode::ReadWrite);
    d.exec("PRAGMA user_version = 0");
    d.exec("PRAGMA wal_checkpoint(TRUNCATE)");
  }
  const std::string before = gn::test::read_bytes(db);
  for (const std::vector<std::string>& argv :
       {std::vector<std::string>{GN_NETAN, "summary", "--db", db},
        tapsim(db, {"--gamma", "5", "--taps", "1"})}) {
    const auto r = run_process(argv, dir.file("a"));
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_EQ(count_lines(r.err), 1) << r.err;
    EXPECT_TRUE(gn::test::read_bytes(db) == before) << "the database changed";
  }
  // Follow the advice (set the version it names, with sqlite3 as a user would): then the
  // database takes a new run, which a wrong version (a migration run twice) would not.
  const auto r = run_process({GN_NETAN, "summary", "--db", db}, dir.file("a"));
  // The version the message advises (no std::regex: GCC 12 warns inside it at -O1 -fsanitize).
  const std::string advice = "PRAGMA user_version = ";
  const auto at = r.err.find(advice);
  ASSERT_NE(at, std::string::npos) << r.err;
  const std::string version =
      r.err.substr(at + advice.size(), r.err.find_first_not_of("0123456789", at + advice.size()) -
                                           (at + advice.size()));
  ASSERT_FALSE(version.empty()) << r.err;
  sqlite3* raw = nullptr;
  ASSERT_EQ(sqlite3_open(db.c_str(), &raw), SQLITE_OK);
  EXPECT_EQ(sqlite3_exec(raw, fmt::format("PRAGMA user_version = {}", version).c_str(), nullptr,
                         nullptr, nullptr),
            SQLITE_OK);
  sqlite3_close(raw);
  const auto after = run_process(tapsim(db, {"--gamma", "5", "--taps", "1"}), dir.file("a"));
  EXPECT_EQ(after.exit_code, 0) << after.err;
}

TEST(DatabaseRule, AReadOnlyArchiveIsReadWithoutSideFiles) {
  TempDir dir;
  ASSERT_EQ(chmod(dir.file("").c_str(), 0755), 0);  // mkdtemp made it 0700
  const std::string db = make_bed(dir);
  const std::string archive = dir.file("archive");
  std::filesystem::create_directory(archive);
  const std::string copy = archive + "/bed.db";
  std::filesystem::copy_file(db, copy);
  const std::string out = dir.file("out");
  std::filesystem::create_directory(out);
  ASSERT_EQ(chmod(copy.c_str(), 0444), 0);
  ASSERT_EQ(chmod(archive.c_str(), 0555), 0);
  ASSERT_EQ(chmod(out.c_str(), 0777), 0);
  const std::string before = gn::test::read_bytes(copy);
  // Root ignores file modes: the tools then run as an unprivileged user, from a copy of netan in
  // this 0755 folder, since the build tree may sit in a folder only its owner can enter (a clone
  // in root's 0700 home).
  const std::string netan = dir.file("netan");
  std::filesystem::copy_file(GN_NETAN, netan);
  ASSERT_EQ(chmod(netan.c_str(), 0755), 0);
  const std::vector<std::vector<std::string>> commands = {
      {netan, "summary", "--db", copy},
      {netan, "summary", "--db", copy, "--csv"},
      {netan, "export", "--db", copy, "--snapshot", "2", "--format", "csv", "-o", out + "/x"},
      {netan, "render", "--db", copy, "--snapshot", "2", "-o", out + "/x.svg"}};
  for (const auto& argv : commands) {
    const auto r = test::run_process_as_unprivileged(argv, out + "/log");
    EXPECT_EQ(r.exit_code, 0) << argv[1] << ": " << r.err;
    EXPECT_EQ(files_in(archive), std::vector<std::string>{"bed.db"}) << argv[1];
  }
  EXPECT_TRUE(gn::test::read_bytes(copy) == before) << "the database changed";
  chmod(archive.c_str(), 0755);
}

}  // namespace
}  // namespace gn
