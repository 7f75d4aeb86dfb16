#pragma once
// The wizard's calibration report: the wizard's state as a report model (ui/report/), printed by
// the same renderer as `magcal report` (PDF and HTML), plus the JSON with the same facts for
// machines.
#include <QString>
#include <nlohmann/json.hpp>
#include <string>

#include "ui/report/report_model.h"
#include "ui/wizard/wizard_state.h"

namespace magcal::ui {

struct ReportMeta {
  QString operatorName;
  QString location;
  QString dateUtc;  ///< ISO 8601
};

/// Everything the wizard knows, as the report states it (station: this computer's host name).
[[nodiscard]] report::ReportModel reportModelFromWizard(const WizardState& state,
                                                        const ReportMeta& meta);
nlohmann::json reportJson(const WizardState& state, const ReportMeta& meta);
/// Each writes to a temporary file and renames; throws std::runtime_error naming the path.
void writeReportHtml(const QString& path, const WizardState& state, const ReportMeta& meta);
void writeReportPdf(const QString& path, const WizardState& state, const ReportMeta& meta);
void writeReportJson(const QString& path, const WizardState& state, const ReportMeta& meta);
/// The same three reports' bytes, for a caller that writes them with other files as one set.
[[nodiscard]] std::string reportHtmlText(const WizardState& state, const ReportMeta& meta);
[[nodiscard]] std::string reportPdfBytes(const WizardState& state, const ReportMeta& meta);
[[nodiscard]] std::string reportJsonText(const WizardState& state, const ReportMeta& meta);

}  // namespace magcal::ui
