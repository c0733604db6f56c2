// Opening databases: schema creation, and refusal (without writing) of files that are not ours.
#include "gn/store/database.hpp"

#include <gtest/gtest.h>
#include <sqlite3.h>

#include "gn/core/error.hpp"
#include "temp_dir.hpp"

namespace gn::store {
namespace {

using gn::test::read_bytes;
using gn::test::TempDir;

std::int64_t pragma(Database& db, const char* name) {
  Statement st(db, std::string("PRAGMA ") + name);
  EXPECT_TRUE(st.step());
  return st.column_int(0);
}

TEST(Database, NewFileGetsSchemaVersionApplicationIdAndWal) {
  TempDir dir;
  Database db(dir.file("r.db"), OpenMode::ReadWrite);
  EXPECT_EQ(pragma(db, "user_version"), 10);  // 001_initial .. 010_order
  EXPECT_EQ(pragma(db, "application_id"), kApplicationId);
  EXPECT_EQ(pragma(db, "foreign_keys"), 1);
  Statement mode(db, "PRAGMA journal_mode");
  ASSERT_TRUE(mode.step());
  EXPECT_EQ(mode.column_text(0), "wal");
  for (const char* table : {"runs", "run_params", "snapshots", "particles", "contacts"}) {
    Statement st(db, "SELECT count(*) FROM sqlite_schema WHERE type = 'table' AND name = ?");
    st.bind(1, std::string_view(table));
    ASSERT_TRUE(st.step());
    EXPECT_EQ(st.column_int(0), 1) << table;
  }
}

TEST(Database, TheJournalIsChosenAtCreationAndKeptAfterwards) {
  TempDir dir;
  auto journal = [](Database& db) {
    Statement mode(db, "PRAGMA journal_mode");
    EXPECT_TRUE(mode.step());
    return mode.column_text(0);
  };
  {
    Database db(dir.file("shard.db"), OpenMode::ReadWrite, Journal::Rollback);
    EXPECT_EQ(journal(db), "delete");
  }
  Database rollback(dir.file("shard.db"), OpenMode::ReadWrite);  // default Wal: not applied
  EXPECT_EQ(journal(rollback), "delete");
  { Database db(dir.file("local.db"), OpenMode::ReadWrite); }
  Database wal(dir.file("local.db"), OpenMode::ReadWrite, Journal::Rollback);
  EXPECT_EQ(journal(wal), "wal");
}

TEST(Database, ReopeningKeepsDataAndDoesNotReapplyTheSchema) {
  TempDir dir;
  {
    Database db(dir.file("r.db"), OpenMode::ReadWrite);
    db.exec(
        "INSERT INTO runs (tool, uuid, seed, code_version, created_at, status, params_key,"
        " host, pid) VALUES ('tapsim', 'u', 1, 'v', 't', 'running', '', 'h', 1)");
  }
  Database db(dir.file("r.db"), OpenMode::ReadWrite);
  Statement st(db, "SELECT count(*) FROM runs");
  ASSERT_TRUE(st.step());
  EXPECT_EQ(st.column_int(0), 1);
}

TEST(Database, RefusesAFileThatIsNotADatabaseAndLeavesItUnchanged) {
  TempDir dir;
  const std::string path = dir.file("notes.txt");
  const std::string text = "x,y,r\n1,2,0.5\n";  // anything that is not an SQLite header
  gn::test::write_bytes(path, text + std::string(5000, 'z'));
  const std::string before = read_bytes(path);
  EXPECT_THROW(Database(path, OpenMode::ReadWrite), UsageError);
  EXPECT_EQ(read_bytes(path), before);
}

TEST(Database, RefusesAForeignSqliteDatabaseAndLeavesItUnchanged) {
  TempDir dir;
  const std::string path = dir.file("other.db");
  {
    sqlite3* raw = nullptr;
    ASSERT_EQ(sqlite3_open(path.c_str(), &raw), SQLITE_OK);
    ASSERT_EQ(sqlite3_exec(raw, "CREATE TABLE t (a); INSERT INTO t VALUES (1);", nullptr, nullptr,
                           nullptr),
              SQLITE_OK);
    sqlite3_close(raw);
  }
  const std::string before = read_bytes(path);
  try {
    Database db(path, OpenMode::ReadWrite);
    FAIL() << "opened a foreign database";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("not a granular-networks database"), std::string::npos)
        << e.what();
  }
  EXPECT_EQ(read_bytes(path), before);
}

TEST(Database, RefusesANewerSchemaAndLeavesTheFileUnchanged) {
  TempDir dir;
  const std::string path = dir.file("new.db");
  {
    Database db(path, OpenMode::ReadWrite);
    db.exec("PRAGMA user_version = 99");  // newer than any this build knows
    db.exec("PRAGMA wal_checkpoint(TRUNCATE)");
  }
  const std::string before = read_bytes(path);
  try {
    Database db(path, OpenMode::ReadWrite);
    FAIL() << "opened a newer schema";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("schema version 99"), std::string::npos) << e.what();
  }
  EXPECT_EQ(read_bytes(path), before);
}

TEST(Database, ReadOnlyOpenOfAMissingFileFailsWithoutCreatingIt) {
  TempDir dir;
  const std::string path = dir.file("missing.db");
  EXPECT_THROW(Database(path, OpenMode::ReadOnly), UsageError);
  EXPECT_FALSE(std::filesystem::exists(path));
}

TEST(Database, TransactionRollsBackWhenNotCommitted) {
  TempDir dir;
  Database db(dir.file("r.db"), OpenMode::ReadWrite);
  {
    Transaction tx(db);
    db.exec(
        "INSERT INTO runs (tool, uuid, seed, code_version, created_at, status, params_key,"
        " host, pid) VALUES ('tapsim', 'u', 1, 'v', 't', 'running', '', 'h', 1)");
  }
  Statement st(db, "SELECT count(*) FROM runs");
  ASSERT_TRUE(st.step());
  EXPECT_EQ(st.column_int(0), 0);
}

}  // namespace
}  // namespace gn::store
