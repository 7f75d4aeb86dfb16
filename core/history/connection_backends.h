#pragma once
// The two SqlConnection implementations; openSqlConnection() picks one by the target's form.
#include <memory>
#include <string>

#include "core/history/sql_connection.h"

namespace magcal::history {

std::unique_ptr<SqlConnection> openSqlite(const std::string& path, bool createIfMissing,
                                          int lockWaitMs);
std::unique_ptr<SqlConnection> openPostgres(const std::string& connectionString);

}  // namespace magcal::history
