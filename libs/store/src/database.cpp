// Opening (with schema checks and migration), statements and transactions.
#include "gn/store/database.hpp"

#include <sqlite3.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "gn/core/error.hpp"
#include "gn/store/state_statistics.hpp"
#include "schema_sql.hpp"

namespace gn::store {
namespace {

constexpr int kBusyTimeoutMs = 120000;

/// A path as an SQLite URI ("file:" + the path with '%', '?' and '#' escaped).
std::string uri_of(const std::string& path) {
  std::string out = "file:";
  for (const char c : path) {
    if (c == '%' || c == '?' || c == '#') {
      out += fmt::format("%{:02X}", static_cast<unsigned char>(c));
    } else {
      out += c;
    }
  }
  return out;
}

/// True when this process may write the file and create files beside it (the -wal, -shm).
bool writable_in_place(const std::string& path) {
  const std::filesystem::path p(path);
  const std::string dir = p.has_parent_path() ? p.parent_path().string() : std::string(".");
  return access(path.c_str(), W_OK) == 0 && access(dir.c_str(), W_OK) == 0;
}

void remove_with_side_files(const std::string& path) {
  for (const char* suffix : {"", "-wal", "-shm", "-journal"}) ::unlink((path + suffix).c_str());
}

}  // namespace

Database::Database(const std::string& path, OpenMode mode, Journal journal) : path_(path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) usage_error("database '{}' is a directory", path);
  if (!std::filesystem::exists(path, ec)) {
    if (mode != OpenMode::ReadWrite) usage_error("database '{}' does not exist", path);
    // A path that cannot be created is the user's (exit 2), named as given.
    const std::filesystem::path target(path);
    const std::string dir = target.has_parent_path() ? target.parent_path().string() : ".";
    if (!std::filesystem::is_directory(dir, ec))
      usage_error("cannot create database '{}': no directory '{}'", path, dir);
    if (access(dir.c_str(), W_OK) != 0)
      usage_error("cannot create database '{}': {}", path, std::strerror(errno));
    // Build the schema in a temporary file and link it into place: link() fails if another
    // process got there first, whose complete database is then used. Where hard links are not
    // supported the file is created in place (the transaction below still serialises that).
    const std::string fresh = fmt::format("{}.new-{}", path, getpid());
    remove_with_side_files(fresh);  // left by a killed process that had this pid
    try {
      Database made(NewFile{}, fresh, journal);
    } catch (...) {
      remove_with_side_files(fresh);
      throw;
    }
    const int linked = ::link(fresh.c_str(), path.c_str());
    const int link_errno = errno;
    remove_with_side_files(fresh);
    if (linked != 0 && link_errno != EEXIST && link_errno != EPERM && link_errno != ENOTSUP &&
        link_errno != EXDEV)
      usage_error("cannot create database '{}': {}", path, std::strerror(link_errno));
  }
  int flags = mode == OpenMode::ReadOnly ? SQLITE_OPEN_READONLY : SQLITE_OPEN_READWRITE;
  if (mode == OpenMode::ReadWrite) flags |= SQLITE_OPEN_CREATE;  // only if the link failed
  std::string name = path;
  if (mode == OpenMode::ReadOnly && !writable_in_place(path)) {
    // A read-only archive: nobody can be writing it, so read it as immutable (no locks, no
    // -shm). Changes still in a -wal beside it would be invisible: refuse rather than mislead.
    if (std::filesystem::file_size(path + "-wal", ec) > 0 && !ec)
      runtime_error(
          "database '{}' is read-only but its '{}-wal' holds changes not yet merged into it; "
          "open it once where it is writable, or copy both files",
          path, path);
    name = uri_of(path) + "?immutable=1";
    flags |= SQLITE_OPEN_URI;
  }
  open(flags, name);
  try {
    open_checked(mode, journal);
  } catch (...) {
    sqlite3_close(db_);
    db_ = nullptr;
    throw;
  }
}

Database::Database(NewFile, const std::string& path, Journal journal) : path_(path) {
  open(SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, path);
  try {
    open_checked(OpenMode::ReadWrite, journal);
  } catch (...) {
    sqlite3_close(db_);
    db_ = nullptr;
    throw;
  }
}

void Database::open(int flags, const std::string& name) {
  const int rc = sqlite3_open_v2(name.c_str(), &db_, flags | SQLITE_OPEN_NOMUTEX, nullptr);
  if (rc != SQLITE_OK) {
    const std::string msg = db_ ? sqlite3_errmsg(db_) : sqlite3_errstr(rc);
    sqlite3_close(db_);
    db_ = nullptr;
    usage_error("cannot open database '{}': {}", path_, msg);
  }
  sqlite3_extended_result_codes(db_, 1);
  sqlite3_busy_timeout(db_, kBusyTimeoutMs);
}

Database::~Database() {
  if (db_) sqlite3_close(db_);
}

void Database::check(int rc, std::string_view what) const {
  if (rc == SQLITE_OK || rc == SQLITE_ROW || rc == SQLITE_DONE) return;
  runtime_error("database '{}': {}: {}", path_, what, sqlite3_errmsg(db_));
}

void Database::exec(std::string_view sql) {
  char* err = nullptr;
  const std::string text(sql);
  const int rc = sqlite3_exec(db_, text.c_str(), nullptr, nullptr, &err);
  if (rc != SQLITE_OK) {
    const std::string msg = err ? err : sqlite3_errstr(rc);
    sqlite3_free(err);
    runtime_error("database '{}': {}", path_, msg);
  }
}

int Database::schema_version() const {
  Statement st(const_cast<Database&>(*this), "PRAGMA user_version");
  st.step();
  return static_cast<int>(st.column_int(0));
}

std::int64_t Database::last_insert_rowid() const { return sqlite3_last_insert_rowid(db_); }

std::int64_t Database::changes() const { return sqlite3_changes64(db_); }

void Database::unstamped_schema(std::int64_t objects) {
  // Guess the version from the newest migration whose first new table (CREATE TABLE t) or
  // column (ALTER TABLE t ADD COLUMN c), whichever comes first, exists.
  const auto word_after = [](std::string_view sql, std::size_t at) {
    return std::string(sql.substr(at, sql.find_first_of(" (;", at) - at));
  };
  std::int64_t guess = 0;
  for (std::size_t k = 0; k < detail::migrations().size(); ++k) {
    const std::string_view sql = detail::migrations()[k];
    constexpr std::string_view kCreate = "CREATE TABLE ", kAlter = "ALTER TABLE ",
                               kAdd = " ADD COLUMN ";
    const auto create = sql.find(kCreate);
    auto alter = sql.find(kAlter);
    while (alter != std::string_view::npos &&
           sql.substr(0, sql.find(';', alter)).find(kAdd, alter) == std::string_view::npos)
      alter = sql.find(kAlter, alter + 1);
    if (create == std::string_view::npos && alter == std::string_view::npos) continue;
    bool found = false;
    if (alter < create) {
      const std::string table = word_after(sql, alter + kAlter.size());
      const std::string column = word_after(sql, sql.find(kAdd, alter) + kAdd.size());
      Statement st(*this, "SELECT count(*) FROM pragma_table_info(?) WHERE name = ?");
      st.bind(1, std::string_view(table)).bind(2, std::string_view(column));
      found = st.step() && st.column_int(0) > 0;
    } else {
      Statement st(*this, "SELECT count(*) FROM sqlite_schema WHERE type = 'table' AND name = ?");
      st.bind(1, std::string_view(word_after(sql, create + kCreate.size())));
      found = st.step() && st.column_int(0) > 0;
    }
    if (found) guess = static_cast<std::int64_t>(k) + 1;
  }
  usage_error(
      "database '{}' has {} schema objects but user_version 0, so its schema version is unknown "
      "and it cannot be migrated; its tables match version {}: if it is, set it with sqlite3 "
      "'{}' 'PRAGMA user_version = {}'",
      path_, objects, guess, path_, guess);
}

void Database::open_checked(OpenMode mode, Journal journal) {
  // Read-only probes first: nothing below may write to a file that turns out not to be ours.
  std::int64_t app_id = 0, version = 0, objects = 0;
  {
    sqlite3_stmt* st = nullptr;
    const char* probe =
        "SELECT (SELECT application_id FROM pragma_application_id),"
        " (SELECT user_version FROM pragma_user_version),"
        " (SELECT count(*) FROM sqlite_schema)";
    int rc = sqlite3_prepare_v2(db_, probe, -1, &st, nullptr);
    if (rc == SQLITE_OK) rc = sqlite3_step(st);
    if (rc == SQLITE_ROW) {
      app_id = sqlite3_column_int64(st, 0);
      version = sqlite3_column_int64(st, 1);
      objects = sqlite3_column_int64(st, 2);
    }
    sqlite3_finalize(st);
    if ((rc & 0xff) == SQLITE_NOTADB || (rc & 0xff) == SQLITE_CORRUPT)
      usage_error("'{}' is not an SQLite database (or it is corrupt)", path_);
    if (rc != SQLITE_ROW)
      runtime_error("cannot read database '{}': {}", path_, sqlite3_errmsg(db_));
  }
  const auto latest = static_cast<std::int64_t>(detail::migrations().size());
  const bool ours = app_id == kApplicationId;
  if (!ours && !(app_id == 0 && objects == 0))
    usage_error(
        "'{}' is not a granular-networks database (application_id {:#x}, {} schema objects)", path_,
        app_id, objects);
  if (ours && version > latest)
    usage_error(
        "database '{}' has schema version {}, newer than this build supports ({}); "
        "use a newer granular-networks",
        path_, version, latest);
  if (!ours && mode != OpenMode::ReadWrite)
    usage_error(
        "database '{}' is empty (no results schema): tapsim, compress and netan import create one",
        path_);
  if (ours && version == 0 && objects > 0) unstamped_schema(objects);
  if (mode == OpenMode::ReadOnly) {
    if (version < latest)
      usage_error(
          "database '{}' has the older schema version {}; a command that writes to it (netan "
          "analyze, or tapsim/compress --resume) migrates it to version {} first",
          path_, version, latest);
    exec("PRAGMA foreign_keys = ON");
    return;
  }
  // The journal is the file's: set on creation, kept afterwards (a rollback-journal shard on a
  // cluster's shared folder stays one when a tool resumes it).
  if (!ours)
    exec(journal == Journal::Wal ? "PRAGMA journal_mode = WAL" : "PRAGMA journal_mode = DELETE");
  exec("PRAGMA synchronous = FULL");
  if (ours && version == latest) {
    exec("PRAGMA foreign_keys = ON");
    return;
  }

  // Create or migrate under the write lock; re-read the version inside the transaction in
  // case another process did it first. Foreign keys stay off until the migration is committed
  // (the pragma is a no-op inside a transaction): rebuilding a parent table (004) must not
  // cascade to its children. A foreign-key check ends the migration instead.
  Transaction tx(*this);
  std::int64_t current = 0;
  {
    Statement st(*this,
                 "SELECT (SELECT application_id FROM pragma_application_id), "
                 "(SELECT user_version FROM pragma_user_version)");
    st.step();
    current = st.column_int(0) == kApplicationId ? st.column_int(1) : 0;
  }
  for (auto v = current; v < latest; ++v) exec(detail::migrations()[static_cast<std::size_t>(v)]);
  if (current < latest) {
    create_state_views(*this);
    refresh_state_statistics(*this);
  }
  {
    Statement fk(*this, "PRAGMA foreign_key_check");
    if (fk.step())
      runtime_error("database '{}': migration to schema {} broke a foreign key in table '{}'",
                    path_, latest, fk.column_text(0));
  }
  exec(fmt::format("PRAGMA application_id = {}", kApplicationId));
  exec(fmt::format("PRAGMA user_version = {}", latest));
  tx.commit();
  exec("PRAGMA foreign_keys = ON");
}

void Database::require_intact() {
  Statement st(*this, "PRAGMA quick_check(1)");
  std::string first;
  try {
    if (st.step()) first = st.column_text(0);
  } catch (const RuntimeError& e) {
    usage_error("database '{}' is damaged ({}); nothing was written", path_, e.what());
  }
  if (first != "ok")
    usage_error("database '{}' is damaged (quick_check: {}); nothing was written", path_,
                gn::quoted(first, 120));
}

Statement::Statement(Database& db, std::string_view sql) : db_(db) {
  db_.check(
      sqlite3_prepare_v2(db.handle(), sql.data(), static_cast<int>(sql.size()), &stmt_, nullptr),
      fmt::format("prepare '{}'", sql));
}

Statement::~Statement() { sqlite3_finalize(stmt_); }

Statement& Statement::bind(int index, std::int64_t value) {
  db_.check(sqlite3_bind_int64(stmt_, index, value), "bind");
  return *this;
}
Statement& Statement::bind(int index, double value) {
  db_.check(sqlite3_bind_double(stmt_, index, value), "bind");
  return *this;
}
Statement& Statement::bind(int index, std::string_view value) {
  db_.check(sqlite3_bind_text(stmt_, index, value.data(), static_cast<int>(value.size()),
                              SQLITE_TRANSIENT),
            "bind");
  return *this;
}
Statement& Statement::bind(int index, std::nullopt_t) {
  db_.check(sqlite3_bind_null(stmt_, index), "bind");
  return *this;
}
Statement& Statement::bind(int index, const std::optional<double>& value) {
  return value ? bind(index, *value) : bind(index, std::nullopt);
}

Statement& Statement::bind_column(int index, const Statement& from, int column) {
  db_.check(sqlite3_bind_value(stmt_, index, sqlite3_column_value(from.stmt_, column)), "bind");
  return *this;
}

int Statement::column_count() const { return sqlite3_column_count(stmt_); }

bool Statement::step() {
  const int rc = sqlite3_step(stmt_);
  if (rc == SQLITE_ROW) return true;
  if (rc == SQLITE_DONE) return false;
  db_.check(rc, fmt::format("step '{}'", sqlite3_sql(stmt_)));
  return false;
}

void Statement::run() {
  while (step()) {
  }
  reset();
}

void Statement::reset() {
  sqlite3_reset(stmt_);
  sqlite3_clear_bindings(stmt_);
}

std::int64_t Statement::column_int(int index) const { return sqlite3_column_int64(stmt_, index); }
double Statement::column_double(int index) const { return sqlite3_column_double(stmt_, index); }
std::string Statement::column_text(int index) const {
  const auto* text = sqlite3_column_text(stmt_, index);
  return text ? std::string(reinterpret_cast<const char*>(text)) : std::string();
}
bool Statement::column_is_null(int index) const {
  return sqlite3_column_type(stmt_, index) == SQLITE_NULL;
}
std::optional<double> Statement::column_optional_double(int index) const {
  if (column_is_null(index)) return std::nullopt;
  return column_double(index);
}

Transaction::Transaction(Database& db) : db_(db) { db_.exec("BEGIN IMMEDIATE"); }

Transaction::~Transaction() {
  if (!done_) sqlite3_exec(db_.handle(), "ROLLBACK", nullptr, nullptr, nullptr);
}

void Transaction::commit() {
  db_.exec("COMMIT");
  done_ = true;
}

}  // namespace gn::store
