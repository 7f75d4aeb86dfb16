// magcal report: the calibration certificate (PDF or HTML) of a calibration or session file,
// rendered by the same code as the workstation's wizard (ui/report/). Needs the Qt report library,
// which is built with the GUI; a CLI built without it says so.
#include <iostream>

#include "app/magcal/arguments.h"
#include "app/magcal/command_registry.h"

#ifdef MAGCAL_HAVE_REPORT
#include <QGuiApplication>

#include "ui/report/report_render.h"
#endif

namespace magcal::cli {
namespace {

enum class ReportFormat { Pdf, Html };

ReportFormat formatOf(const std::string& path) {
  auto endsWith = [&](const std::string& suffix) {
    return path.size() >= suffix.size() &&
           path.compare(path.size() - suffix.size(), suffix.size(), suffix) == 0;
  };
  if (endsWith(".pdf")) return ReportFormat::Pdf;
  if (endsWith(".html") || endsWith(".htm")) return ReportFormat::Html;
  throw UsageError("-o must name a .pdf or .html file, not '" + path + "'");
}

int runReport(const std::vector<std::string>& argv) {
  const Arguments args(argv, {"-o", "--output", "--lang", "--operator", "--station", "--site"}, {});
  args.requirePositional(1, "CAL_OR_SESSION.json");
  const std::string input = args.positional()[0];
  const std::string output = args.value("-o").value_or(args.value("--output").value_or(""));
  if (output.empty()) throw UsageError("option -o FILE is required");
  const ReportFormat format = formatOf(output);
  const std::string lang = args.value("--lang", "en");
  if (lang != "en" && lang != "zh_CN") throw UsageError("--lang must be en or zh_CN");
#ifdef MAGCAL_HAVE_REPORT
  report::ReportMeta meta;
  meta.operatorName = args.value("--operator", "");
  meta.station = args.value("--station", "");
  meta.site = args.value("--site", "");
  // Read and validate before starting Qt, so bad input fails fast with its own message.
  const report::ReportModel model = report::loadReportModel(input, meta);
  // Fonts and painting need a QGuiApplication; the offscreen platform needs no display.
  if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
  static int qtArgc = 1;
  static char qtName[] = "magcal";
  static char* qtArgv[] = {qtName, nullptr};
  QGuiApplication app(qtArgc, qtArgv);
  const QString translations = report::translationsDirectory();
  if (!report::installReportLanguage(QString::fromStdString(lang), translations)) {
    std::cerr << "magcal report: no translation magcal_" << lang << ".qm in "
              << translations.toStdString() << "\n";
    return kFailure;
  }
  const QString path = QString::fromStdString(output);
  if (format == ReportFormat::Pdf) {
    const auto layout = report::writeReportPdf(model, path);
    std::cerr << "magcal report: " << input << " -> " << output << " (PDF, " << layout.pages
              << " pages, " << layout.charts.size() << " charts)\n";
  } else {
    report::writeReportHtml(model, path);
    std::cerr << "magcal report: " << input << " -> " << output << " (HTML)\n";
  }
  return kOk;
#else
  (void)format;
  std::cerr << "magcal report: unavailable in this build (configure with -DMAGCAL_BUILD_GUI=ON "
               "for the Qt report library)\n";
  return kFailure;
#endif
}

}  // namespace

MAGCAL_REGISTER_COMMAND(Command{
    "report", "the calibration certificate (PDF or HTML) of a calibration or session file",
    "usage: magcal report CAL_OR_SESSION.json -o REPORT.pdf|REPORT.html [--lang en|zh_CN]\n"
    "                     [--operator NAME] [--station NAME] [--site NAME]\n\n"
    "The same report as the workstation's wizard: device and calibration identity (input\n"
    "SHA-256), verdict with its limits, |B| histogram and raw/calibrated projections when the\n"
    "input stores samples (session files do, calibration files do not), heading against the\n"
    "reference when one was used, parameters with 1 sigma, the physical error-model parameters,\n"
    "the method choice and the write-back trace. --operator, --station and --site override what\n"
    "the file says. Needs a build with the GUI (Qt); translations are read from\n"
    "<program folder>/translations.",
    runReport});

}  // namespace magcal::cli
