#include "core/history/migrations.h"

#include "core/io/calibration_file.h"

namespace magcal::history {
namespace {

// Key of the PostgreSQL advisory lock that serialises migrations (any fixed 64-bit number;
// this one is "MAGCALHI" in ASCII).
constexpr std::int64_t kMigrationLockKey = 0x4d414743414c4849;

void replaceAll(std::string& text, const std::string& from, const std::string& to) {
  for (std::size_t at = text.find(from); at != std::string::npos;
       at = text.find(from, at + to.size()))
    text.replace(at, from.size(), to);
}

}  // namespace

const std::vector<Migration>& historyMigrations() {
  static const std::vector<Migration> migrations = {
      {1, "calibration_session: one record per calibration session",
       "CREATE TABLE calibration_session ("
       " id {id},"
       " recorded_utc TEXT NOT NULL,"
       " kind TEXT NOT NULL,"
       " station TEXT NOT NULL,"
       " operator_name TEXT NOT NULL,"
       " device_model TEXT NOT NULL,"
       " device_serial TEXT NOT NULL,"
       " device_firmware TEXT NOT NULL,"
       " device_protocol TEXT NOT NULL,"
       " calibration_json TEXT NOT NULL,"
       " unit TEXT NOT NULL,"
       " hard_iron_x {real} NOT NULL, hard_iron_y {real} NOT NULL, hard_iron_z {real} NOT NULL,"
       " field_strength {real} NOT NULL,"
       " residual_rms {real}, residual_rms_percent {real}, coverage_fraction {real},"
       " predicted_heading_error_deg {real}, heading_rms_deg {real}, heading_max_deg {real},"
       " verdict TEXT NOT NULL,"
       " verdict_reasons TEXT NOT NULL,"
       " report TEXT NOT NULL,"
       " write_back TEXT NOT NULL,"
       " write_back_trace TEXT NOT NULL)"},
      {2, "rollback_of and the per-device index",
       "ALTER TABLE calibration_session ADD COLUMN rollback_of {bigint}"
       " REFERENCES calibration_session(id);"
       "CREATE INDEX calibration_session_by_device"
       " ON calibration_session (device_serial, recorded_utc)"},
  };
  return migrations;
}

std::string sqlFor(const Migration& migration, Dialect dialect) {
  std::string sql = migration.sql;
  const bool pg = dialect == Dialect::Postgres;
  // SQLite: AUTOINCREMENT so ids of deleted rows are never reused (a record id printed on a
  // report must keep naming that record). PostgreSQL: an identity column (SQL standard).
  replaceAll(
      sql, "{id}",
      pg ? "BIGINT GENERATED ALWAYS AS IDENTITY PRIMARY KEY" : "INTEGER PRIMARY KEY AUTOINCREMENT");
  replaceAll(sql, "{real}", pg ? "DOUBLE PRECISION" : "REAL");  // PostgreSQL REAL is 4 bytes
  replaceAll(sql, "{bigint}", pg ? "BIGINT" : "INTEGER");
  return sql;
}

int schemaVersion(SqlConnection& connection) {
  const bool pg = connection.dialect() == Dialect::Postgres;
  const auto exists = connection.query(
      pg ? "SELECT COUNT(*) FROM information_schema.tables WHERE table_name = 'schema_version'"
           " AND table_schema = current_schema()"
         : "SELECT COUNT(*) FROM sqlite_master WHERE type = 'table' AND name = 'schema_version'");
  if (exists.empty() || exists[0].integer(0) == 0) return 0;
  const auto rows = connection.query("SELECT COALESCE(MAX(version), 0) FROM schema_version");
  return rows.empty() ? 0 : static_cast<int>(rows[0].integer(0));
}

int applyMigrations(SqlConnection& connection, const std::vector<Migration>& migrations) {
  const int latest = migrations.empty() ? 0 : migrations.back().version;
  // Up to date: no write lock, so reading a history needs no write access.
  if (schemaVersion(connection) == latest) return latest;
  Transaction transaction(connection);
  if (connection.dialect() == Dialect::Postgres)
    connection.query("SELECT pg_advisory_xact_lock(?)", {kMigrationLockKey});
  connection.exec(
      "CREATE TABLE IF NOT EXISTS schema_version (version INTEGER PRIMARY KEY,"
      " applied_utc TEXT NOT NULL, description TEXT NOT NULL)");
  const int current = schemaVersion(connection);
  if (current > latest)
    throw SqlError(SqlFailure::Schema, connection.name(),
                   "schema version " + std::to_string(current) +
                       " is newer than this magcal knows (" + std::to_string(latest) +
                       "): use a newer magcal");
  for (const Migration& m : migrations) {
    if (m.version <= current) continue;
    connection.exec(sqlFor(m, connection.dialect()));
    connection.query(
        "INSERT INTO schema_version (version, applied_utc, description) VALUES (?, ?, ?)",
        {static_cast<std::int64_t>(m.version), io::utcNowIso8601(), m.description});
  }
  transaction.commit();
  return latest;
}

}  // namespace magcal::history
