#include "ui/report.h"

#include <QSysInfo>

#include "core/io/atomic_write.h"
#include "device/writeback/write_result.h"
#include "ui/report/report_render.h"
#include "ui/session_file.h"

namespace magcal::ui {

namespace {

report::HeadingSection headingSection(const evaluation::HeadingComparison& c) {
  report::HeadingSection h;
  h.samples = c.samples;
  h.timeOffsetS = c.timeOffsetS;
  for (const auto& m : c.methods) {
    report::HeadingMethodFigures f;
    f.name = m.name;
    f.rmsDeg = m.metrics.blocks.rmsDeg;
    f.maxAbsDeg = m.metrics.blocks.maxAbsDeg;
    f.p95Deg = m.metrics.blocks.p95Deg;
    f.meanDeg = m.metrics.blocks.meanDeg;
    f.blocks = m.metrics.blocks.count;
    f.table = m.metrics.table;
    for (const auto& b : m.metrics.bins)
      if (b.count > 0) f.errorByHeading.push_back({b.centerDeg, b.meanDeg});
    h.methods.push_back(std::move(f));
  }
  return h;
}

// The mahrs write-back asks the device who it is and records the answer as its first step
// ("device MODEL serial S firmware F, protocol P", device/writeback/calibration_writer.cpp):
// the only place the wizard learns model, serial and firmware.
void identityFromWriteSteps(const std::vector<std::string>& steps, report::ReportIdentity& id) {
  if (steps.empty() || steps.front().rfind("device ", 0) != 0) return;
  const std::string& t = steps.front();
  const auto serial = t.find(" serial "), firmware = t.find(" firmware "),
             protocol = t.rfind(", protocol ");
  if (serial == std::string::npos || firmware == std::string::npos ||
      protocol == std::string::npos || !(serial < firmware && firmware < protocol))
    return;
  id.deviceModel = t.substr(7, serial - 7);
  id.serial = t.substr(serial + 8, firmware - serial - 8);
  id.firmware = t.substr(firmware + 10, protocol - firmware - 10);
  id.protocol += " (protocol version " + t.substr(protocol + 11) + ")";
}

}  // namespace

report::ReportModel reportModelFromWizard(const WizardState& s, const ReportMeta& meta) {
  const SessionFile session = sessionFromWizard(s);
  report::ReportModel m;
  if (session.calibration)
    m = report::reportModelFromCalibration(*session.calibration, std::string());
  m.kind = "wizard";
  m.identity.protocol = session.ahrs.protocol;
  m.identity.port = session.ahrs.port;
  m.identity.station = QSysInfo::machineHostName().toStdString();
  m.identity.software = session.software;
  m.raw = s.raw;
  m.collectionForced = s.collectionForced;
  m.fitVerdictOverridden = s.fitVerdictOverridden;
  if (s.comparison) m.heading = headingSection(*s.comparison);
  m.headingSkippedReason = s.comparison ? std::string() : "no reference heading was recorded";
  m.chosenMethod = s.chosenMethod.toStdString();
  if (s.choice) {
    m.choiceWhy = s.choice->why;
    m.choiceFailures = s.choice->failures;
  }
  m.validationKnown = true;
  m.validationPassed = s.validationPassed;
  m.validationOverridden = s.validationOverridden;
  m.validateRmsLimitDeg = s.settings.validateRmsLimitDeg;
  m.validateMaxLimitDeg = s.settings.validateMaxLimitDeg;
  m.writeBackKnown = true;
  if (s.writeResult) {
    m.writeBack.attempted = true;
    m.writeBack.ok = s.writeResult->ok();
    m.writeBack.reason = s.writeResult->reason;
    m.writeBack.steps = s.writeResult->steps;
    identityFromWriteSteps(m.writeBack.steps, m.identity);
  }
  m.writeBack.previousCalibrationFile = s.previousCalibrationFile.toStdString();
  report::applyMeta(m, {meta.operatorName.toStdString(), std::string(), meta.location.toStdString(),
                        meta.dateUtc.toStdString()});
  return m;
}

nlohmann::json reportJson(const WizardState& s, const ReportMeta& meta) {
  nlohmann::json j;
  j["device"] = s.deviceIdentity.toStdString();
  j["operator"] = meta.operatorName.toStdString();
  j["date_utc"] = meta.dateUtc.toStdString();
  j["location"] = meta.location.toStdString();
  j["expected_field"] = {{"total_ut", s.expected.totalUt},
                         {"dip_deg", s.expected.dipDeg},
                         {"declination_deg", s.expected.declinationDeg}};
  if (s.fit) {
    const auto& c = s.fit->calibration;
    j["fit"] = {{"model", toString(s.fit->model)},
                {"pass", s.fit->verdict.pass},
                {"overridden", s.fitVerdictOverridden},
                {"reasons", s.fit->verdict.reasons},
                {"residual_rms_ut", s.fit->residualRms},
                {"hard_iron_ut", {c.hardIron.x(), c.hardIron.y(), c.hardIron.z()}},
                {"soft_iron",
                 {{c.softIron(0, 0), c.softIron(0, 1), c.softIron(0, 2)},
                  {c.softIron(1, 0), c.softIron(1, 1), c.softIron(1, 2)},
                  {c.softIron(2, 0), c.softIron(2, 1), c.softIron(2, 2)}}},
                {"field_strength_ut", c.fieldStrength}};
  }
  if (s.comparison) j["heading"] = evaluation::toJson(*s.comparison);
  j["validation"] = {{"pass", s.validationPassed},
                     {"overridden", s.validationOverridden},
                     {"method", s.chosenMethod.toStdString()}};
  if (s.choice) {
    j["validation"]["why"] = s.choice->why;
    j["validation"]["failures"] = s.choice->failures;
    if (s.selection) j["validation"]["selection"] = evaluation::toJson(*s.selection);
  }
  if (s.writeResult)
    j["write"] = {{"ok", s.writeResult->ok()},
                  {"failure", device::failureName(s.writeResult->failure)},
                  {"reason", s.writeResult->reason},
                  {"steps", s.writeResult->steps},
                  {"generation", s.writeResult->generation}};
  return j;
}

void writeReportHtml(const QString& path, const WizardState& s, const ReportMeta& meta) {
  report::writeReportHtml(reportModelFromWizard(s, meta), path);
}

void writeReportPdf(const QString& path, const WizardState& s, const ReportMeta& meta) {
  report::writeReportPdf(reportModelFromWizard(s, meta), path);
}

void writeReportJson(const QString& path, const WizardState& s, const ReportMeta& meta) {
  io::writeFileAtomically(path.toStdString(), reportJson(s, meta).dump(2));
}

}  // namespace magcal::ui
