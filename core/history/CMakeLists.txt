# magcal_history: the calibration history in SQLite (default) or PostgreSQL, one code path.
find_package(PkgConfig REQUIRED)
pkg_check_modules(SQLITE3 REQUIRED IMPORTED_TARGET sqlite3)  # Debian libsqlite3-dev
find_package(PostgreSQL REQUIRED)                            # Debian libpq-dev
add_library(magcal_history STATIC sql_connection.cpp sqlite_connection.cpp postgres_connection.cpp
                                  migrations.cpp history_store.cpp history_json.cpp)
target_link_libraries(magcal_history PUBLIC magcal_common magcal_io
                      PRIVATE PkgConfig::SQLITE3 PostgreSQL::PostgreSQL)
