#include "app/magcal/commands/history_cli_support.h"

#include <unistd.h>

#include <cstdlib>

#include "core/common/input_error.h"

namespace magcal::cli {
namespace {

std::string environment(const char* name) {
  const char* value = std::getenv(name);
  return value ? value : "";
}

}  // namespace

void rethrowHistoryError(const history::SqlError& e) {
  if (e.kind() == history::SqlFailure::Corrupt || e.kind() == history::SqlFailure::Schema)
    throw InputError("history database '" + e.database() + "'", 0, e.reason());
  throw e;
}

history::HistoryStore openHistory(const std::string& target, bool createIfMissing) {
  if (target.empty())
    throw UsageError("--db/--history needs a database: a file or postgresql://...");
  return withHistoryErrors([&] { return history::HistoryStore::open(target, createIfMissing); });
}

std::string operatorName(const Arguments& args) {
  if (auto given = args.value("--operator")) return *given;
  for (const char* name : {"MAGCAL_OPERATOR", "USER", "LOGNAME"})
    if (!environment(name).empty()) return environment(name);
  return "";
}

std::string stationName(const Arguments& args) {
  if (auto given = args.value("--station")) return *given;
  if (!environment("MAGCAL_STATION").empty()) return environment("MAGCAL_STATION");
  char host[256] = {};
  return ::gethostname(host, sizeof host - 1) == 0 ? host : "";
}

}  // namespace magcal::cli
