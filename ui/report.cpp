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

const char* pathName(WizardPath path) {
  switch (path) {
    case WizardPath::WithReference:
      return "with_reference";
    case WizardPath::MagnetometerOnly:
      return "magnetometer_only";
    case WizardPath::VerifyOnly:
      return "verify_only";
  }
  return "?";
}

QString pathDescription(WizardPath path) {
  switch (path) {
    case WizardPath::WithReference:
      return QStringLiteral("calibration with a reference IMU (heading trained and validated)");
    case WizardPath::MagnetometerOnly:
      return QStringLiteral(
          "magnetometer only: the heading pages were skipped because no reference IMU was "
          "connected, so no heading correction was trained or checked against a true heading; "
          "heading accuracy is predicted from the magnetometer fit");
    case WizardPath::VerifyOnly:
      return QStringLiteral(
          "verify only: the calibration the device holds was checked; nothing was written");
  }
  return {};
}

std::string fixed(double v, int decimals) {
  return QString::number(v, 'f', decimals).toStdString();
}

report::PathSection magValidationSection(const MagnetometerValidation& v) {
  report::PathSection sec;
  sec.title = "Validation on held-out samples";
  sec.paragraphs.push_back(std::string(v.pass ? "PASS" : "FAIL") + ": the fit repeated on " +
                           std::to_string(v.trainCount) + " samples, judged on " +
                           std::to_string(v.heldOutCount) + " it never saw.");
  sec.table = {
      {"", "before (raw)", "after"},
      {"|B| spread, held-out (std / mean)", fixed(v.spreadBeforePercent, 2) + " %",
       fixed(v.spreadAfterPercent, 2) + " %"},
      {"residual about the sphere, held-out RMS", "-",
       fixed(v.heldOutResidualRms, 3) + " uT (" + fixed(v.heldOutResidualPercent, 2) +
           " %; training " + fixed(v.trainResidualRms, 3) + " uT)"},
      {"heading error, level, RMS (predicted)", fixed(v.headingBeforeDeg, 2) + " deg",
       fixed(v.headingAfterDeg, 2) + " deg (1 sigma, fit covariance) +- " +
           fixed(v.headingAfterUncertaintyDeg, 2) + " deg (training vs all-samples fit)"},
      {"heading noise of one reading", "-",
       fixed(v.readingHeadingDeg, 2) + " +- " + fixed(v.readingHeadingSigmaDeg, 2) + " deg"},
      {"coverage (all samples)", "-",
       fixed(v.coverage.fraction * 100, 0) + " % of regions, gaps " +
           fixed(v.coverage.gapsPercent, 1) + " %"}};
  for (const auto& f : v.failures) sec.paragraphs.push_back("fail: " + f);
  return sec;
}

report::PathSection verificationSection(const StoredCalibrationCheck& c) {
  report::PathSection sec;
  sec.title = "Verification of the stored calibration";
  sec.paragraphs.push_back(
      "Verdict: " + QString::fromLatin1(verdictName(c.verdict)).toUpper().toStdString() +
      ". Nothing was written to the device.");
  for (const auto& r : c.reasons) sec.paragraphs.push_back(r);
  auto vec = [](const Eigen::Vector3d& v) {
    return "(" + fixed(v.x(), 3) + ", " + fixed(v.y(), 3) + ", " + fixed(v.z(), 3) + ")";
  };
  const Calibration& f = c.fresh.calibration;
  sec.table = {
      {"", "stored on the device", "fresh fit"},
      {"hard iron b (uT)", c.stored ? vec(c.stored->hardIron) : "none (factory state)",
       vec(f.hardIron)},
      {"|B| R (uT)", c.stored ? fixed(c.stored->fieldStrength, 3) : "", fixed(f.fieldStrength, 3)},
      {"residual on the new samples, RMS",
       c.stored
           ? fixed(c.storedResidualRms, 3) + " uT (" + fixed(c.storedResidualPercent, 2) + " %)"
           : "",
       fixed(c.fresh.residualRms, 3) + " uT (" + fixed(c.fresh.residualRmsPercent, 2) + " %)"},
      {"heading difference stored vs fresh, level RMS",
       c.stored ? fixed(c.headingDifferenceDeg, 2) + " deg" : "",
       "predicted error " + fixed(c.fresh.predictedHeadingErrorDeg, 2) + " deg (1 sigma)"}};
  return sec;
}

// Why the report has no training curve (English: the renderer translates the known reasons).
std::string trainingMissingReason(const WizardState& s) {
  switch (s.path) {
    case WizardPath::MagnetometerOnly:
      return "without a reference IMU there is no true heading to train a network on";
    case WizardPath::VerifyOnly:
      return "verify only checks the stored calibration and trains nothing";
    case WizardPath::WithReference:
      break;
  }
  return s.models ? "the training reported no epochs"
                  : "the wizard did not reach the training step";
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
  m.pathDescription = pathDescription(s.path).toStdString();
  if (s.path == WizardPath::MagnetometerOnly) {
    m.headingSkippedReason =
        "the heading pages were skipped because no reference IMU was connected";
    if (s.magValidation) m.pathSections.push_back(magValidationSection(*s.magValidation));
  }
  if (s.path == WizardPath::VerifyOnly) {
    m.headingSkippedReason = "verify only: the stored calibration was checked, no heading recorded";
    m.verificationVerdict = s.verification ? verdictName(s.verification->verdict) : "none";
    if (s.verification)
      m.pathSections.push_back(verificationSection(*s.verification));
    else
      m.pathSections.push_back({"Verification of the stored calibration",
                                {"Verdict: NONE: " + s.verificationError.toStdString()},
                                {}});
  }
  for (const auto& p : s.trainingLoss)
    m.trainingLoss.push_back({p.epoch, p.trainMse, p.validationMse});
  m.trainingWarnings = s.trainingWarnings;
  m.trainingMissingReason = trainingMissingReason(s);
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
  j["path"] = pathName(s.path);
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
  if (s.path == WizardPath::MagnetometerOnly) {
    j["heading_pages_skipped"] = "no reference IMU connected";
    if (const auto& v = s.magValidation)
      j["magnetometer_validation"] = {
          {"pass", v->pass},
          {"failures", v->failures},
          {"train_samples", v->trainCount},
          {"held_out_samples", v->heldOutCount},
          {"train_residual_rms_ut", v->trainResidualRms},
          {"held_out_residual_rms_ut", v->heldOutResidualRms},
          {"held_out_residual_percent", v->heldOutResidualPercent},
          {"spread_before_percent", v->spreadBeforePercent},
          {"spread_after_percent", v->spreadAfterPercent},
          {"heading_before_deg", v->headingBeforeDeg},
          {"heading_after_deg", v->headingAfterDeg},
          {"heading_after_uncertainty_deg", v->headingAfterUncertaintyDeg},
          {"reading_heading_deg", v->readingHeadingDeg},
          {"reading_heading_sigma_deg", v->readingHeadingSigmaDeg},
          {"coverage_percent", 100 * v->coverage.fraction},
          {"gaps_percent", v->coverage.gapsPercent}};
  }
  if (s.path == WizardPath::VerifyOnly) {
    nlohmann::json v;
    if (const auto& c = s.verification) {
      v = {{"verdict", verdictName(c->verdict)},
           {"reasons", c->reasons},
           {"holds_calibration", c->stored.has_value()},
           {"stored_residual_rms_ut", c->storedResidualRms},
           {"stored_residual_percent", c->storedResidualPercent},
           {"heading_difference_deg", c->headingDifferenceDeg},
           {"hard_iron_change_ut", c->hardIronChangeUt},
           {"fresh_fit_pass", c->fresh.verdict.pass},
           {"fresh_predicted_heading_error_deg", c->fresh.predictedHeadingErrorDeg}};
      if (c->stored)
        v["stored_hard_iron_ut"] = {c->stored->hardIron.x(), c->stored->hardIron.y(),
                                    c->stored->hardIron.z()};
    } else {
      v = {{"verdict", "none"}, {"error", s.verificationError.toStdString()}};
    }
    v["written"] = false;
    j["verification"] = v;
  }
  if (s.writeResult)
    j["write"] = {{"ok", s.writeResult->ok()},
                  {"failure", device::failureName(s.writeResult->failure)},
                  {"reason", s.writeResult->reason},
                  {"steps", s.writeResult->steps},
                  {"generation", s.writeResult->generation}};
  return j;
}

std::string reportHtmlText(const WizardState& s, const ReportMeta& meta) {
  return report::toHtml(report::buildReportDocument(reportModelFromWizard(s, meta))).toStdString();
}

std::string reportPdfBytes(const WizardState& s, const ReportMeta& meta) {
  const QByteArray pdf =
      report::renderPdf(report::buildReportDocument(reportModelFromWizard(s, meta)));
  return std::string(pdf.constData(), static_cast<std::size_t>(pdf.size()));
}

std::string reportJsonText(const WizardState& s, const ReportMeta& meta) {
  return reportJson(s, meta).dump(2);
}

void writeReportHtml(const QString& path, const WizardState& s, const ReportMeta& meta) {
  report::writeReportHtml(reportModelFromWizard(s, meta), path);
}

void writeReportPdf(const QString& path, const WizardState& s, const ReportMeta& meta) {
  report::writeReportPdf(reportModelFromWizard(s, meta), path);
}

void writeReportJson(const QString& path, const WizardState& s, const ReportMeta& meta) {
  io::writeFileAtomically(path.toStdString(), reportJsonText(s, meta));
}

}  // namespace magcal::ui
