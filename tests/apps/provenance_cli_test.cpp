// The tools never continue a run, nor reuse a result, made by code of another identity
// (docs/ARCHITECTURE.md, "Provenance"): "another model" is simulated by editing the identity a
// row holds, as an older build would have left it. Finished runs of another model stay and a
// new run is made beside them; an unfinished one, --resume of one and an identity the tools
// cannot read are refused with exit 2, one line and the database unchanged; netan analyze makes
// a new analysis of every snapshot. A database of schema 7 migrates with 'unknown' identities,
// which match nothing.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <sqlite3.h>

#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "gn/store/database.hpp"
#include "process.hpp"
#include "temp_dir.hpp"

namespace gn {
namespace {

using gn::test::TempDir;
using test::expect_refusal;
using test::run_process;

constexpr const char* kOtherModel = "dem-0123456789ab";
constexpr const char* kOtherAnalysis = "net-0123456789ab";

std::vector<std::string> tapsim(const std::string& db, std::vector<std::string> extra) {
  std::vector<std::string> argv = {GN_TAPSIM, "--db", db,        "--n", "24",
                                   "--width", "4.39", "--gamma", "4",   "-q"};
  argv.insert(argv.end(), extra.begin(), extra.end());
  return argv;
}

std::string identity_of(const char* tool) {
  TempDir dir;
  const auto r = run_process({tool, "--identity"}, dir.file("id"));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return r.out.substr(0, r.out.find('\n'));
}

void exec(const std::string& path, const std::string& sql) {
  store::Database db(path, store::OpenMode::Update);
  db.exec(sql);
  db.exec("PRAGMA wal_checkpoint(TRUNCATE)");
}

std::string text(const std::string& path, const std::string& sql) {
  store::Database db(path, store::OpenMode::ReadOnly);
  store::Statement st(db, sql);
  return st.step() ? st.column_text(0) : std::string("(no row)");
}

std::int64_t number(const std::string& path, const std::string& sql) {
  store::Database db(path, store::OpenMode::ReadOnly);
  store::Statement st(db, sql);
  return st.step() ? st.column_int(0) : -1;
}

TEST(Provenance, VersionAndIdentityNameTheMeasuredIdentities) {
  TempDir dir;
  const std::string model = identity_of(GN_TAPSIM), analysis = identity_of(GN_NETAN);
  EXPECT_EQ(model.rfind("dem-", 0), 0u) << model;
  EXPECT_EQ(model.size(), 16u) << model;
  EXPECT_EQ(analysis.rfind("net-", 0), 0u) << analysis;
  EXPECT_EQ(identity_of(GN_COMPRESS), model);  // one gn::dem, one model
  for (const char* tool : {GN_TAPSIM, GN_COMPRESS, GN_NETAN}) {
    const auto r = run_process({tool, "--version"}, dir.file("v"));
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("\nmodel " + model + "\n"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("\nanalysis " + analysis + "\n"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("\nbuild "), std::string::npos) << r.out;
  }
}

TEST(Provenance, ARunRecordsTheModelAndTheBuildOfItsTool) {
  TempDir dir;
  const std::string db = dir.file("r.db");
  ASSERT_EQ(run_process(tapsim(db, {"--taps", "1"}), dir.file("a")).exit_code, 0);
  EXPECT_EQ(text(db, "SELECT model_identity FROM runs"), identity_of(GN_TAPSIM));
  const auto version = run_process({GN_TAPSIM, "--version"}, dir.file("v")).out;
  const std::string build = text(db, "SELECT build FROM runs");
  EXPECT_NE(version.find("\nbuild " + build + "\n"), std::string::npos) << build << version;
}

TEST(Provenance, AFinishedRunOfAnotherModelStaysAndANewRunIsMade) {
  TempDir dir;
  const std::string db = dir.file("r.db");
  ASSERT_EQ(run_process(tapsim(db, {"--taps", "2"}), dir.file("a")).exit_code, 0);
  exec(db, fmt::format("UPDATE runs SET model_identity = '{}'", kOtherModel));
  const auto r = run_process(tapsim(db, {"--taps", "2"}), dir.file("b"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "2\n");                          // a new run, not the finished run 1
  EXPECT_EQ(test::count_lines(r.err), 1) << r.err;  // the warning, even with -q
  EXPECT_NE(r.err.find(kOtherModel), std::string::npos) << r.err;
  EXPECT_EQ(number(db, "SELECT count(*) FROM runs WHERE status = 'finished'"), 2);
  EXPECT_EQ(number(db, "SELECT count(*) FROM snapshots WHERE run_id = 1"), 3);  // kept
  // The same command again finds the new run: nothing to do.
  const auto again = run_process(tapsim(db, {"--taps", "2"}), dir.file("c"));
  EXPECT_EQ(again.out, "2\n");
  EXPECT_EQ(number(db, "SELECT count(*) FROM runs"), 2);
}

TEST(Provenance, AnUnfinishedRunOfAnotherModelIsRefusedAndTheDatabaseUnchanged) {
  TempDir dir;
  const std::string db = dir.file("r.db");
  ASSERT_EQ(run_process(tapsim(db, {"--taps", "2"}), dir.file("a")).exit_code, 0);
  exec(db, fmt::format("UPDATE runs SET status = 'running', finished_at = NULL, pid = 0,"
                       " model_identity = '{}'",
                       kOtherModel));
  const std::string before = test::read_bytes(db);
  const std::string model = identity_of(GN_TAPSIM);
  for (const auto& argv : {tapsim(db, {"--taps", "2"}), tapsim(db, {"--resume", "1"})}) {
    const auto r = run_process(argv, dir.file("b"));
    expect_refusal(r, kOtherModel);
    EXPECT_NE(r.err.find(model), std::string::npos) << r.err;
    EXPECT_TRUE(test::read_bytes(db) == before) << "the database changed";
  }
  // A finished run of another model cannot be resumed either.
  exec(db, "UPDATE runs SET status = 'finished'");
  const std::string finished = test::read_bytes(db);
  expect_refusal(run_process(tapsim(db, {"--resume", "1"}), dir.file("c")), kOtherModel);
  EXPECT_TRUE(test::read_bytes(db) == finished) << "the database changed";
}

TEST(Provenance, AnIdentityTheToolsCannotReadIsRefusedAndTheDatabaseUnchanged) {
  TempDir dir;
  const std::string db = dir.file("r.db");
  ASSERT_EQ(run_process(tapsim(db, {"--taps", "1"}), dir.file("a")).exit_code, 0);
  ASSERT_EQ(run_process({GN_NETAN, "analyze", "--db", db, "-q"}, dir.file("n")).exit_code, 0);
  exec(db, "UPDATE runs SET model_identity = 'dem-edited'");
  exec(db, "UPDATE analyses SET analysis_identity = 'NET-0123456789AB'");
  const std::string before = test::read_bytes(db);
  expect_refusal(run_process(tapsim(db, {"--taps", "1"}), dir.file("b")), "'dem-edited'");
  expect_refusal(run_process(tapsim(db, {"--resume", "1"}), dir.file("b")), "'dem-edited'");
  expect_refusal(run_process({GN_NETAN, "analyze", "--db", db}, dir.file("c")),
                 "'NET-0123456789AB'");
  EXPECT_TRUE(test::read_bytes(db) == before) << "the database changed";
}

TEST(Provenance, NetanAnalyzeMakesANewAnalysisOfEverySnapshotForAnotherAnalysisIdentity) {
  TempDir dir;
  const std::string db = dir.file("r.db");
  ASSERT_EQ(run_process(tapsim(db, {"--taps", "2"}), dir.file("a")).exit_code, 0);
  ASSERT_EQ(run_process({GN_NETAN, "analyze", "--db", db, "-q"}, dir.file("n")).exit_code, 0);
  EXPECT_EQ(text(db, "SELECT analysis_identity FROM analyses"), identity_of(GN_NETAN));
  // The same netan again: nothing to do, no second analysis.
  ASSERT_EQ(run_process({GN_NETAN, "analyze", "--db", db, "-q"}, dir.file("n")).exit_code, 0);
  EXPECT_EQ(number(db, "SELECT count(*) FROM analyses"), 1);
  exec(db, fmt::format("UPDATE analyses SET analysis_identity = '{}'", kOtherAnalysis));
  const auto r = run_process({GN_NETAN, "analyze", "--db", db, "-q"}, dir.file("m"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find(kOtherAnalysis), std::string::npos) << r.err;  // the warning
  EXPECT_EQ(number(db, "SELECT count(*) FROM analyses"), 2);
  EXPECT_EQ(number(db, "SELECT count(DISTINCT params) FROM analyses"), 1);
  // Every snapshot analysed again under the new analysis, the old rows kept.
  EXPECT_EQ(number(db, "SELECT count(*) FROM network_metrics WHERE analysis_id = 2"), 3);
  EXPECT_EQ(number(db, "SELECT count(*) FROM network_metrics WHERE analysis_id = 1"), 3);
}

/// A database of schema version 7, made from schemas/001 .. 007 as the tools before the
/// identities made it, holding one finished tapsim run with the parameters of
/// `tapsim(db, {"--taps", "1"})` (copied from a run of the current tapsim) and one analysis.
void make_version_7(const TempDir& dir, const std::string& path) {
  const std::string current = dir.file("current.db");
  ASSERT_EQ(run_process(tapsim(current, {"--taps", "1"}), dir.file("cur")).exit_code, 0);
  std::string sql =
      fmt::format("PRAGMA application_id = {}; PRAGMA user_version = 7;", store::kApplicationId);
  for (const char* file : {"001_initial", "002_network", "003_compress", "004_states",
                           "005_sigma_sign", "006_import", "007_roles"}) {
    std::ifstream in(fmt::format("{}/schemas/{}.sql", GN_SOURCE_DIR, file));
    sql.append(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  sql += fmt::format(
      "INSERT INTO runs (run_id, tool, uuid, seed, code_version, created_at, finished_at, status,"
      " params_key, host, pid) VALUES (1, 'tapsim', 'u1', 1, '0.1.0', 't', 't', 'finished', '{}',"
      " 'h', 0);"
      "INSERT INTO analyses (analysis_id, params, created_at, code_version)"
      " VALUES (1, 'bin_width=0.1', 't', '0.1.0');",
      text(current, "SELECT params_key FROM runs"));
  {
    store::Database db(current, store::OpenMode::ReadOnly);
    store::Statement st(db, "SELECT name, value FROM run_params");
    while (st.step())
      sql += fmt::format("INSERT INTO run_params VALUES (1, '{}', '{}');", st.column_text(0),
                         st.column_text(1));
  }
  sqlite3* raw = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &raw), SQLITE_OK);
  EXPECT_EQ(sqlite3_exec(raw, sql.c_str(), nullptr, nullptr, nullptr), SQLITE_OK)
      << sqlite3_errmsg(raw);
  sqlite3_close(raw);
}

TEST(Provenance, AVersionSevenDatabaseMigratesWithUnknownIdentitiesThatMatchNothing) {
  TempDir dir;
  const std::string db = dir.file("v7.db");
  make_version_7(dir, db);
  const auto r = run_process(tapsim(db, {"--taps", "1"}), dir.file("a"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "2\n");  // not the finished run 1 of an unknown model
  EXPECT_NE(r.err.find("unknown"), std::string::npos) << r.err;
  EXPECT_EQ(number(db, "PRAGMA user_version"), 10);
  EXPECT_EQ(text(db, "SELECT model_identity || ' ' || build FROM runs WHERE run_id = 1"),
            "unknown unknown");
  EXPECT_EQ(text(db, "SELECT analysis_identity || ' ' || build FROM analyses"), "unknown unknown");
  EXPECT_EQ(text(db, "SELECT model_identity FROM runs WHERE run_id = 2"), identity_of(GN_TAPSIM));
}

}  // namespace
}  // namespace gn
