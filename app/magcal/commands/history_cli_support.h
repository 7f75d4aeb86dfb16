#pragma once
// What `magcal fit --history` and `magcal history` share: opening the database with errors
// mapped to the CLI's exit statuses, and who and where a record is made.
#include <string>

#include "app/magcal/arguments.h"
#include "core/history/history_store.h"

namespace magcal::cli {

/// Opens and migrates the history database `target`. A corrupt database or one with a newer
/// schema becomes InputError (exit 2); unreachable or locked stays SqlError (exit 1). Either
/// message names the database and the reason.
history::HistoryStore openHistory(const std::string& target, bool createIfMissing);

/// Runs `action` and maps a history SqlError the same way (for writes after the open).
template <typename Action>
auto withHistoryErrors(Action&& action) -> decltype(action());

/// InputError for Corrupt/Schema failures, rethrown SqlError otherwise.
[[noreturn]] void rethrowHistoryError(const history::SqlError& e);

/// --operator, else $MAGCAL_OPERATOR, else the login name.
std::string operatorName(const Arguments& args);
/// --station, else $MAGCAL_STATION, else the host name.
std::string stationName(const Arguments& args);

template <typename Action>
auto withHistoryErrors(Action&& action) -> decltype(action()) {
  try {
    return action();
  } catch (const history::SqlError& e) {
    rethrowHistoryError(e);
  }
}

}  // namespace magcal::cli
