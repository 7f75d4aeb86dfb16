#include "core/history/history_json.h"

namespace magcal::history {
namespace {

nlohmann::json optional(const std::optional<double>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

nlohmann::json vector3(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

}  // namespace

nlohmann::json toJson(const HistoryRecord& r, bool withCalibration) {
  const Calibration& cal = r.calibration.fit.calibration;
  const ValidationFigures& v = r.validation;
  nlohmann::json j = {
      {"id", r.id},
      {"recorded_utc", r.recordedUtc},
      {"kind", r.kind},
      {"station", r.station},
      {"operator", r.operatorName},
      {"device",
       {{"model", r.device.model},
        {"serial", r.device.serial},
        {"firmware", r.device.firmware},
        {"protocol", r.device.protocol}}},
      {"hard_iron", vector3(cal.hardIron)},
      {"field_strength", cal.fieldStrength},
      {"unit", r.calibration.outputUnit},
      {"validation",
       {{"residual_rms", v.residualRms},
        {"residual_rms_percent", v.residualRmsPercent},
        {"coverage_fraction", v.coverageFraction},
        {"predicted_heading_error_deg", v.predictedHeadingErrorDeg},
        {"heading_rms_deg", optional(v.headingRmsDeg)},
        {"heading_max_deg", optional(v.headingMaxDeg)},
        {"verdict", v.pass ? "pass" : "fail"},
        {"reasons", v.reasons}}},
      {"write_back", r.writeBack},
      {"rollback_of", r.rollbackOf ? nlohmann::json(*r.rollbackOf) : nlohmann::json(nullptr)},
  };
  if (withCalibration) {
    j["calibration"] = io::toJson(r.calibration);
    j["report"] = r.report;
    j["write_back_trace"] = r.writeBackTrace;
  }
  return j;
}

nlohmann::json toJson(const std::vector<ParameterChange>& changes) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& c : changes) {
    const auto d = c.delta();
    out.push_back({{"name", c.name},
                   {"before", optional(c.before)},
                   {"after", optional(c.after)},
                   {"delta", optional(d)}});
  }
  return out;
}

nlohmann::json toJson(const std::vector<DriftPoint>& drift) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& p : drift)
    out.push_back({{"id", p.id},
                   {"recorded_utc", p.recordedUtc},
                   {"kind", p.kind},
                   {"hard_iron", vector3(p.hardIron)},
                   {"hard_iron_norm", p.hardIronNorm},
                   {"field_strength", p.fieldStrength},
                   {"predicted_heading_error_deg", p.predictedHeadingErrorDeg},
                   {"heading_rms_deg", optional(p.headingRmsDeg)},
                   {"heading_max_deg", optional(p.headingMaxDeg)},
                   {"verdict", p.pass ? "pass" : "fail"}});
  return out;
}

}  // namespace magcal::history
