// SqlConnection over libpq: the history database several stations share.
#include <libpq-fe.h>

#include <cstdio>
#include <memory>

#include "core/history/connection_backends.h"
#include "core/history/sql_connection.h"

namespace magcal::history {
namespace {

// PostgreSQL type OIDs (server/catalog/pg_type.h, stable since 7.x): the numeric result columns.
constexpr Oid kInt8Oid = 20, kInt2Oid = 21, kInt4Oid = 23, kFloat4Oid = 700, kFloat8Oid = 701,
              kNumericOid = 1700;

// SQLSTATE classes (PostgreSQL manual, appendix A).
SqlFailure failureOfState(const std::string& state) {
  if (state.rfind("08", 0) == 0 || state.rfind("57P", 0) == 0) return SqlFailure::Unreachable;
  if (state == "40P01" || state == "55P03" || state == "40001") return SqlFailure::Locked;
  if (state.rfind("23", 0) == 0) return SqlFailure::Constraint;
  if (state.rfind("42", 0) == 0) return SqlFailure::Schema;
  if (state == "XX001" || state == "XX002") return SqlFailure::Corrupt;
  return SqlFailure::Other;
}

void ignoreNotice(void*, const char*) {}  // "relation already exists, skipping" and the like

std::string trimmed(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  return s;
}

class PostgresConnection final : public SqlConnection {
 public:
  explicit PostgresConnection(const std::string& target)
      : name_(redactedTarget(target)), conn_(PQconnectdb(target.c_str())) {
    if (!conn_) throw SqlError(SqlFailure::Unreachable, name_, "out of memory in libpq");
    if (PQstatus(conn_) != CONNECTION_OK) {
      const std::string why = trimmed(PQerrorMessage(conn_));
      PQfinish(conn_);
      conn_ = nullptr;
      throw SqlError(SqlFailure::Unreachable, name_, "cannot connect: " + why);
    }
    PQsetNoticeProcessor(conn_, ignoreNotice, nullptr);
  }
  ~PostgresConnection() override { PQfinish(conn_); }

  [[nodiscard]] Dialect dialect() const override { return Dialect::Postgres; }
  [[nodiscard]] const std::string& name() const override { return name_; }

  void exec(const std::string& sql) override { check(PQexec(conn_, sql.c_str())); }

  std::vector<SqlRow> query(const std::string& sql, const std::vector<SqlValue>& params) override {
    std::vector<std::string> texts(params.size());
    std::vector<const char*> values(params.size(), nullptr);
    std::vector<Oid> types(params.size(), 0);  // 0: the server infers text and NULL types
    for (std::size_t i = 0; i < params.size(); ++i) {
      if (const auto* n = std::get_if<std::int64_t>(&params[i])) {
        texts[i] = std::to_string(*n);
        types[i] = kInt8Oid;
      } else if (const auto* d = std::get_if<double>(&params[i])) {
        char buf[32];
        std::snprintf(buf, sizeof buf, "%.17g", *d);  // round-trips every double
        texts[i] = buf;
        types[i] = kFloat8Oid;
      } else if (const auto* s = std::get_if<std::string>(&params[i])) {
        texts[i] = *s;
      } else {
        continue;  // NULL
      }
      values[i] = texts[i].c_str();
    }
    PGresult* res =
        PQexecParams(conn_, numberedPlaceholders(sql).c_str(), static_cast<int>(params.size()),
                     types.data(), values.data(), nullptr, nullptr, 0);
    std::unique_ptr<PGresult, void (*)(PGresult*)> guard(check(res, false), PQclear);
    std::vector<SqlRow> rows;
    const int columns = PQnfields(res);
    for (int r = 0; r < PQntuples(res); ++r) {
      SqlRow row;
      for (int c = 0; c < columns; ++c) row.values.push_back(valueOf(res, r, c));
      rows.push_back(std::move(row));
    }
    return rows;
  }

  void beginWrite() override { exec("BEGIN"); }
  void commit() override { exec("COMMIT"); }
  void rollback() noexcept override {
    if (PGresult* res = PQexec(conn_, "ROLLBACK")) PQclear(res);
  }

 private:
  // Throws SqlError unless `res` succeeded; clears it unless `keep`.
  PGresult* check(PGresult* res, bool clear = true) {
    const ExecStatusType status = res ? PQresultStatus(res) : PGRES_FATAL_ERROR;
    if (status != PGRES_COMMAND_OK && status != PGRES_TUPLES_OK) {
      const char* state = res ? PQresultErrorField(res, PG_DIAG_SQLSTATE) : nullptr;
      SqlFailure kind = state ? failureOfState(state) : SqlFailure::Other;
      if (PQstatus(conn_) == CONNECTION_BAD) kind = SqlFailure::Unreachable;
      const std::string why = trimmed(res ? PQresultErrorMessage(res) : PQerrorMessage(conn_));
      PQclear(res);
      throw SqlError(kind, name_, why.empty() ? "query failed" : why);
    }
    if (clear) {
      PQclear(res);
      return nullptr;
    }
    return res;
  }

  static SqlValue valueOf(const PGresult* res, int r, int c) {
    if (PQgetisnull(res, r, c)) return std::monostate{};
    const std::string text = PQgetvalue(res, r, c);
    switch (PQftype(res, c)) {
      case kInt8Oid:
      case kInt2Oid:
      case kInt4Oid:
        return static_cast<std::int64_t>(std::stoll(text));
      case kFloat4Oid:
      case kFloat8Oid:
      case kNumericOid:
        return std::stod(text);
      default:
        return text;
    }
  }

  std::string name_;
  PGconn* conn_ = nullptr;
};

}  // namespace

std::unique_ptr<SqlConnection> openPostgres(const std::string& connectionString) {
  return std::make_unique<PostgresConnection>(connectionString);
}

}  // namespace magcal::history
