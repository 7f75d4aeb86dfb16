#include "core/history/history_store.h"

#include <sstream>

#include "core/common/input_error.h"
#include "core/history/migrations.h"

namespace magcal::history {
namespace {

// Every column, in the order recordOf() reads them.
constexpr const char* kColumns =
    "id, recorded_utc, kind, station, operator_name, device_model, device_serial, "
    "device_firmware, device_protocol, calibration_json, residual_rms, residual_rms_percent, "
    "coverage_fraction, predicted_heading_error_deg, heading_rms_deg, heading_max_deg, verdict, "
    "verdict_reasons, report, write_back, write_back_trace, rollback_of";

std::string joinLines(const std::vector<std::string>& lines) {
  std::string out;
  for (const auto& l : lines) out += (out.empty() ? "" : "\n") + l;
  return out;
}

std::vector<std::string> splitLines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

SqlValue optional(const std::optional<double>& v) {
  return v ? SqlValue(*v) : SqlValue(std::monostate{});
}

}  // namespace

ValidationFigures validationOf(const FitResult& fit) {
  ValidationFigures v;
  v.residualRms = fit.residualRms;
  v.residualRmsPercent = fit.residualRmsPercent;
  v.coverageFraction = fit.coverage.fraction;
  v.predictedHeadingErrorDeg = fit.predictedHeadingErrorDeg;
  v.pass = fit.verdict.pass;
  v.reasons = fit.verdict.reasons;
  return v;
}

HistoryStore HistoryStore::open(const std::string& target, bool createIfMissing, int lockWaitMs) {
  return HistoryStore(openSqlConnection(target, createIfMissing, lockWaitMs));
}

HistoryStore::HistoryStore(std::unique_ptr<SqlConnection> connection)
    : connection_(std::move(connection)) {
  applyMigrations(*connection_, historyMigrations());
}

std::int64_t HistoryStore::add(HistoryRecord r) {
  if (r.recordedUtc.empty()) r.recordedUtc = io::utcNowIso8601();
  const Calibration& cal = r.calibration.fit.calibration;
  const ValidationFigures& v = r.validation;
  const std::vector<SqlValue> params = {
      r.recordedUtc,
      r.kind,
      r.station,
      r.operatorName,
      r.device.model,
      r.device.serial,
      r.device.firmware,
      r.device.protocol,
      io::toJson(r.calibration).dump(),
      r.calibration.outputUnit,
      cal.hardIron.x(),
      cal.hardIron.y(),
      cal.hardIron.z(),
      cal.fieldStrength,
      v.residualRms,
      v.residualRmsPercent,
      v.coverageFraction,
      v.predictedHeadingErrorDeg,
      optional(v.headingRmsDeg),
      optional(v.headingMaxDeg),
      std::string(v.pass ? "pass" : "fail"),
      joinLines(v.reasons),
      r.report,
      r.writeBack,
      r.writeBackTrace,
      r.rollbackOf ? SqlValue(*r.rollbackOf) : SqlValue(std::monostate{})};
  Transaction transaction(*connection_);
  const auto rows = connection_->query(
      "INSERT INTO calibration_session (recorded_utc, kind, station, operator_name, device_model,"
      " device_serial, device_firmware, device_protocol, calibration_json, unit, hard_iron_x,"
      " hard_iron_y, hard_iron_z, field_strength, residual_rms, residual_rms_percent,"
      " coverage_fraction, predicted_heading_error_deg, heading_rms_deg, heading_max_deg,"
      " verdict, verdict_reasons, report, write_back, write_back_trace, rollback_of)"
      " VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)"
      " RETURNING id",
      params);
  transaction.commit();
  if (rows.empty()) throw SqlError(SqlFailure::Other, name(), "insert returned no id");
  return rows[0].integer(0);
}

std::optional<HistoryRecord> HistoryStore::find(std::int64_t id) {
  const auto rows = connection_->query(
      std::string("SELECT ") + kColumns + " FROM calibration_session WHERE id = ?", {id});
  if (rows.empty()) return std::nullopt;
  return recordOf(rows[0]);
}

std::vector<HistoryRecord> HistoryStore::list(const std::string& serial, std::size_t limit) {
  std::string sql = std::string("SELECT ") + kColumns + " FROM calibration_session";
  std::vector<SqlValue> params;
  if (!serial.empty()) {
    sql += " WHERE device_serial = ?";
    params.emplace_back(serial);
  }
  // Newest `limit` first, then reversed: the caller always gets oldest first.
  sql += " ORDER BY recorded_utc DESC, id DESC";
  if (limit > 0) {
    sql += " LIMIT ?";
    params.emplace_back(static_cast<std::int64_t>(limit));
  }
  std::vector<HistoryRecord> records;
  for (const auto& row : connection_->query(sql, params)) records.push_back(recordOf(row));
  return {records.rbegin(), records.rend()};
}

std::int64_t HistoryStore::count() {
  const auto rows = connection_->query("SELECT COUNT(*) FROM calibration_session");
  return rows.empty() ? 0 : rows[0].integer(0);
}

int HistoryStore::schemaVersion() { return history::schemaVersion(*connection_); }

HistoryRecord HistoryStore::recordOf(const SqlRow& row) {
  try {
    return parseRecord(row);
  } catch (const std::invalid_argument& e) {  // text where a number belongs: edited by hand?
    throw SqlError(SqlFailure::Corrupt, name(),
                   "record " + row.text(0) + ": a numeric column holds text (" + e.what() + ")");
  } catch (const std::out_of_range& e) {
    throw SqlError(SqlFailure::Corrupt, name(),
                   "record " + row.text(0) + ": a number out of range (" + e.what() + ")");
  }
}

HistoryRecord HistoryStore::parseRecord(const SqlRow& row) {
  HistoryRecord r;
  r.id = row.integer(0);
  r.recordedUtc = row.text(1);
  r.kind = row.text(2);
  r.station = row.text(3);
  r.operatorName = row.text(4);
  r.device = {row.text(5), row.text(6), row.text(7), row.text(8)};
  const std::string source = "record " + std::to_string(r.id);
  try {
    r.calibration = io::calibrationFromJson(nlohmann::json::parse(row.text(9)), source);
  } catch (const std::exception& e) {
    throw SqlError(SqlFailure::Corrupt, name(),
                   source + ": stored calibration is unreadable: " + e.what());
  }
  ValidationFigures& v = r.validation;
  v.residualRms = row.real(10);
  v.residualRmsPercent = row.real(11);
  v.coverageFraction = row.real(12);
  v.predictedHeadingErrorDeg = row.real(13);
  v.headingRmsDeg = row.optionalReal(14);
  v.headingMaxDeg = row.optionalReal(15);
  v.pass = row.text(16) == "pass";
  v.reasons = splitLines(row.text(17));
  r.report = row.text(18);
  r.writeBack = row.text(19);
  r.writeBackTrace = row.text(20);
  if (!row.isNull(21)) r.rollbackOf = row.integer(21);
  return r;
}

std::optional<double> ParameterChange::delta() const {
  if (!before || !after) return std::nullopt;
  return *after - *before;
}

std::vector<ParameterChange> diffRecords(const HistoryRecord& a, const HistoryRecord& b) {
  const Calibration& ca = a.calibration.fit.calibration;
  const Calibration& cb = b.calibration.fit.calibration;
  std::vector<ParameterChange> changes;
  const char* axes = "xyz";
  for (int i = 0; i < 3; ++i)
    changes.push_back({std::string("hard_iron_") + axes[i], ca.hardIron[i], cb.hardIron[i]});
  for (int i = 0; i < 3; ++i)
    for (int j = i; j < 3; ++j)
      changes.push_back(
          {std::string("soft_iron_") + axes[i] + axes[j], ca.softIron(i, j), cb.softIron(i, j)});
  changes.push_back({"field_strength", ca.fieldStrength, cb.fieldStrength});
  changes.push_back({"residual_rms", a.validation.residualRms, b.validation.residualRms});
  changes.push_back(
      {"coverage_fraction", a.validation.coverageFraction, b.validation.coverageFraction});
  changes.push_back({"predicted_heading_error_deg", a.validation.predictedHeadingErrorDeg,
                     b.validation.predictedHeadingErrorDeg});
  changes.push_back({"heading_rms_deg", a.validation.headingRmsDeg, b.validation.headingRmsDeg});
  changes.push_back({"heading_max_deg", a.validation.headingMaxDeg, b.validation.headingMaxDeg});
  return changes;
}

std::vector<DriftPoint> driftOf(const std::vector<HistoryRecord>& records) {
  std::vector<DriftPoint> points;
  for (const auto& r : records) {
    DriftPoint p;
    p.id = r.id;
    p.recordedUtc = r.recordedUtc;
    p.kind = r.kind;
    p.hardIron = r.calibration.fit.calibration.hardIron;
    p.hardIronNorm = p.hardIron.norm();
    p.fieldStrength = r.calibration.fit.calibration.fieldStrength;
    p.predictedHeadingErrorDeg = r.validation.predictedHeadingErrorDeg;
    p.headingRmsDeg = r.validation.headingRmsDeg;
    p.headingMaxDeg = r.validation.headingMaxDeg;
    p.pass = r.validation.pass;
    points.push_back(p);
  }
  return points;
}

}  // namespace magcal::history
