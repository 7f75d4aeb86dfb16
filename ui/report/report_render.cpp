#include "ui/report/report_render.h"

#include <Eigen/Geometry>
#include <QDir>
#include <QTranslator>
#include <cmath>

#include "core/calibration/fit_quality.h"
#include "core/io/atomic_write.h"
#include "ui/report/core_messages.h"
#include "ui/report/report_charts.h"

namespace magcal::report {

namespace {

using T = ReportText;
constexpr double kPi = 3.14159265358979323846;
const QColor kPass(30, 130, 40), kFail(190, 30, 30), kNote(90, 90, 90);

// The limits core/calibration/fit_quality.cpp applies to every fit, stated on the certificate so
// a reader sees what "pass" meant.
constexpr double kResidualLimitPercent = verdict_limits::kResidualFailPercent;
constexpr double kCoverageMinPercent = 100 * verdict_limits::kCoverageMinFraction;
constexpr double kGapsWarnPercent = verdict_limits::kGapsWarnPercent;
constexpr double kHardIronSigmaLimitPercent = 100 * verdict_limits::kHardIronSigmaFailFraction;
constexpr double kHeadingPredictedLimitDeg = verdict_limits::kHeadingFailDeg;
constexpr double kFieldToleranceFraction = verdict_limits::kExpectedFieldTolerance;

QString q(const std::string& s) { return QString::fromStdString(s); }
QString num(double v, int decimals) { return QString::number(v, 'f', decimals); }
QString pm(double v, double sigma, int decimals) {
  return QStringLiteral("%1 ± %2").arg(num(v, decimals), num(sigma, decimals));
}
QString orMissing(const std::string& s) { return s.empty() ? T::tr("not recorded") : q(s); }
QString passText(bool pass) { return pass ? T::tr("PASS") : T::tr("FAIL"); }

QString methodName(const std::string& m) {
  if (m == "none") return T::tr("none (calibrated magnetometer)");
  if (m == "deviation_table") return T::tr("deviation table");
  if (m == "fourier") return T::tr("Fourier series");
  if (m == "network") return T::tr("neural network");
  return q(m);
}

QColor methodColor(const std::string& m) {
  if (m == "none") return kRawColor;
  if (m == "deviation_table") return QColor(40, 150, 60);
  if (m == "fourier") return QColor(140, 60, 170);
  return kCalibratedColor;
}

void identitySection(Document& d, const ReportModel& m) {
  const auto& id = m.identity;
  d.blocks.push_back(titleBlock(T::tr("Magnetometer calibration certificate")));
  d.blocks.push_back(tableBlock(
      {{T::tr("Device"), QString(), T::tr("Calibration"), QString()},
       {T::tr("Model"), orMissing(id.deviceModel), T::tr("Station"), orMissing(id.station)},
       {T::tr("Serial number"), orMissing(id.serial), T::tr("Operator"),
        orMissing(id.operatorName)},
       {T::tr("Firmware"), orMissing(id.firmware), T::tr("Site"), orMissing(id.site)},
       {T::tr("Protocol"), orMissing(id.protocol), T::tr("Date (UTC)"), orMissing(id.dateUtc)},
       {T::tr("Port"), orMissing(id.port), T::tr("Calibrated with"), orMissing(id.software)},
       {T::tr("Input file"), orMissing(id.inputFile), T::tr("Report made by"),
        QStringLiteral("magcal " MAGCAL_VERSION)},
       {T::tr("Input SHA-256"), orMissing(id.inputSha256), T::tr("Report source"),
        m.source.empty() ? T::tr("calibration wizard") : q(m.source)}},
      {1.0, 2.2, 1.0, 1.8}));
}

void verdictSection(Document& d, const ReportModel& m) {
  d.blocks.push_back(headingBlock(T::tr("Verdict")));
  if (!m.verificationVerdict.empty()) {
    // Verify only fits nothing to keep: the verdict is that of the stored calibration.
    const std::string& v = m.verificationVerdict;
    const QString text = v == "keep"          ? T::tr("KEEP the calibration the device holds")
                         : v == "recalibrate" ? T::tr("RECALIBRATE the device")
                         : v == "undetermined"
                             ? T::tr("CANNOT TELL from these samples")
                             : T::tr("NONE: the device's calibration could not be read");
    d.blocks.push_back(
        paragraphBlock(T::tr("Overall: %1").arg(text), v == "keep" ? kPass : kFail, true));
    return;  // the path line and the verification section below say what was compared
  }
  const bool overall = overallPass(m);
  d.blocks.push_back(
      paragraphBlock(T::tr("Overall: %1").arg(overall ? T::tr("PASS") : T::tr("FAIL")),
                     overall ? kPass : kFail, true));
  if (!m.calibration) {
    d.blocks.push_back(paragraphBlock(T::tr("No calibration was fitted.")));
    return;
  }
  const auto& f = m.calibration->fit;
  const double R = f.calibration.fieldStrength;
  std::vector<QStringList> rows{{T::tr("Check"), T::tr("Limit"), T::tr("Value"), T::tr("Result")}};
  auto check = [&](const QString& what, const QString& limit, const QString& value, bool ok) {
    rows.push_back({what, limit, value, passText(ok)});
  };
  check(T::tr("Residual RMS"), T::tr("< %1 % of R").arg(kResidualLimitPercent),
        QStringLiteral("%1 %").arg(num(f.residualRmsPercent, 2)),
        f.residualRmsPercent <= kResidualLimitPercent);
  check(T::tr("Sphere coverage"), T::tr("≥ %1 % of 100 regions").arg(kCoverageMinPercent),
        QStringLiteral("%1 %").arg(num(100 * f.coverage.fraction, 0)),
        100 * f.coverage.fraction >= kCoverageMinPercent);
  rows.push_back({T::tr("Coverage gaps (MotionCal)"),
                  T::tr("< %1 % (warning)").arg(kGapsWarnPercent),
                  QStringLiteral("%1 %").arg(num(f.coverage.gapsPercent, 1)),
                  f.coverage.gapsPercent < kGapsWarnPercent ? T::tr("PASS") : T::tr("WARNING")});
  const double worstB = f.uncertainty.hardIron.maxCoeff();
  check(T::tr("Hard-iron 1σ"), T::tr("≤ %1 % of R").arg(kHardIronSigmaLimitPercent),
        QStringLiteral("%1 %").arg(num(100 * worstB / R, 2)),
        worstB <= kHardIronSigmaLimitPercent / 100 * R);
  check(T::tr("Predicted heading error (1σ)"), T::tr("≤ %1°").arg(kHeadingPredictedLimitDeg),
        QStringLiteral("%1°").arg(num(f.predictedHeadingErrorDeg, 2)),
        f.predictedHeadingErrorDeg <= kHeadingPredictedLimitDeg);
  if (m.calibration->expectedFieldStrength && m.calibration->outputUnit == "uT") {
    const double e = *m.calibration->expectedFieldStrength;
    check(T::tr("|B| against the WMM"),
          T::tr("within %1 % of %2 µT").arg(100 * kFieldToleranceFraction).arg(num(e, 1)),
          QStringLiteral("%1 µT").arg(num(R, 2)), std::abs(R - e) <= kFieldToleranceFraction * e);
  }
  rows.push_back(
      {T::tr("Fit verdict"), T::tr("all of the above"), QString(),
       passText(f.verdict.pass) +
           (m.fitVerdictOverridden ? T::tr(" (overridden by the operator)") : QString())});
  if (m.heading && m.validateRmsLimitDeg && m.validateMaxLimitDeg)
    rows.push_back(
        {T::tr("Heading validation (held-out blocks)"),
         T::tr("RMS ≤ %1°, max ≤ %2°").arg(*m.validateRmsLimitDeg).arg(*m.validateMaxLimitDeg),
         methodName(m.chosenMethod),
         passText(m.validationPassed) +
             (m.validationOverridden ? T::tr(" (overridden by the operator)") : QString())});
  if (m.writeBack.attempted)
    rows.push_back(
        {T::tr("Write-back"), T::tr("read back equal"), QString(), passText(m.writeBack.ok)});
  d.blocks.push_back(tableBlock(std::move(rows), {2.2, 1.8, 1.6, 1.0}));
  for (const auto& r : f.verdict.reasons)
    d.blocks.push_back(paragraphBlock(T::tr("Reason: %1").arg(translateCoreMessage(r)), kFail));
  for (const auto& w : f.verdict.warnings)
    d.blocks.push_back(paragraphBlock(T::tr("Warning: %1").arg(translateCoreMessage(w)), kNote));
}

std::vector<double> deviationPercent(const std::vector<double>& v) {
  std::vector<double> sorted = v;
  std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
  const double median = sorted[sorted.size() / 2];
  std::vector<double> out;
  out.reserve(v.size());
  for (double x : v) out.push_back(100.0 * (x / median - 1.0));
  return out;
}

void samplesSection(Document& d, const ReportModel& m) {
  d.blocks.push_back(headingBlock(T::tr("Before and after")));
  if (m.raw.empty() || !m.calibration) {
    d.blocks.push_back(paragraphBlock(
        m.kind == "calibration"
            ? T::tr("A calibration file does not store the samples it was fitted on, so no "
                    "before/after charts are drawn. Make the report from the session file "
                    "(or the wizard) to see them; the input is identified by its SHA-256 above.")
            : T::tr("This input stores no accepted samples, so no before/after charts are drawn."),
        kNote));
    return;
  }
  const auto& c = m.calibration->fit.calibration;
  std::vector<Eigen::Vector3d> cal;
  std::vector<double> rawNorm, calNorm;
  for (const auto& r : m.raw) {
    cal.push_back(c.apply(r));
    rawNorm.push_back(r.norm());
    calNorm.push_back(cal.back().norm());
  }
  const QString rawName = T::tr("raw"), calName = T::tr("calibrated");
  d.blocks.push_back(chartsBlock({histogramChart(
      T::tr("|B| of the %1 accepted samples, as deviation from its median: raw (input unit %2) "
            "and calibrated (%3).")
          .arg(m.raw.size())
          .arg(q(c.unit), q(m.calibration->outputUnit)),
      T::tr("deviation of |B| from its median (%)"), T::tr("samples"), deviationPercent(rawNorm),
      rawName, deviationPercent(calNorm), calName)}));
  const char* names = "xyz";
  const int pairs[3][2] = {{0, 1}, {0, 2}, {1, 2}};
  std::vector<Chart> charts;
  for (const auto& pr : pairs) {
    Series2D rawS{rawName, kRawColor, {}, false}, calS{calName, kCalibratedColor, {}, false};
    for (std::size_t i = 0; i < m.raw.size(); ++i) {
      rawS.points.push_back({m.raw[i][pr[0]], m.raw[i][pr[1]]});
      calS.points.push_back({cal[i][pr[0]], cal[i][pr[1]]});
    }
    Axes axes;
    axes.x = QStringLiteral("%1 (%2)").arg(QChar(names[pr[0]]), q(c.unit));
    axes.y = QStringLiteral("%1 (%2)").arg(QChar(names[pr[1]]), q(c.unit));
    axes.equalScale = true;
    axes.circleRadius = c.fieldStrength;
    charts.push_back(
        plotChart(T::tr("%1%2 projection").arg(QChar(names[pr[0]]), QChar(names[pr[1]])), axes,
                  {calS, rawS}, 1.0));
  }
  d.blocks.push_back(chartsBlock(std::move(charts)));
  d.blocks.push_back(paragraphBlock(
      T::tr("Dashed circle: the fitted field strength R = %1 %2. Raw samples lie on an offset, "
            "tilted ellipsoid; calibrated samples should lie on the circle in every projection.")
          .arg(num(c.fieldStrength, 2), q(m.calibration->outputUnit)),
      kNote));
}

void headingSection(Document& d, const ReportModel& m) {
  d.blocks.push_back(headingBlock(T::tr("Heading against the reference")));
  if (!m.heading) {
    d.blocks.push_back(
        paragraphBlock(T::tr("No heading comparison: %1.")
                           .arg(m.headingSkippedReason.empty()
                                    ? T::tr("no reference was used")
                                    // The model's reasons are English (it is Qt-free); the known
                                    // ones are in the translation files under this context.
                                    : T::tr(m.headingSkippedReason.c_str())),
                       kNote));
    return;
  }
  const auto& h = *m.heading;
  std::vector<Series2D> series;
  for (const auto& f : h.methods) {
    Series2D s{methodName(f.name), methodColor(f.name), {}, true};
    for (const auto& pt : f.errorByHeading) s.points.push_back(pt);
    series.push_back(std::move(s));
  }
  Axes axes;
  axes.x = T::tr("reference heading (°)");
  axes.y = T::tr("heading error (°)");
  axes.xRange = std::array<double, 2>{0, 360};
  axes.xTick = 60;
  d.blocks.push_back(chartsBlock({plotChart(
      T::tr("Mean heading error of the held-out 1 s blocks in 30° bins of reference heading, "
            "per correction (%1 samples).")
          .arg(h.samples),
      axes, series, 0.42)}));
  std::vector<QStringList> summary{{T::tr("Correction"), T::tr("Blocks"), T::tr("RMS (°)"),
                                    T::tr("Max |error| (°)"), T::tr("95 % (°)"),
                                    T::tr("Mean (°)")}};
  for (const auto& f : h.methods)
    summary.push_back({methodName(f.name), QString::number(f.blocks), num(f.rmsDeg, 2),
                       num(f.maxAbsDeg, 2), num(f.p95Deg, 2), num(f.meanDeg, 2)});
  d.blocks.push_back(tableBlock(std::move(summary), {2.4, 1, 1, 1.2, 1, 1}));
  // Table 1 of the paper: reference heading against corrected heading, one column per method.
  QStringList header{T::tr("Reference (°)")};
  for (const auto& f : h.methods) header << methodName(f.name);
  std::vector<QStringList> table{header};
  const std::size_t rows = h.methods.empty() ? 0 : h.methods.front().table.size();
  for (std::size_t r = 0; r < rows; ++r) {
    QStringList row{num(h.methods.front().table[r][0], 0)};
    for (const auto& f : h.methods)
      row << (r < f.table.size() && std::isfinite(f.table[r][1]) ? num(f.table[r][1], 2)
                                                                 : T::tr("no data"));
    table.push_back(row);
  }
  d.blocks.push_back(paragraphBlock(
      T::tr("Table 1: corrected heading (°) at each reference heading (held-out blocks within "
            "±15°).")));
  d.blocks.push_back(tableBlock(std::move(table)));
}

void trainingSection(Document& d, const ReportModel& m) {
  d.blocks.push_back(headingBlock(T::tr("Heading-correction network training")));
  if (m.trainingLoss.empty()) {
    d.blocks.push_back(paragraphBlock(
        T::tr("No network was trained: %1.")
            .arg(m.trainingMissingReason.empty()
                     ? T::tr("no training was recorded")
                     // English from the Qt-free model; the known reasons are translated here.
                     : T::tr(m.trainingMissingReason.c_str())),
        kNote));
    return;
  }
  Series2D train{T::tr("training"), kCalibratedColor, {}, true};
  Series2D early{T::tr("early-stopping blocks"), kRawColor, {}, true};
  for (const auto& p : m.trainingLoss) {
    train.points.push_back({double(p.epoch), p.train});
    if (std::isfinite(p.validation)) early.points.push_back({double(p.epoch), p.validation});
  }
  std::vector<Series2D> series{train};
  if (!early.points.empty()) series.push_back(early);
  Axes axes;
  axes.x = T::tr("epoch");
  axes.y = T::tr("relative MSE");
  axes.yFromZero = true;
  d.blocks.push_back(chartsBlock({plotChart(
      T::tr("Loss of the heading-correction network after each of its %1 epochs: mean squared "
            "heading error relative to the one its first stage (the field refinement) leaves "
            "(1 = no better than the first stage alone), on the training samples and on the "
            "early-stopping blocks that ended the training.")
          .arg(m.trainingLoss.size()),
      axes, series, 0.42)}));
  for (const auto& w : m.trainingWarnings)
    d.blocks.push_back(paragraphBlock(T::tr("Warning: %1").arg(translateCoreMessage(w)), kNote));
}

double rotationAngleDeg(const Eigen::Matrix3d& r) {
  return Eigen::AngleAxisd(r).angle() * 180.0 / kPi;
}

void parameterSection(Document& d, const ReportModel& m) {
  if (!m.calibration) return;
  const auto& file = *m.calibration;
  const auto& f = file.fit;
  const auto& c = f.calibration;
  const auto& u = f.uncertainty;
  const QString in = q(c.unit), out = q(file.outputUnit);
  d.blocks.push_back(headingBlock(T::tr("Parameters (1σ)")));
  d.blocks.push_back(paragraphBlock(
      T::tr("Correction: calibrated = W · (raw − b); raw in %1, calibrated in %2.").arg(in, out)));
  std::vector<QStringList> rows{
      {T::tr("Parameter"), QStringLiteral("x"), QStringLiteral("y"), QStringLiteral("z")}};
  rows.push_back({T::tr("Hard iron b (%1)").arg(in), pm(c.hardIron.x(), u.hardIron.x(), 3),
                  pm(c.hardIron.y(), u.hardIron.y(), 3), pm(c.hardIron.z(), u.hardIron.z(), 3)});
  for (int r = 0; r < 3; ++r)
    rows.push_back(
        {T::tr("Soft iron W, row %1").arg(r + 1), pm(c.softIron(r, 0), u.softIron(r, 0), 5),
         pm(c.softIron(r, 1), u.softIron(r, 1), 5), pm(c.softIron(r, 2), u.softIron(r, 2), 5)});
  d.blocks.push_back(tableBlock(std::move(rows), {1.6, 1.3, 1.3, 1.3}));
  d.blocks.push_back(tableBlock(
      {{T::tr("Figure"), T::tr("Value")},
       {T::tr("Field strength R (%1)").arg(out), pm(c.fieldStrength, u.fieldStrength, 3)},
       {T::tr("Residual RMS (%1)").arg(out),
        QStringLiteral("%1 (%2 %)").arg(num(f.residualRms, 3), num(f.residualRmsPercent, 2))},
       {T::tr("std |B| before (%1) / after (%2)").arg(in, out),
        QStringLiteral("%1 / %2").arg(num(f.magnitudeSpreadBefore, 3),
                                      num(f.magnitudeSpreadAfter, 3))},
       {T::tr("Predicted heading error (1σ)"),
        QStringLiteral("%1°").arg(num(f.predictedHeadingErrorDeg, 2))},
       {T::tr("Samples"), QString::number(f.sampleCount)},
       {T::tr("Coverage (MotionCal gaps / variance / wobble / fit error)"),
        QStringLiteral("%1 % / %2 % / %3 % / %4 %")
            .arg(num(f.coverage.gapsPercent, 1), num(f.coverage.variancePercent, 2),
                 num(f.coverage.wobblePercent, 2), num(f.coverage.fitErrorPercent, 2))},
       {T::tr("Solver"), T::tr("%1 iterations, %2; %3 samples down-weighted")
                             .arg(f.iterations)
                             .arg(translateCoreMessage(f.terminationReason))
                             .arg(f.outliersDownweighted)}},
      {2.2, 2.0}));

  d.blocks.push_back(headingBlock(T::tr("Physical parameters (error model)")));
  d.blocks.push_back(paragraphBlock(T::tr(
      "The sensor error model G' = C_a C_d C_k C_b G0 + O + B_H: the ellipsoid gives the "
      "instrument's scale factors C_k and non-orthogonality C_d (from the upper-triangular "
      "correction U = Q W), and the total offset O' = O + B_H (zero bias and hard iron cannot be "
      "told apart without a second field).")));
  const auto& p = f.physical;
  std::vector<QStringList> phys{{T::tr("Parameter"), T::tr("Value ± 1σ")}};
  phys.push_back(
      {T::tr("Scale factors kx, ky, kz"),
       QStringLiteral("%1, %2, %3")
           .arg(pm(p.scale.x(), p.scaleSigma.x(), 4), pm(p.scale.y(), p.scaleSigma.y(), 4),
                pm(p.scale.z(), p.scaleSigma.z(), 4))});
  phys.push_back({T::tr("Non-orthogonality α, β, γ (°)"),
                  QStringLiteral("%1, %2, %3")
                      .arg(pm(p.alphaDeg, p.alphaSigmaDeg, 3), pm(p.betaDeg, p.betaSigmaDeg, 3),
                           pm(p.gammaDeg, p.gammaSigmaDeg, 3))});
  phys.push_back(
      {T::tr("Total offset O' = O + B_H (%1)").arg(in),
       QStringLiteral("%1, %2, %3")
           .arg(pm(c.hardIron.x(), u.hardIron.x(), 3), pm(c.hardIron.y(), u.hardIron.y(), 3),
                pm(c.hardIron.z(), u.hardIron.z(), 3))});
  const auto& a = f.accelerometerAlignment;
  if (a.used)
    phys.push_back({T::tr("Misalignment to the accelerometer (rotation vector, °)"),
                    QStringLiteral("%1, %2, %3")
                        .arg(pm(a.rotationDeg.x(), a.rotationSigmaDeg.x(), 3),
                             pm(a.rotationDeg.y(), a.rotationSigmaDeg.y(), 3),
                             pm(a.rotationDeg.z(), a.rotationSigmaDeg.z(), 3))});
  else
    phys.push_back({T::tr("Misalignment C_a"),
                    T::tr("not observable from the ellipsoid alone (needs the accelerometer's dip "
                          "fit or a reference); rotation between U and W: %1°")
                        .arg(num(rotationAngleDeg(p.rotationToSymmetric), 3))});
  d.blocks.push_back(tableBlock(std::move(phys), {1.6, 2.6}));
}

void methodSection(Document& d, const ReportModel& m) {
  if (!m.calibration && !(m.heading && !m.chosenMethod.empty())) return;  // nothing was chosen
  d.blocks.push_back(headingBlock(T::tr("Method choice")));
  if (m.calibration) {
    const auto& f = m.calibration->fit;
    const QString robust = m.calibration->robust ? T::tr(" (robust M-estimator)") : QString();
    d.blocks.push_back(paragraphBlock(
        f.candidates.empty()
            ? T::tr("Magnetometer model: %1%2, as requested.").arg(q(toString(f.model)), robust)
            : T::tr("Magnetometer model: %1%2, chosen by 5-fold cross-validation of the held-out "
                    "residual.")
                  .arg(q(toString(f.model)), robust)));
    if (!f.candidates.empty()) {
      std::vector<QStringList> rows{{T::tr("Model"),
                                     T::tr("Held-out RMS (%1)").arg(q(f.calibration.unit)),
                                     T::tr("Training RMS"), T::tr("Chosen"), T::tr("Note")}};
      for (const auto& c : f.candidates)
        rows.push_back({q(toString(c.model)), num(c.heldOutRms, 4), num(c.trainRms, 4),
                        c.chosen ? T::tr("yes") : QString(), translateCoreMessage(c.note)});
      d.blocks.push_back(tableBlock(std::move(rows), {1, 1.3, 1.1, 0.8, 2.5}));
    }
  }
  if (!m.chosenMethod.empty() && m.heading) {
    d.blocks.push_back(
        paragraphBlock(T::tr("Heading correction: %1, chosen on the validation blocks.")
                           .arg(methodName(m.chosenMethod))));
    if (!m.choiceWhy.empty()) d.blocks.push_back(paragraphBlock(q(m.choiceWhy)));
    for (const auto& f : m.choiceFailures)
      d.blocks.push_back(paragraphBlock(T::tr("Failed: %1").arg(q(f)), kFail));
  }
}

void writeBackSection(Document& d, const ReportModel& m) {
  d.blocks.push_back(headingBlock(T::tr("Write-back to the device")));
  if (!m.writeBackKnown) {
    d.blocks.push_back(paragraphBlock(
        T::tr("This input does not record a write-back (see the device's own log or the "
              "calibration history)."),
        kNote));
    return;
  }
  if (!m.writeBack.attempted) {
    d.blocks.push_back(paragraphBlock(T::tr("Nothing was written to the device."), kNote));
    return;
  }
  d.blocks.push_back(paragraphBlock(m.writeBack.ok
                                        ? T::tr("Written and verified by reading back.")
                                        : T::tr("Write-back failed: %1").arg(q(m.writeBack.reason)),
                                    m.writeBack.ok ? kPass : kFail, true));
  std::vector<QStringList> rows{{T::tr("Step"), T::tr("What was done")}};
  for (std::size_t i = 0; i < m.writeBack.steps.size(); ++i)
    rows.push_back({QString::number(i + 1), q(m.writeBack.steps[i])});
  d.blocks.push_back(tableBlock(std::move(rows), {0.4, 5}));
  if (!m.writeBack.previousCalibrationFile.empty())
    d.blocks.push_back(paragraphBlock(
        T::tr("Previous calibration saved to %1.").arg(q(m.writeBack.previousCalibrationFile))));
}

}  // namespace

void pathSections(Document& d, const ReportModel& m) {
  if (!m.pathDescription.empty())
    d.blocks.push_back(paragraphBlock(T::tr("Path: %1.").arg(q(m.pathDescription)), kNote));
  for (const PathSection& section : m.pathSections) {
    d.blocks.push_back(headingBlock(q(section.title)));
    for (const auto& text : section.paragraphs) d.blocks.push_back(paragraphBlock(q(text)));
    if (section.table.empty()) continue;
    std::vector<QStringList> rows;
    for (const auto& row : section.table) {
      QStringList cells;
      for (const auto& cell : row) cells << q(cell);
      rows.push_back(cells);
    }
    d.blocks.push_back(tableBlock(std::move(rows)));
  }
}

Document buildReportDocument(const ReportModel& m) {
  Document d;
  d.title = T::tr("Magnetometer calibration certificate");
  d.footer = T::tr("MagCal calibration certificate · %1 · %2")
                 .arg(orMissing(m.identity.serial.empty() ? m.identity.inputSha256.substr(0, 12)
                                                          : m.identity.serial),
                      orMissing(m.identity.dateUtc));
  identitySection(d, m);
  verdictSection(d, m);
  pathSections(d, m);
  samplesSection(d, m);
  headingSection(d, m);
  trainingSection(d, m);
  parameterSection(d, m);
  methodSection(d, m);
  writeBackSection(d, m);
  return d;
}

PdfLayout writeReportPdf(const ReportModel& model, const QString& path) {
  return writePdf(buildReportDocument(model), path);
}

void writeReportHtml(const ReportModel& model, const QString& path) {
  io::writeFileAtomically(path.toStdString(), toHtml(buildReportDocument(model)).toStdString());
}

QString translationsDirectory() {
  const QString programs = QCoreApplication::applicationDirPath();
  const QString built = programs + QStringLiteral("/translations");
  if (QDir(built).exists()) return built;
  return QDir::cleanPath(programs + QStringLiteral("/../share/magcal-workstation/translations"));
}

bool installReportLanguage(const QString& language, const QString& directory) {
  if (language.isEmpty() || language.startsWith(QLatin1String("en"))) return true;
  auto* translator = new QTranslator(QCoreApplication::instance());
  if (!translator->load(QStringLiteral("magcal_") + language, directory)) {
    delete translator;
    return false;
  }
  QCoreApplication::installTranslator(translator);
  return true;
}

}  // namespace magcal::report
