#pragma once
// The certificate-grade calibration report from a ReportModel: one block list (report_document.h),
// printed to an A4 PDF or written as HTML. Text goes through Qt's translator (context
// magcal::report::ReportText), so the report comes out in the language installed.
#include <QCoreApplication>
#include <QString>

#include "ui/report/report_document.h"
#include "ui/report/report_model.h"

namespace magcal::report {

class ReportText {
  Q_DECLARE_TR_FUNCTIONS(magcal::report::ReportText)
};

[[nodiscard]] Document buildReportDocument(const ReportModel& model);
/// Temporary file + rename; throws std::runtime_error naming the path.
PdfLayout writeReportPdf(const ReportModel& model, const QString& path);
void writeReportHtml(const ReportModel& model, const QString& path);

/// Installs magcal_<language>.qm (from directory) for the report text; "en" needs none. Returns
/// false when the file is missing. The caller owns the application object.
/// Where the .qm files are: <program folder>/translations in a build tree, else the package's
/// <prefix>/share/magcal-workstation/translations beside <prefix>/bin.
[[nodiscard]] QString translationsDirectory();
bool installReportLanguage(const QString& language, const QString& directory);

}  // namespace magcal::report
