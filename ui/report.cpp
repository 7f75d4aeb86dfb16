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

QString magValidationHtml(const MagnetometerValidation& v) {
  QString h = QStringLiteral(
                  "<h2>Validation on held-out samples</h2><p>%1: the fit repeated on "
                  "%2 samples, judged on %3 it never saw.</p>")
                  .arg(passFail(v.pass))
                  .arg(v.trainCount)
                  .arg(v.heldOutCount);
  h += QStringLiteral("<table><tr><th></th><th>before (raw)</th><th>after</th></tr>");
  auto row = [&](const QString& k, const QString& a, const QString& b) {
    h += QStringLiteral("<tr><th align=left>%1</th><td>%2</td><td>%3</td></tr>").arg(k, a, b);
  };
  row(QStringLiteral("|B| spread, held-out (std / mean)"),
      QStringLiteral("%1 %").arg(v.spreadBeforePercent, 0, 'f', 2),
      QStringLiteral("%1 %").arg(v.spreadAfterPercent, 0, 'f', 2));
  row(QStringLiteral("residual about the sphere, held-out RMS"), QStringLiteral("-"),
      QStringLiteral("%1 uT (%2 %; training %3 uT)")
          .arg(v.heldOutResidualRms, 0, 'f', 3)
          .arg(v.heldOutResidualPercent, 0, 'f', 2)
          .arg(v.trainResidualRms, 0, 'f', 3));
  row(QStringLiteral("heading error, level, RMS (predicted)"),
      QStringLiteral("%1 deg").arg(v.headingBeforeDeg, 0, 'f', 2),
      QStringLiteral("%1 deg (1 sigma, fit covariance) &plusmn; %2 deg (training vs all-samples "
                     "fit)")
          .arg(v.headingAfterDeg, 0, 'f', 2)
          .arg(v.headingAfterUncertaintyDeg, 0, 'f', 2));
  row(QStringLiteral("heading noise of one reading"), QStringLiteral("-"),
      QStringLiteral("%1 &plusmn; %2 deg")
          .arg(v.readingHeadingDeg, 0, 'f', 2)
          .arg(v.readingHeadingSigmaDeg, 0, 'f', 2));
  row(QStringLiteral("coverage (all samples)"), QStringLiteral("-"),
      QStringLiteral("%1 % of regions, gaps %2 %")
          .arg(v.coverage.fraction * 100, 0, 'f', 0)
          .arg(v.coverage.gapsPercent, 0, 'f', 1));
  h += QStringLiteral("</table>");
  for (const auto& f : v.failures) h += QStringLiteral("<p>fail: %1</p>").arg(esc(f));
  return h;
}

QString verificationHtml(const StoredCalibrationCheck& c) {
  QString h = QStringLiteral(
                  "<h2>Verification of the stored calibration</h2><p>Verdict: <b>%1</b>"
                  ". Nothing was written to the device.</p><ul>")
                  .arg(QString::fromLatin1(verdictName(c.verdict)).toUpper());
  for (const auto& r : c.reasons) h += QStringLiteral("<li>%1</li>").arg(esc(r));
  h += QStringLiteral(
      "</ul><table><tr><th></th><th>stored on the device</th><th>fresh fit</th></tr>");
  auto vec = [](const Eigen::Vector3d& v) {
    return QStringLiteral("(%1, %2, %3)")
        .arg(v.x(), 0, 'f', 3)
        .arg(v.y(), 0, 'f', 3)
        .arg(v.z(), 0, 'f', 3);
  };
  auto row = [&](const QString& k, const QString& a, const QString& b) {
    h += QStringLiteral("<tr><th align=left>%1</th><td>%2</td><td>%3</td></tr>").arg(k, a, b);
  };
  const Calibration& f = c.fresh.calibration;
  row(QStringLiteral("hard iron b (uT)"),
      c.stored ? vec(c.stored->hardIron) : QStringLiteral("none (factory state)"), vec(f.hardIron));
  row(QStringLiteral("|B| R (uT)"),
      c.stored ? QString::number(c.stored->fieldStrength, 'f', 3) : QString(),
      QString::number(f.fieldStrength, 'f', 3));
  row(QStringLiteral("residual on the new samples, RMS"),
      c.stored ? QStringLiteral("%1 uT (%2 %)")
                     .arg(c.storedResidualRms, 0, 'f', 3)
                     .arg(c.storedResidualPercent, 0, 'f', 2)
               : QString(),
      QStringLiteral("%1 uT (%2 %)")
          .arg(c.fresh.residualRms, 0, 'f', 3)
          .arg(c.fresh.residualRmsPercent, 0, 'f', 2));
  row(QStringLiteral("heading difference stored vs fresh, level RMS"),
      c.stored ? QStringLiteral("%1 deg").arg(c.headingDifferenceDeg, 0, 'f', 2) : QString(),
      QStringLiteral("predicted error %1 deg (1 sigma)")
          .arg(c.fresh.predictedHeadingErrorDeg, 0, 'f', 2));
  h += QStringLiteral("</table>");
  return h;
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
  row(QStringLiteral("Path"), pathDescription(s.path).toHtmlEscaped());
  if (s.path == WizardPath::VerifyOnly) {
    row(QStringLiteral("Verdict"),
        s.verification
            ? QStringLiteral("<b>%1</b>")
                  .arg(QString::fromLatin1(verdictName(s.verification->verdict)).toUpper())
            : QStringLiteral("none: ") + s.verificationError.toHtmlEscaped());
    h += QStringLiteral("</table>");
    if (s.verification) h += verificationHtml(*s.verification);
    h += QStringLiteral("</body></html>");
    return h;
  }
  row(QStringLiteral("Fit verdict"),
      s.fit ? passFail(s.fit->verdict.pass) + (s.fitVerdictOverridden
                                                   ? QStringLiteral(" (overridden by the operator)")
                                                   : QString())
            : QStringLiteral("no fit"));
  row(s.path == WizardPath::MagnetometerOnly ? QStringLiteral("Held-out validation")
                                             : QStringLiteral("Heading validation"),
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
  if (s.path == WizardPath::MagnetometerOnly && s.magValidation)
    h += magValidationHtml(*s.magValidation);
  if (s.comparison && s.path == WizardPath::WithReference) {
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
