#pragma once
// The calibration report: device identity, operator, date, location and expected field, the fit
// (model, parameters, uncertainty, verdict), the held-out heading comparison in Table 1 layout,
// the write-back steps and pass/fail, with the plots. HTML and PDF come from the same HTML text
// (PDF through QTextDocument and QPrinter); JSON carries the same facts for machines.
#include <QString>
#include <nlohmann/json.hpp>

#include "ui/wizard/wizard_state.h"

namespace magcal::ui {

struct ReportMeta {
  QString operatorName;
  QString location;
  QString dateUtc;  ///< ISO 8601
};

/// imageSource(name) gives the <img src> of "cloud", "loss" or "error" (data URI or resource).
QString reportHtml(const WizardState& state, const ReportMeta& meta,
                   const std::function<QString(const QString&)>& imageSource);
nlohmann::json reportJson(const WizardState& state, const ReportMeta& meta);
/// Each writes to a temporary file and renames; throws std::runtime_error naming the path.
void writeReportHtml(const QString& path, const WizardState& state, const ReportMeta& meta);
void writeReportPdf(const QString& path, const WizardState& state, const ReportMeta& meta);
void writeReportJson(const QString& path, const WizardState& state, const ReportMeta& meta);

}  // namespace magcal::ui
