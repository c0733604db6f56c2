// SQLite connection with the project's schema, checks and pragmas; statements and transactions.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

struct sqlite3;
struct sqlite3_stmt;

namespace gn::store {

/// PRAGMA application_id of our databases ("GNET").
inline constexpr std::int32_t kApplicationId = 0x474E4554;

/// When a database may be created or written (the one rule every tool follows): only a command
/// that is about to store a new run creates a file (ReadWrite); every other writer needs an
/// existing results database (Update); readers never write (ReadOnly). A refused command
/// therefore creates and changes nothing.
enum class OpenMode {
  /// Create the file if missing, atomically: the schema is written to a temporary file beside
  /// it that is then linked into place, so concurrent creators never see a half-made database
  /// (and never 'database is locked'). An existing empty file gets the schema; an older schema
  /// is migrated.
  ReadWrite,
  /// The file must exist and hold our schema (an older one is migrated); an empty or missing
  /// file is refused (UsageError) and not created.
  Update,
  /// The file must exist and hold our current schema. Nothing is written; when the file or
  /// its directory is not writable (a read-only archive) it is opened immutable, so no -wal or
  /// -shm side file is needed.
  ReadOnly,
};

/// The journal a new database is created with. An existing database keeps the one it has: the
/// journal is a property of the file, chosen once by whoever creates it.
enum class Journal {
  Wal,       ///< write-ahead log: concurrent readers and writers on one machine's local disk
  Rollback,  ///< rollback journal: a file on a network file system (NFS, Lustre) with one
             ///< writer, where WAL's shared-memory index does not work across hosts
};

/// An open results database. Opening checks, before writing anything, that the file is an
/// SQLite database of ours and not of a newer schema (else UsageError, file unchanged);
/// then sets foreign keys and a busy timeout so that concurrent writers on one machine wait for
/// each other instead of failing. A database it creates gets `journal` (WAL by default).
class Database {
 public:
  Database(const std::string& path, OpenMode mode, Journal journal = Journal::Wal);
  ~Database();
  Database(const Database&) = delete;
  Database& operator=(const Database&) = delete;

  /// Runs one or more statements without results.
  void exec(std::string_view sql);
  [[nodiscard]] sqlite3* handle() const { return db_; }
  [[nodiscard]] const std::string& path() const { return path_; }
  [[nodiscard]] int schema_version() const;
  [[nodiscard]] std::int64_t last_insert_rowid() const;
  /// Rows changed by the last INSERT, UPDATE or DELETE.
  [[nodiscard]] std::int64_t changes() const;

  /// Throws RuntimeError naming the database and `what` if rc is an error code.
  void check(int rc, std::string_view what) const;

  /// PRAGMA quick_check (every page and record readable and well formed; not the index
  /// cross-check of integrity_check, which costs a sort per index). Throws UsageError naming
  /// the first problem: call it before writing into a database that may have been damaged.
  void require_intact();

 private:
  struct NewFile {};
  /// Opens `path` creating it (the temporary file of an atomic creation).
  Database(NewFile, const std::string& path, Journal journal);
  void open(int flags, const std::string& name);
  void open_checked(OpenMode mode, Journal journal);
  /// Refuses (UsageError) a file of ours with tables but user_version 0, naming the version
  /// its tables match.
  [[noreturn]] void unstamped_schema(std::int64_t objects);
  sqlite3* db_ = nullptr;
  std::string path_;
};

/// A prepared statement: bind by 1-based index, step, read columns by 0-based index.
class Statement {
 public:
  Statement(Database& db, std::string_view sql);
  ~Statement();
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  Statement& bind(int index, std::int64_t value);
  Statement& bind(int index, int value) { return bind(index, static_cast<std::int64_t>(value)); }
  Statement& bind(int index, double value);
  Statement& bind(int index, std::string_view value);
  Statement& bind(int index, std::nullopt_t);
  Statement& bind(int index, const std::optional<double>& value);
  /// Binds column `column` of the current row of `from` (any type, NULL included), e.g. to
  /// copy rows between two databases.
  Statement& bind_column(int index, const Statement& from, int column);

  /// Steps once: true if a row is available, false when done.
  bool step();
  /// Steps a statement that returns no rows, then resets it for reuse.
  void run();
  void reset();

  [[nodiscard]] std::int64_t column_int(int index) const;
  [[nodiscard]] double column_double(int index) const;
  [[nodiscard]] std::string column_text(int index) const;
  [[nodiscard]] bool column_is_null(int index) const;
  [[nodiscard]] std::optional<double> column_optional_double(int index) const;
  [[nodiscard]] int column_count() const;

 private:
  Database& db_;
  sqlite3_stmt* stmt_ = nullptr;
};

/// BEGIN IMMEDIATE ... COMMIT; rolls back if destroyed before commit(). IMMEDIATE takes the
/// write lock up front, so two writers never deadlock on a lock upgrade.
class Transaction {
 public:
  explicit Transaction(Database& db);
  ~Transaction();
  Transaction(const Transaction&) = delete;
  Transaction& operator=(const Transaction&) = delete;
  void commit();

 private:
  Database& db_;
  bool done_ = false;
};

}  // namespace gn::store
