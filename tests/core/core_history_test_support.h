#pragma once
// History tests run on SQLite always and, with MAGCAL_TEST_PG set (a libpq keyword string or
// postgresql:// URI), the same tests on PostgreSQL, each run in a schema of its own that is
// dropped afterwards. In CI (CI=true) a missing MAGCAL_TEST_PG is a failure, not a skip, so a
// server that failed to start cannot pass unnoticed.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <random>
#include <string>

#include "core/history/sql_connection.h"
#include "core/io/calibration_file.h"

namespace magcal::test {

inline std::string postgresBase() {
  const char* pg = std::getenv("MAGCAL_TEST_PG");
  return pg ? pg : "";
}

inline bool inCi() {
  const char* ci = std::getenv("CI");
  return ci && std::string(ci) == "true";
}

/// The connection string with search_path set to `schema` (libpq's "options" parameter).
inline std::string withSearchPath(const std::string& base, const std::string& schema) {
  if (base.rfind("postgres", 0) == 0 && base.find("://") != std::string::npos)
    return base + (base.find('?') == std::string::npos ? "?" : "&") + "options=-csearch_path%3D" +
           schema;
  return base + " options='-c search_path=" + schema + "'";
}

/// A database for one test: a fresh SQLite file, or a fresh PostgreSQL schema.
class TestDatabase {
 public:
  TestDatabase(const std::string& backend, const std::string& name) : backend_(backend) {
    std::random_device random;
    // A valid, short identifier (PostgreSQL names end at 63 bytes): letters, digits, '_'.
    std::string stem;
    for (char c : name.substr(0, 32))
      stem += std::isalnum(static_cast<unsigned char>(c))
                  ? static_cast<char>(std::tolower(static_cast<unsigned char>(c)))
                  : '_';
    const std::string unique =
        stem + "_" + std::to_string(::getpid()) + "_" + std::to_string(random() % 1000000);
    if (backend == "sqlite") {
      const char* base = std::getenv("MAGCAL_TEST_OUTPUT");
      dir_ = std::filesystem::path(base && *base ? base : "/tmp") / ("history_" + unique);
      std::filesystem::create_directories(dir_);
      target_ = (dir_ / "history.db").string();
      return;
    }
    schema_ = "magcal_test_" + unique;
    auto admin = history::openSqlConnection(postgresBase(), false);
    admin->exec("CREATE SCHEMA " + schema_);
    target_ = withSearchPath(postgresBase(), schema_);
  }
  ~TestDatabase() {
    if (!dir_.empty()) std::filesystem::remove_all(dir_);
    if (!schema_.empty()) {
      try {
        history::openSqlConnection(postgresBase(), false)
            ->exec("DROP SCHEMA " + schema_ + " CASCADE");
      } catch (const std::exception&) {
      }
    }
  }
  [[nodiscard]] const std::string& target() const { return target_; }
  [[nodiscard]] const std::filesystem::path& dir() const { return dir_; }

 private:
  std::string backend_, target_, schema_;
  std::filesystem::path dir_;
};

/// Skips (developer machine) or fails (CI) a PostgreSQL test without MAGCAL_TEST_PG.
#define MAGCAL_REQUIRE_BACKEND(backend)                                                         \
  do {                                                                                          \
    if ((backend) == "postgres" && ::magcal::test::postgresBase().empty()) {                    \
      if (::magcal::test::inCi())                                                               \
        FAIL() << "CI=true but MAGCAL_TEST_PG is not set: the PostgreSQL server did not start"; \
      GTEST_SKIP() << "MAGCAL_TEST_PG not set: PostgreSQL history tests skipped";               \
    }                                                                                           \
  } while (0)

/// A plausible validated calibration in uT.
inline io::CalibrationFile sampleCalibration(double hardX, double field = 48.5, bool pass = true) {
  io::CalibrationFile file;
  file.fit.calibration.hardIron = Eigen::Vector3d(hardX, -3.25, 40.0);
  file.fit.calibration.softIron << 1.02, 0.01, -0.02, 0.01, 0.98, 0.03, -0.02, 0.03, 1.005;
  file.fit.calibration.fieldStrength = field;
  file.fit.calibration.unit = "uT";
  file.outputUnit = "uT";
  file.fit.verdict.pass = pass;
  if (!pass) file.fit.verdict.reasons.push_back("coverage too low (test)");
  file.fit.sampleCount = 500;
  file.fit.residualRms = 0.21;
  file.fit.residualRmsPercent = 0.43;
  file.fit.predictedHeadingErrorDeg = 0.8;
  file.fit.coverage.fraction = 0.92;
  file.provenance.createdUtc = "2026-12-14T00:00:00Z";
  file.provenance.software = "test";
  file.provenance.inputFile = "sim.csv";
  file.provenance.inputSha256 = std::string(64, 'a');
  return file;
}

}  // namespace magcal::test
