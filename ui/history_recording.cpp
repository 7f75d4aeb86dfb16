#include "ui/history_recording.h"

#include <QCoreApplication>
#include <QDir>
#include <QSettings>
#include <QStandardPaths>
#include <QSysInfo>
#include <regex>

#include "ui/session_file.h"
#include "ui/wizard/wizard_state.h"

namespace magcal::ui {

namespace {
const QString kDatabaseKey = QStringLiteral("history/database");
const QString kStationKey = QStringLiteral("history/station");
}  // namespace

QString historyDatabase() {
  const QString set = QSettings().value(kDatabaseKey).toString().trimmed();
  return set.isEmpty() ? defaultHistoryDatabase() : set;
}

QString defaultHistoryDatabase() {
  const QString dir = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation);
  QDir().mkpath(dir);
  return QDir(dir).filePath(QStringLiteral("history.sqlite"));
}

void setHistoryDatabase(const QString& target) {
  QSettings s;
  if (target.trimmed().isEmpty())
    s.remove(kDatabaseKey);
  else
    s.setValue(kDatabaseKey, target.trimmed());
}

QString historyStation() {
  const QString set = QSettings().value(kStationKey).toString().trimmed();
  return set.isEmpty() ? QSysInfo::machineHostName() : set;
}

void takeWrittenIdentity(const std::vector<std::string>& steps, history::DeviceIdentity& device) {
  static const std::regex info(R"(^device (.*) serial (.*) firmware (.*), protocol)");
  for (const auto& step : steps) {
    std::smatch m;
    if (std::regex_search(step, m, info)) {
      device.model = m[1];
      device.serial = m[2];
      device.firmware = m[3];
      return;
    }
  }
}

history::HistoryRecord wizardRecord(const WizardState& state, const SessionFile& session,
                                    const QString& report) {
  history::HistoryRecord r;
  r.kind = "wizard";
  r.recordedUtc = session.dateUtc;
  r.station = historyStation().toStdString();
  r.operatorName = session.operatorName;
  r.device.protocol = session.ahrs.protocol;
  if (state.writeResult) takeWrittenIdentity(state.writeResult->steps, r.device);
  if (session.calibration) {
    r.calibration = *session.calibration;
    r.validation = history::validationOf(session.calibration->fit);
  }
  if (state.choice && state.comparison) {
    // The chosen heading correction on the held-out test blocks, against the reference.
    r.validation.headingRmsDeg = state.choice->testRmsDeg;
    r.validation.headingMaxDeg = state.choice->testMaxDeg;
  }
  r.report = report.toStdString();
  if (state.writeResult) {
    const auto& w = *state.writeResult;
    r.writeBack = w.ok()
                      ? "verified"
                      : std::string("failed: ") + device::failureName(w.failure) + ": " + w.reason;
    for (const auto& step : w.steps)
      r.writeBackTrace += (r.writeBackTrace.empty() ? "" : "\n") + step;
  }
  return r;
}

QString recordWizardRun(const WizardState& state, const SessionFile& session,
                        const QString& report) {
  const QString db = historyDatabase();
  try {
    auto store = history::HistoryStore::open(db.toStdString(), true);
    const auto id = store.add(wizardRecord(state, session, report));
    return QCoreApplication::translate("magcal::ui::History",
                                       "Recorded in the calibration history as record %1 (%2).")
        .arg(id)
        .arg(QString::fromStdString(store.name()));
  } catch (const std::exception& e) {
    return QCoreApplication::translate("magcal::ui::History",
                                       "Not recorded in the calibration history: %1")
        .arg(QString::fromStdString(e.what()));
  }
}

}  // namespace magcal::ui
