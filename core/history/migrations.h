#pragma once
// Versioned schema migrations: schema_version holds one row per applied migration; at open, the
// ones the database lacks are applied in order inside one transaction (PostgreSQL: under an
// advisory lock, so two stations opening a fresh database at once do not both migrate it).
#include <string>
#include <vector>

#include "core/history/sql_connection.h"

namespace magcal::history {

struct Migration {
  int version = 0;
  std::string description;
  /// Portable SQL with dialect tokens: {id} (identity primary key), {real} (double precision),
  /// {bigint} (64-bit integer). Several statements separated by ';'.
  std::string sql;
};

/// The history schema's migrations, oldest first (docs/history.md lists them).
const std::vector<Migration>& historyMigrations();

/// The migration SQL with its tokens replaced for `dialect`.
std::string sqlFor(const Migration& migration, Dialect dialect);

/// Brings the database to the last of `migrations` and returns that version. A database newer
/// than the last known migration is refused (SqlError Schema) and left untouched.
int applyMigrations(SqlConnection& connection, const std::vector<Migration>& migrations);

/// Current schema version (0 for an empty database).
int schemaVersion(SqlConnection& connection);

}  // namespace magcal::history
