#include "ui/report.h"

#include <QBuffer>
#include <QFile>
#include <QPrinter>
#include <QTextDocument>
#include <QUrl>

#include "core/io/atomic_write.h"
#include "device/writeback/write_result.h"

namespace magcal::ui {

namespace {

QString esc(const std::string& s) { return QString::fromStdString(s).toHtmlEscaped(); }

QString passFail(bool pass) {
  return pass ? QStringLiteral("<b style='color:#2ca02c'>PASS</b>")
              : QStringLiteral("<b style='color:#d62728'>FAIL</b>");
}

const QImage& imageOf(const WizardState& s, const QString& name) {
  if (name == QLatin1String("cloud")) return s.cloudImage;
  if (name == QLatin1String("loss")) return s.lossImage;
  return s.errorImage;
}

QString matrixRows(const Eigen::Matrix3d& m) {
  QString out;
  for (int r = 0; r < 3; ++r)
    out += QStringLiteral("<tr><td>%1</td><td>%2</td><td>%3</td></tr>")
               .arg(m(r, 0), 0, 'f', 5)
               .arg(m(r, 1), 0, 'f', 5)
               .arg(m(r, 2), 0, 'f', 5);
  return out;
}

}  // namespace

QString reportHtml(const WizardState& s, const ReportMeta& meta,
                   const std::function<QString(const QString&)>& imageSource) {
  QString h;
  h += QStringLiteral(
      "<html><head><meta charset='utf-8'><title>MagCal calibration report</title>"
      "<style>body{font-family:sans-serif} td,th{border:1px solid #999;padding:2px 6px} "
      "table{border-collapse:collapse} pre{font-size:9pt}</style></head><body>");
  h += QStringLiteral("<h1>Magnetometer calibration report</h1>");
  const bool overall = s.fit && (s.fit->verdict.pass || s.fitVerdictOverridden) &&
                       (s.validationPassed || s.validationOverridden) && s.writeResult &&
                       s.writeResult->ok();
  h += QStringLiteral("<table>");
  auto row = [&](const QString& k, const QString& v) {
    h += QStringLiteral("<tr><th align=left>%1</th><td>%2</td></tr>").arg(k, v);
  };
  row(QStringLiteral("Device"), s.deviceIdentity.toHtmlEscaped());
  row(QStringLiteral("Operator"), meta.operatorName.toHtmlEscaped());
  row(QStringLiteral("Date (UTC)"), meta.dateUtc.toHtmlEscaped());
  row(QStringLiteral("Location"), meta.location.toHtmlEscaped());
  row(QStringLiteral("Expected field (WMM)"),
      QStringLiteral("|B| %1 uT, dip %2 deg, declination %3 deg")
          .arg(s.expected.totalUt, 0, 'f', 2)
          .arg(s.expected.dipDeg, 0, 'f', 2)
          .arg(s.expected.declinationDeg, 0, 'f', 2));
  row(QStringLiteral("Fit verdict"),
      s.fit ? passFail(s.fit->verdict.pass) + (s.fitVerdictOverridden
                                                   ? QStringLiteral(" (overridden by the operator)")
                                                   : QString())
            : QStringLiteral("no fit"));
  row(QStringLiteral("Heading validation"),
      passFail(s.validationPassed) +
          (s.validationOverridden
               ? QStringLiteral(" <b>(OVERRIDDEN by the operator: written despite failing)</b>")
               : QString()));
  row(QStringLiteral("Write-back"),
      s.writeResult ? (s.writeResult->ok()
                           ? passFail(true)
                           : passFail(false) + QStringLiteral(" ") + esc(s.writeResult->reason))
                    : QStringLiteral("not written"));
  row(QStringLiteral("Overall"), passFail(overall));
  h += QStringLiteral("</table>");
  if (s.fit) {
    const auto& f = *s.fit;
    h += QStringLiteral(
             "<h2>Fit</h2><p>Model %1, %2 samples%3, residual RMS %4 uT (%5 %), |B| = %6 uT.</p>")
             .arg(esc(toString(f.model)))
             .arg(f.sampleCount)
             .arg(s.collectionForced
                      ? QStringLiteral(" (collection finished before the coverage target)")
                      : QString())
             .arg(f.residualRms, 0, 'f', 3)
             .arg(f.residualRmsPercent, 0, 'f', 2)
             .arg(f.calibration.fieldStrength, 0, 'f', 3);
    h += QStringLiteral("<p>Hard iron b = (%1, %2, %3) uT; soft iron W:</p><table>%4</table>")
             .arg(f.calibration.hardIron.x(), 0, 'f', 3)
             .arg(f.calibration.hardIron.y(), 0, 'f', 3)
             .arg(f.calibration.hardIron.z(), 0, 'f', 3)
             .arg(matrixRows(f.calibration.softIron));
    for (const auto& r : f.verdict.reasons) h += QStringLiteral("<p>reason: %1</p>").arg(esc(r));
    h += QStringLiteral("<img src='%1' width='520'>").arg(imageSource(QStringLiteral("cloud")));
    h += QStringLiteral("<pre>%1</pre>").arg(esc(f.report()));
  }
  if (s.comparison) {
    h += QStringLiteral("<h2>Heading on held-out data</h2><p>Chosen correction: <b>%1</b>.</p>")
             .arg(s.chosenMethod.toHtmlEscaped());
    h += QStringLiteral("<pre>%1</pre>").arg(esc(evaluation::formatComparison(*s.comparison)));
    if (s.choice) {
      h += QStringLiteral("<p>%1.</p>").arg(esc(s.choice->why));
      for (const auto& f : s.choice->failures) h += QStringLiteral("<p>fail: %1</p>").arg(esc(f));
    }
    h += QStringLiteral("<p>Held-out test blocks by heading bin (1 s block means, deg):</p>");
    h += QStringLiteral("<pre>%1</pre>")
             .arg(esc(evaluation::formatBinTable(*s.comparison,
                                                 {"network", "deviation_table", "none"})));
    h += QStringLiteral("<img src='%1' width='520'><br><img src='%2' width='520'>")
             .arg(imageSource(QStringLiteral("error")), imageSource(QStringLiteral("loss")));
  }
  if (s.writeResult) {
    h += QStringLiteral("<h2>Write-back</h2><ol>");
    for (const auto& step : s.writeResult->steps) h += QStringLiteral("<li>%1</li>").arg(esc(step));
    h += QStringLiteral("</ol>");
    if (!s.previousCalibrationFile.isEmpty())
      h += QStringLiteral("<p>Previous calibration saved to %1.</p>")
               .arg(s.previousCalibrationFile.toHtmlEscaped());
  }
  h += QStringLiteral("</body></html>");
  return h;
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
  const QString html = reportHtml(s, meta, [&s](const QString& name) {
    QByteArray png;
    QBuffer buffer(&png);
    buffer.open(QIODevice::WriteOnly);
    imageOf(s, name).save(&buffer, "PNG");
    return QStringLiteral("data:image/png;base64,") + QString::fromLatin1(png.toBase64());
  });
  io::writeFileAtomically(path.toStdString(), html.toStdString());
}

void writeReportPdf(const QString& path, const WizardState& s, const ReportMeta& meta) {
  QTextDocument doc;
  for (const QString name :
       {QStringLiteral("cloud"), QStringLiteral("loss"), QStringLiteral("error")})
    doc.addResource(QTextDocument::ImageResource, QUrl(name + QStringLiteral(".png")),
                    imageOf(s, name));
  doc.setHtml(
      reportHtml(s, meta, [](const QString& name) { return name + QStringLiteral(".png"); }));
  // QPrinter cannot write to a stream: print to a temporary name in the same folder, then rename.
  const QString temp = path + QStringLiteral(".part");
  QPrinter printer(QPrinter::HighResolution);
  printer.setOutputFormat(QPrinter::PdfFormat);
  printer.setOutputFileName(temp);
  printer.setPageSize(QPageSize(QPageSize::A4));
  doc.print(&printer);
  QFile::remove(path);
  if (!QFile::rename(temp, path)) {
    QFile::remove(temp);
    throw std::runtime_error(path.toStdString() + ": cannot write the PDF report");
  }
}

void writeReportJson(const QString& path, const WizardState& s, const ReportMeta& meta) {
  io::writeFileAtomically(path.toStdString(), reportJson(s, meta).dump(2));
}

}  // namespace magcal::ui
