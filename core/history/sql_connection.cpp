#include "core/history/sql_connection.h"

#include "core/history/connection_backends.h"

#include <cmath>
#include <regex>

namespace magcal::history {

SqlError::SqlError(SqlFailure kind, const std::string& database, const std::string& reason)
    : std::runtime_error("history database '" + database + "': " + reason),
      kind_(kind),
      database_(database),
      reason_(reason) {}

bool SqlRow::isNull(std::size_t column) const {
  return std::holds_alternative<std::monostate>(values.at(column));
}

std::int64_t SqlRow::integer(std::size_t column) const {
  const SqlValue& v = values.at(column);
  if (const auto* i = std::get_if<std::int64_t>(&v)) return *i;
  if (const auto* d = std::get_if<double>(&v)) return static_cast<std::int64_t>(*d);
  if (const auto* s = std::get_if<std::string>(&v)) return s->empty() ? 0 : std::stoll(*s);
  return 0;
}

double SqlRow::real(std::size_t column) const {
  return optionalReal(column).value_or(std::nan(""));
}

std::optional<double> SqlRow::optionalReal(std::size_t column) const {
  const SqlValue& v = values.at(column);
  if (const auto* d = std::get_if<double>(&v)) return *d;
  if (const auto* i = std::get_if<std::int64_t>(&v)) return static_cast<double>(*i);
  if (const auto* s = std::get_if<std::string>(&v)) return std::stod(*s);
  return std::nullopt;
}

std::string SqlRow::text(std::size_t column) const {
  const SqlValue& v = values.at(column);
  if (const auto* s = std::get_if<std::string>(&v)) return *s;
  if (const auto* i = std::get_if<std::int64_t>(&v)) return std::to_string(*i);
  if (const auto* d = std::get_if<double>(&v)) return std::to_string(*d);
  return "";
}

bool isPostgresTarget(const std::string& target) {
  if (target.rfind("postgresql://", 0) == 0 || target.rfind("postgres://", 0) == 0) return true;
  // libpq keyword/value strings: "host=... dbname=...". A file path holds no "word=" at its start.
  static const std::regex keyword(R"(^\s*[a-z_]+\s*=)");
  return std::regex_search(target, keyword);
}

std::string numberedPlaceholders(const std::string& sql) {
  std::string out;
  int next = 1;
  char quote = 0;  // inside '...' or "..."
  for (char c : sql) {
    if (quote) {
      if (c == quote) quote = 0;
      out += c;
    } else if (c == '\'' || c == '"') {
      quote = c;
      out += c;
    } else if (c == '?') {
      out += '$' + std::to_string(next++);
    } else {
      out += c;
    }
  }
  return out;
}

std::string redactedTarget(const std::string& target) {
  static const std::regex keywordPassword(R"((password\s*=\s*)('[^']*'|\S+))");
  static const std::regex uriPassword(R"(^(postgres(ql)?://[^:/@]*:)[^@]*@)");
  static const std::regex queryPassword(R"(([?&]password=)[^&]*)");
  std::string s = std::regex_replace(target, keywordPassword, "$1***");
  s = std::regex_replace(s, uriPassword, "$1***@");
  return std::regex_replace(s, queryPassword, "$1***");
}

std::unique_ptr<SqlConnection> openSqlConnection(const std::string& target, bool createIfMissing,
                                                 int lockWaitMs) {
  if (isPostgresTarget(target)) return openPostgres(target);
  return openSqlite(target, createIfMissing, lockWaitMs);
}

Transaction::Transaction(SqlConnection& connection) : connection_(connection) {
  connection_.beginWrite();
}

Transaction::~Transaction() {
  if (open_) connection_.rollback();
}

void Transaction::commit() {
  connection_.commit();
  open_ = false;
}

}  // namespace magcal::history
