#pragma once
// The calibration history: one record per calibration session (fit, wizard run, verification,
// rollback) with the device it was for, the calibration itself, its validation figures, the
// report, the write-back result, operator, station and time. The same code serves a SQLite file
// (default, no set-up) and a PostgreSQL database several stations share (docs/history.md).
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/history/sql_connection.h"
#include "core/io/calibration_file.h"

namespace magcal::history {

struct DeviceIdentity {
  std::string model, serial, firmware, protocol;  ///< empty when not known (a file-only fit)
};

struct ValidationFigures {
  double residualRms = 0.0;         ///< | |W(m-b)| - R | RMS, output unit
  double residualRmsPercent = 0.0;  ///< of R
  double coverageFraction = 0.0;    ///< of the 100 equal-area regions
  double predictedHeadingErrorDeg = 0.0;
  std::optional<double> headingRmsDeg, headingMaxDeg;  ///< against a reference, when one was used
  bool pass = false;
  std::vector<std::string> reasons;  ///< why it failed
};

/// Figures of a fit, as validated by its verdict (no reference heading figures).
ValidationFigures validationOf(const FitResult& fit);

struct HistoryRecord {
  std::int64_t id = 0;       ///< assigned by the database
  std::string recordedUtc;   ///< ISO 8601; filled with the current time when empty
  std::string kind = "fit";  ///< fit | wizard | verify | rollback
  std::string station, operatorName;
  DeviceIdentity device;
  io::CalibrationFile calibration;
  ValidationFigures validation;
  std::string report;                       ///< a report's path, or its text
  std::string writeBack = "not attempted";  ///< "verified" or "failed: <reason>"
  std::string writeBackTrace;               ///< write-back steps, one per line
  std::optional<std::int64_t> rollbackOf;   ///< the record whose calibration was restored
};

class HistoryStore {
 public:
  /// Opens (see openSqlConnection) and migrates. SqlError naming the database on failure.
  static HistoryStore open(const std::string& target, bool createIfMissing = true,
                           int lockWaitMs = kDefaultLockWaitMs);
  explicit HistoryStore(std::unique_ptr<SqlConnection> connection);

  /// Adds a record in one transaction; returns its id.
  std::int64_t add(HistoryRecord record);
  [[nodiscard]] std::optional<HistoryRecord> find(std::int64_t id);
  /// Oldest first; `serial` empty = every device; `limit` 0 = all (then the newest `limit`).
  [[nodiscard]] std::vector<HistoryRecord> list(const std::string& serial = "",
                                                std::size_t limit = 0);
  [[nodiscard]] std::int64_t count();
  [[nodiscard]] int schemaVersion();
  [[nodiscard]] SqlConnection& connection() { return *connection_; }
  [[nodiscard]] const std::string& name() const { return connection_->name(); }

 private:
  HistoryRecord recordOf(const SqlRow& row);
  HistoryRecord parseRecord(const SqlRow& row);
  std::unique_ptr<SqlConnection> connection_;
};

/// One figure that changed between two records.
struct ParameterChange {
  std::string name;  ///< "hard_iron_x", "soft_iron_xy", "field_strength", "predicted_heading_deg"
  std::optional<double> before, after;
  [[nodiscard]] std::optional<double> delta() const;
};

/// Hard iron, soft iron W (upper triangle), |B|, residual, coverage and heading figures of two
/// records, every one listed (delta 0 included) so a reader sees what stayed the same.
std::vector<ParameterChange> diffRecords(const HistoryRecord& before, const HistoryRecord& after);

/// One point of a device's drift over time.
struct DriftPoint {
  std::int64_t id = 0;
  std::string recordedUtc, kind;
  Eigen::Vector3d hardIron = Eigen::Vector3d::Zero();
  double hardIronNorm = 0.0, fieldStrength = 0.0, predictedHeadingErrorDeg = 0.0;
  std::optional<double> headingRmsDeg, headingMaxDeg;
  bool pass = false;
};

/// Drift points of `records` (as list() returns them, oldest first).
std::vector<DriftPoint> driftOf(const std::vector<HistoryRecord>& records);

}  // namespace magcal::history
