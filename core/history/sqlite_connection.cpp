// SqlConnection over SQLite's C API: one file, no server, no set-up.
#include <sqlite3.h>

#include <chrono>
#include <cstring>
#include <filesystem>
#include <thread>

#include "core/history/connection_backends.h"
#include "core/history/sql_connection.h"

namespace magcal::history {
namespace {

SqlFailure failureOf(int code) {
  switch (code & 0xff) {
    case SQLITE_BUSY:
    case SQLITE_LOCKED:
      return SqlFailure::Locked;
    case SQLITE_CORRUPT:
    case SQLITE_NOTADB:
      return SqlFailure::Corrupt;
    case SQLITE_CANTOPEN:
    case SQLITE_PERM:
    case SQLITE_READONLY:
    case SQLITE_IOERR:
    case SQLITE_FULL:
      return SqlFailure::Unreachable;
    case SQLITE_CONSTRAINT:
      return SqlFailure::Constraint;
    default:
      return SqlFailure::Other;
  }
}

class SqliteConnection final : public SqlConnection {
 public:
  SqliteConnection(const std::string& path, bool createIfMissing, int lockWaitMs)
      : name_(path), lockWaitMs_(lockWaitMs) {
    if (!createIfMissing && !std::filesystem::exists(path))
      throw SqlError(SqlFailure::Unreachable, name_, "no such file (nothing recorded yet?)");
    const int flags =
        SQLITE_OPEN_READWRITE | (createIfMissing ? SQLITE_OPEN_CREATE : 0) | SQLITE_OPEN_FULLMUTEX;
    const int rc = sqlite3_open_v2(path.c_str(), &db_, flags, nullptr);
    if (rc != SQLITE_OK) {
      const std::string why = db_ ? sqlite3_errmsg(db_) : sqlite3_errstr(rc);
      sqlite3_close(db_);
      db_ = nullptr;
      throw SqlError(failureOf(rc), name_, "cannot open: " + why);
    }
    sqlite3_extended_result_codes(db_, 1);
    sqlite3_busy_timeout(db_, lockWaitMs_);
    exec("PRAGMA foreign_keys = ON");
  }
  ~SqliteConnection() override { sqlite3_close(db_); }

  [[nodiscard]] Dialect dialect() const override { return Dialect::Sqlite; }
  [[nodiscard]] const std::string& name() const override { return name_; }

  void exec(const std::string& sql) override {
    char* message = nullptr;
    const int rc = sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &message);
    if (rc != SQLITE_OK) {
      std::string why = message ? message : sqlite3_errstr(rc);
      sqlite3_free(message);
      fail(rc, why);
    }
  }

  std::vector<SqlRow> query(const std::string& sql, const std::vector<SqlValue>& params) override {
    sqlite3_stmt* stmt = nullptr;
    int rc = sqlite3_prepare_v2(db_, sql.c_str(), -1, &stmt, nullptr);
    if (rc != SQLITE_OK) fail(rc, sqlite3_errmsg(db_));
    std::unique_ptr<sqlite3_stmt, int (*)(sqlite3_stmt*)> guard(stmt, sqlite3_finalize);
    for (std::size_t i = 0; i < params.size(); ++i) bind(stmt, static_cast<int>(i + 1), params[i]);
    std::vector<SqlRow> rows;
    while ((rc = sqlite3_step(stmt)) == SQLITE_ROW) rows.push_back(rowOf(stmt));
    if (rc != SQLITE_DONE) fail(rc, sqlite3_errmsg(db_));
    return rows;
  }

  void beginWrite() override { exec("BEGIN IMMEDIATE"); }
  void commit() override { exec("COMMIT"); }
  void rollback() noexcept override { sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr); }

 private:
  [[noreturn]] void fail(int rc, const std::string& why) {
    std::string reason = why;
    if (failureOf(rc) == SqlFailure::Locked)
      reason += " (another process held it for more than " + std::to_string(lockWaitMs_) + " ms)";
    if (failureOf(rc) == SqlFailure::Corrupt) reason += " (not a SQLite database, or damaged)";
    // SQLite says only "disk I/O error" or "database or disk is full"; the system's reason
    // (Input/output error, No space left on device, File too large) tells the user which.
    const int code = rc & 0xff;
    if (code == SQLITE_IOERR || code == SQLITE_FULL) {
      const int error = lastSystemError();
      if (error != 0) reason += std::string(" (") + std::strerror(error) + ")";
    }
    throw SqlError(failureOf(rc), name_, reason);
  }

  /// The errno of the database file's last failed read or write (the unix VFS keeps it per
  /// file; sqlite3_system_errno is only the errno of the moment, often overwritten by the
  /// rollback that followed).
  int lastSystemError() {
    int error = 0;
    if (sqlite3_file_control(db_, "main", SQLITE_FCNTL_LAST_ERRNO, &error) != SQLITE_OK) error = 0;
    return error != 0 ? error : sqlite3_system_errno(db_);
  }

  void bind(sqlite3_stmt* stmt, int index, const SqlValue& value) {
    int rc = SQLITE_OK;
    if (const auto* i = std::get_if<std::int64_t>(&value)) {
      rc = sqlite3_bind_int64(stmt, index, *i);
    } else if (const auto* d = std::get_if<double>(&value)) {
      rc = sqlite3_bind_double(stmt, index, *d);
    } else if (const auto* s = std::get_if<std::string>(&value)) {
      rc = sqlite3_bind_text(stmt, index, s->data(), static_cast<int>(s->size()), SQLITE_TRANSIENT);
    } else {
      rc = sqlite3_bind_null(stmt, index);
    }
    if (rc != SQLITE_OK) fail(rc, sqlite3_errmsg(db_));
  }

  static SqlRow rowOf(sqlite3_stmt* stmt) {
    SqlRow row;
    const int n = sqlite3_column_count(stmt);
    for (int c = 0; c < n; ++c) {
      switch (sqlite3_column_type(stmt, c)) {
        case SQLITE_INTEGER:
          row.values.emplace_back(static_cast<std::int64_t>(sqlite3_column_int64(stmt, c)));
          break;
        case SQLITE_FLOAT:
          row.values.emplace_back(sqlite3_column_double(stmt, c));
          break;
        case SQLITE_NULL:
          row.values.emplace_back(std::monostate{});
          break;
        default: {
          const auto* text = reinterpret_cast<const char*>(sqlite3_column_text(stmt, c));
          row.values.emplace_back(std::string(
              text ? text : "", static_cast<std::size_t>(sqlite3_column_bytes(stmt, c))));
        }
      }
    }
    return row;
  }

  std::string name_;
  int lockWaitMs_;
  sqlite3* db_ = nullptr;
};

}  // namespace

std::unique_ptr<SqlConnection> openSqlite(const std::string& path, bool createIfMissing,
                                          int lockWaitMs) {
  return std::make_unique<SqliteConnection>(path, createIfMissing, lockWaitMs);
}

}  // namespace magcal::history
