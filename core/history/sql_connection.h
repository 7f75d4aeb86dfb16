#pragma once
// A small SQL connection interface with two implementations (SQLite's C API, libpq), so the
// calibration history runs the same schema and the same queries on an embedded file or on a
// PostgreSQL server several stations share. Queries use '?' placeholders; the PostgreSQL side
// turns them into $1, $2, ... Values are always bound, never pasted into the SQL text.
#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

namespace magcal::history {

enum class Dialect { Sqlite, Postgres };

/// NULL, integer, real or text; the only column types the history schema uses.
using SqlValue = std::variant<std::monostate, std::int64_t, double, std::string>;

/// Why a database operation failed, so callers can choose the exit status: Unreachable and Locked
/// are the environment (exit 1), Corrupt and Schema are bad input (exit 2).
enum class SqlFailure { Unreachable, Locked, Corrupt, Schema, Constraint, Other };

/// A failed database operation; what() names the database and the reason.
class SqlError : public std::runtime_error {
 public:
  SqlError(SqlFailure kind, const std::string& database, const std::string& reason);
  [[nodiscard]] SqlFailure kind() const { return kind_; }
  [[nodiscard]] const std::string& database() const { return database_; }
  [[nodiscard]] const std::string& reason() const { return reason_; }

 private:
  SqlFailure kind_;
  std::string database_, reason_;
};

/// One result row; columns by position, in SELECT order.
struct SqlRow {
  std::vector<SqlValue> values;
  [[nodiscard]] bool isNull(std::size_t column) const;
  [[nodiscard]] std::int64_t integer(std::size_t column) const;  ///< NULL -> 0
  [[nodiscard]] double real(std::size_t column) const;           ///< NULL -> NaN
  [[nodiscard]] std::optional<double> optionalReal(std::size_t column) const;
  [[nodiscard]] std::string text(std::size_t column) const;  ///< NULL -> ""
};

class SqlConnection {
 public:
  virtual ~SqlConnection() = default;
  [[nodiscard]] virtual Dialect dialect() const = 0;
  /// How the database was named when opened (a path or a connection string without password).
  [[nodiscard]] virtual const std::string& name() const = 0;
  /// Runs SQL without parameters or results (DDL, several statements allowed).
  virtual void exec(const std::string& sql) = 0;
  /// Prepares one statement with '?' placeholders, binds `params` in order, returns every row.
  virtual std::vector<SqlRow> query(const std::string& sql,
                                    const std::vector<SqlValue>& params = {}) = 0;
  /// Transactions: beginWrite() takes the write lock at once (SQLite BEGIN IMMEDIATE), so two
  /// writers queue instead of failing on a lock upgrade.
  virtual void beginWrite() = 0;
  virtual void commit() = 0;
  virtual void rollback() noexcept = 0;
};

/// How long a SQLite writer waits for another process's transaction before reporting "locked". A
/// history insert holds the lock for milliseconds (80 inserts from two processes take about 3 s
/// on the 2-core CI machine, core_history_store_test); 10 s covers a slow disk and a queue of
/// writers without letting a stuck process hang the caller.
inline constexpr int kDefaultLockWaitMs = 10000;

/// Opens `target`: a postgresql:// or postgres:// URI, or a libpq keyword string
/// ("host=... dbname=..."), goes to PostgreSQL; anything else is a SQLite file path. A missing
/// SQLite file is created only when `createIfMissing`.
std::unique_ptr<SqlConnection> openSqlConnection(const std::string& target, bool createIfMissing,
                                                 int lockWaitMs = kDefaultLockWaitMs);

/// True when `target` names a PostgreSQL database rather than a SQLite file.
bool isPostgresTarget(const std::string& target);

/// '?' placeholders to $1, $2, ... outside quoted strings and identifiers (for libpq).
std::string numberedPlaceholders(const std::string& sql);

/// The connection string with any password (keyword or URI) replaced by "***", for messages.
std::string redactedTarget(const std::string& target);

/// Commits on commit(), rolls back when destroyed otherwise (an exception half way leaves
/// nothing written).
class Transaction {
 public:
  explicit Transaction(SqlConnection& connection);
  ~Transaction();
  Transaction(const Transaction&) = delete;
  Transaction& operator=(const Transaction&) = delete;
  void commit();

 private:
  SqlConnection& connection_;
  bool open_ = true;
};

}  // namespace magcal::history
