#include "ui/report/report_model.h"

#include <fstream>
#include <sstream>

#include "core/common/input_error.h"
#include "core/io/json_text.h"
#include "ui/session_file.h"

namespace magcal::report {

namespace {

std::string readWhole(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, "cannot open the file");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

// The device layer reports "PROTOCOL on PORT"; model, serial and firmware only when a protocol
// carries them (none of the current codecs does), so they stay empty rather than guessed.
void deviceInto(ReportIdentity& id, const ui::SessionDevice& d) {
  id.protocol = d.protocol;
  id.port = d.port;
}

ReportModel reportModelFromSession(const ui::SessionFile& s, const std::string& source) {
  ReportModel m;
  if (s.calibration) m = reportModelFromCalibration(*s.calibration, source);
  m.source = source;
  m.kind = "session";
  deviceInto(m.identity, s.ahrs);
  m.identity.operatorName = s.operatorName;
  m.identity.site = s.location;
  if (!s.dateUtc.empty()) m.identity.dateUtc = s.dateUtc;
  m.identity.software = s.software;
  m.raw = s.raw;
  m.collectionForced = s.collectionForced;
  m.chosenMethod = s.chosenMethod;
  m.validationKnown = true;
  m.validationPassed = s.validationPassed;
  m.validationOverridden = s.validationOverridden;
  const bool hadReference = !s.reference.protocol.empty() || !s.recording.refHeadingDeg.empty();
  m.trainingLoss = s.trainingLoss;
  m.trainingWarnings = s.trainingWarnings;
  m.trainingMissingReason =
      hadReference ? "the session records no training curve (saved before training, or by an "
                     "older workstation)"
                   : "without a reference IMU there is no true heading to train a network on";
  m.headingSkippedReason =
      hadReference ? "the session file stores the heading recording but not the held-out "
                     "comparison the wizard computed; the wizard's own report shows it"
                   : "no reference IMU was connected, so no heading comparison was made";
  return m;
}

}  // namespace

ReportModel reportModelFromCalibration(const io::CalibrationFile& file, const std::string& source) {
  ReportModel m;
  m.source = source;
  m.kind = "calibration";
  m.calibration = file;
  m.identity.dateUtc = file.provenance.createdUtc;
  m.identity.software = file.provenance.software;
  m.identity.inputFile = file.provenance.inputFile;
  m.identity.inputSha256 = file.provenance.inputSha256;
  m.trainingMissingReason = file.headingModel
                                ? "a calibration file holds the trained model but not its training "
                                  "curve; the wizard's report and the session's show it"
                                : "the calibration holds no heading-correction network";
  m.headingSkippedReason =
      "a calibration file holds the magnetometer fit only; heading is compared on a session with "
      "a reference IMU (wizard) or by magcal evaluate";
  return m;
}

void applyMeta(ReportModel& m, const ReportMeta& meta) {
  if (!meta.operatorName.empty()) m.identity.operatorName = meta.operatorName;
  if (!meta.station.empty()) m.identity.station = meta.station;
  if (!meta.site.empty()) m.identity.site = meta.site;
  if (!meta.dateUtc.empty()) m.identity.dateUtc = meta.dateUtc;
}

ReportModel loadReportModel(const std::string& path, const ReportMeta& meta) {
  const nlohmann::json j = io::parseJsonText(readWhole(path), path);
  const bool session = j.is_object() && j.contains("format") && j["format"] == ui::kSessionFormat;
  ReportModel m = session ? reportModelFromSession(ui::sessionFromJson(j, path), path)
                          : reportModelFromCalibration(io::calibrationFromJson(j, path), path);
  applyMeta(m, meta);
  return m;
}

bool overallPass(const ReportModel& m) {
  if (!m.calibration) return false;
  const bool fit = m.calibration->fit.verdict.pass || m.fitVerdictOverridden;
  const bool validation =
      !m.validationKnown || !m.heading || m.validationPassed || m.validationOverridden;
  const bool write = !m.writeBack.attempted || m.writeBack.ok;
  return fit && validation && write;
}

}  // namespace magcal::report
