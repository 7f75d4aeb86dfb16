#pragma once
// The workstation's side of the calibration history (core/history, docs/history.md): which
// database it records into (a preference), and the record a finished wizard run makes.
#include <QString>
#include <string>
#include <vector>

#include "core/history/history_store.h"

namespace magcal::io {
struct SessionFile;
}

namespace magcal::ui {

using io::SessionFile;
struct WizardState;

/// The history database: the "history/database" preference (a SQLite file path or a PostgreSQL
/// connection string), else history.sqlite in the application's data folder.
QString historyDatabase();
QString defaultHistoryDatabase();                ///< AppDataLocation/history.sqlite
void setHistoryDatabase(const QString& target);  ///< empty: back to the default
/// The station name in records: the "history/station" preference, else the host name.
QString historyStation();

/// Model, serial and firmware the mahrs write-back reports in its steps ("device M serial S
/// firmware F, protocol ..."); fields stay as they are when no step says so.
void takeWrittenIdentity(const std::vector<std::string>& steps, history::DeviceIdentity& device);

/// The record of a wizard run: device, the session's calibration, validation figures (heading
/// figures when a reference was used), write-back outcome and trace, operator, station, report.
history::HistoryRecord wizardRecord(const WizardState& state, const SessionFile& session,
                                    const QString& report);

/// Adds wizardRecord() to historyDatabase(); returns the line to show: the record id and the
/// database, or why it could not be recorded (the saved files are not affected).
QString recordWizardRun(const WizardState& state, const SessionFile& session,
                        const QString& report);

}  // namespace magcal::ui
