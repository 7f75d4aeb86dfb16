// The calibration certificate as a reader sees it: every page of the PDF rendered by pdftoppm
// (poppler), nothing printed in the outer 8 mm band of any page, every chart holding pixels of its
// series colour, the text in the language asked for (pdftotext), in English and Simplified
// Chinese; from `magcal report` on a calibration file of `magcal simulate` + `magcal fit`, on a
// session file written by the workstation's own writer from real BROAD samples, and from the
// renderer with a heading comparison (the wizard's path).
#include <QDir>
#include <QFile>
#include <QImage>
#include <QProcess>
#include <QTemporaryDir>
#include <QTranslator>
#include <QtTest>
#include <cmath>

#include "core/calibration/fit.h"
#include "core/io/magnetometer_reader.h"
#include "ui/report/report_charts.h"
#include "ui/report/report_render.h"
#include "ui/session_file.h"
#include "ui_test_support.h"

using namespace magcal;

namespace {

// What core/evaluation/training_coverage.cpp says about a 15 s training (the wizard test's).
const std::string kShortTrainingWarning =
    "the training blocks hold 15 s of data with a reference (less than 300 s): a correction "
    "learned from so little may not carry over to other recordings; record minutes of the unit "
    "moved as it will be used";

// 100 dpi: a 0.35 mm scatter dot is ~3 px, enough to count; a page renders in ~0.1 s.
constexpr int kDpi = 100;
// The band kept white: inside the 18 mm margins, beyond the footer (11 mm from the bottom).
constexpr double kBandMm = 8.0;
// A chart's legend swatch (2.5 mm square) alone is ~100 px at 100 dpi; a plotted series is far
// more.
constexpr int kMinSeriesPixels = 400;
constexpr int kSeriesTolerance = 70;  ///< per channel: anti-aliased and alpha-blended marks

QStringList renderPages(const QString& pdf, const QString& prefix) {
  QProcess p;
  p.start(QStringLiteral("pdftoppm"),
          {QStringLiteral("-r"), QString::number(kDpi), QStringLiteral("-png"), pdf, prefix});
  if (!p.waitForFinished(60000) || p.exitCode() != 0) return {};
  const QFileInfo info(prefix);
  QStringList pages;
  for (const auto& f :
       QDir(info.path())
           .entryInfoList({info.fileName() + QStringLiteral("-*.png")}, QDir::Files, QDir::Name))
    pages << f.filePath();
  return pages;
}

QString pdfText(const QString& pdf) {
  QProcess p;
  p.start(QStringLiteral("pdftotext"), {pdf, QStringLiteral("-")});
  p.waitForFinished(60000);
  return QString::fromUtf8(p.readAllStandardOutput());
}

// Non-white pixels in the outer band of a page (0 when the margins hold).
int inkInBand(const QImage& page) {
  const int band = static_cast<int>(std::ceil(kBandMm / 25.4 * kDpi));
  int ink = 0;
  for (int y = 0; y < page.height(); ++y)
    for (int x = 0; x < page.width(); ++x) {
      const bool inBand =
          x < band || y < band || x >= page.width() - band || y >= page.height() - band;
      if (inBand && qGray(page.pixel(x, y)) < 250) ++ink;
    }
  return ink;
}

int seriesPixels(const QImage& page, const QRectF& rectMm, const QColor& colour) {
  const double s = kDpi / 25.4;
  const QRect r = QRect(static_cast<int>(rectMm.x() * s), static_cast<int>(rectMm.y() * s),
                        static_cast<int>(rectMm.width() * s), static_cast<int>(rectMm.height() * s))
                      .intersected(page.rect());
  int n = 0;
  for (int y = r.top(); y <= r.bottom(); ++y)
    for (int x = r.left(); x <= r.right(); ++x) {
      const QColor c = page.pixelColor(x, y);
      if (std::abs(c.red() - colour.red()) <= kSeriesTolerance &&
          std::abs(c.green() - colour.green()) <= kSeriesTolerance &&
          std::abs(c.blue() - colour.blue()) <= kSeriesTolerance)
        ++n;
    }
  return n;
}

int runMagcal(const QStringList& args, QString* err = nullptr) {
  QProcess p;
  p.start(QStringLiteral(MAGCAL_BIN_DIR "/magcal"), args);
  p.waitForFinished(120000);
  if (err) *err = QString::fromUtf8(p.readAllStandardError());
  return p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
}

// Every page inside its margins; returns the pages (images) for further checks.
std::vector<QImage> checkPages(const QString& pdf, const QString& name) {
  const QStringList pngs = renderPages(pdf, QFileInfo(pdf).path() + QLatin1Char('/') + name);
  std::vector<QImage> pages;
  for (const auto& png : pngs) {
    pages.emplace_back(png);
    const int ink = inkInBand(pages.back());
    if (ink > 0) qWarning("%s: %d pixels of ink in the outer band", qPrintable(png), ink);
    if (ink > 0) return {};
  }
  return pages;
}

// A session as the workstation saves it, from real samples: BROAD trial 01 (slow rotation
// through all orientations), every 10th sample.
ui::SessionFile broadSession() {
  const auto data = io::readMagnetometerFile(MAGCAL_TEST_DATA_DIR
                                             "/broad/01_undisturbed_slow_rotation_A_28p57Hz.csv");
  ui::SessionFile s;
  for (std::size_t i = 0; i < data.mag.size(); i += 10) {
    s.raw.push_back(data.mag[i]);
    s.acc.push_back(i < data.acc.size() ? data.acc[i] : Eigen::Vector3d::Constant(std::nan("")));
  }
  FitOptions options;
  options.unit = data.unit;
  io::CalibrationFile cal;
  cal.fit = fitCalibration(s.raw, options);
  cal.outputUnit = data.unit;
  cal.provenance.inputFile = "01_undisturbed_slow_rotation_A_28p57Hz.csv";
  cal.provenance.inputSha256 = std::string(64, 'a');
  cal.provenance.sampleCount = s.raw.size();
  cal.provenance.createdUtc = "2026-12-17T03:00:00Z";
  cal.provenance.software = "magcal-workstation 0.1.0";
  s.calibration = cal;
  s.createdUtc = s.dateUtc = "2026-12-17T03:00:00Z";
  s.operatorName = "Li Wei";
  s.location = "BROAD lab";
  s.ahrs = {"mahrs", "/dev/ttyUSB0", 115200, "mahrs on /dev/ttyUSB0"};
  s.chosenMethod = "none";
  return s;
}

// A heading comparison with Table 1 and per-bin errors, as the wizard hands it over.
report::HeadingSection headingSection() {
  report::HeadingSection h;
  h.samples = 1200;
  for (const auto& [name, amplitude] :
       std::vector<std::pair<std::string, double>>{{"none", 3.0}, {"network", 0.5}}) {
    report::HeadingMethodFigures f;
    f.name = name;
    f.rmsDeg = amplitude / std::sqrt(2.0);
    f.maxAbsDeg = amplitude;
    f.blocks = 240;
    for (int ref = 0; ref <= 360; ref += 30) {
      const double e = amplitude * std::sin(ref * M_PI / 180.0);
      f.table.push_back({double(ref), ref + e});
      if (ref < 360) f.errorByHeading.push_back({double(ref), e});
    }
    h.methods.push_back(f);
  }
  return h;
}

// A network's loss falling from 1 (no better than its first stage alone) over 60 epochs, the
// early-stopping loss levelling off above it.
std::vector<report::TrainingLossPoint> trainingCurve() {
  std::vector<report::TrainingLossPoint> curve;
  for (int epoch = 1; epoch <= 60; ++epoch)
    curve.push_back(
        {epoch, 0.05 + 0.95 * std::exp(-epoch / 8.0), 0.09 + 0.91 * std::exp(-epoch / 10.0)});
  return curve;
}

}  // namespace

class ReportPdfTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    QVERIFY2(!QStandardPaths::findExecutable(QStringLiteral("pdftoppm")).isEmpty(),
             "pdftoppm (poppler-utils) is needed: ./magcal.sh setup");
    QVERIFY(dir_.isValid());
    // With $MAGCAL_TEST_OUTPUT set, the PDFs and page images stay there to be looked at.
    if (!qEnvironmentVariableIsEmpty("MAGCAL_TEST_OUTPUT")) dir_.setAutoRemove(false);
  }

  // magcal simulate + fit + report, both languages: margins, text language, "no samples" stated.
  void calibrationFileReportFromCli() {
    const QString d = dir_.path();
    QCOMPARE(runMagcal({"simulate", "--scenario", "tumble", "--samples", "400", "--seed", "7", "-o",
                        d + "/sim.csv", "--truth", d + "/truth.json"}),
             0);
    QCOMPARE(runMagcal({"fit", d + "/sim.csv", "-o", d + "/cal.json"}), 0);
    for (const QString& lang : {QStringLiteral("en"), QStringLiteral("zh_CN")}) {
      const QString pdf = d + "/cal-" + lang + ".pdf";
      QString err;
      QCOMPARE(runMagcal({"report", d + "/cal.json", "-o", pdf, "--lang", lang, "--operator",
                          "A. Tester", "--station", "bench-2", "--site", "Hall 3"},
                         &err),
               0);
      const auto pages = checkPages(pdf, "cal-" + lang);
      QVERIFY2(!pages.empty(), qPrintable(lang + ": no pages, or ink in the margin band"));
      const QString text = pdfText(pdf).simplified().remove(QLatin1Char(' '));
      QVERIFY(text.contains(QStringLiteral("A.Tester")));
      QVERIFY(text.contains(QStringLiteral("bench-2")));
      if (lang == QLatin1String("en")) {
        QVERIFY(text.contains(QStringLiteral("Magnetometercalibration")));
        QVERIFY(text.contains(QStringLiteral("doesnotstorethesamples")));
      } else {
        QVERIFY2(text.contains(QStringLiteral("磁力计校准证书")), qPrintable(text.left(300)));
        QVERIFY(text.contains(QStringLiteral("不保存拟合所用的样本")));
      }
      // The calibration's provenance hash is in the title block.
      const QString sha = QString::fromStdString(
          io::readCalibrationFile((d + "/cal.json").toStdString()).provenance.inputSha256);
      QVERIFY(text.contains(sha.left(20)));
    }
    QCOMPARE(runMagcal({"report", d + "/cal.json", "-o", d + "/cal.html"}), 0);
    QFile html(d + "/cal.html");
    QVERIFY(html.open(QIODevice::ReadOnly));
    QVERIFY(html.readAll().contains("<table>"));
  }

  // A session file (real samples) through the CLI: charts drawn, margins kept, both languages.
  void sessionFileReportFromCli() {
    const QString d = dir_.path();
    const QString session = d + "/session.json";
    ui::writeSessionFile(session.toStdString(), broadSession());
    for (const QString& lang : {QStringLiteral("en"), QStringLiteral("zh_CN")}) {
      const QString pdf = d + "/session-" + lang + ".pdf";
      QString err;
      QCOMPARE(runMagcal({"report", session, "-o", pdf, "--lang", lang}, &err), 0);
      QVERIFY2(err.contains(QStringLiteral("4 charts")), qPrintable(err));
      QVERIFY2(!checkPages(pdf, "session-" + lang).empty(), qPrintable(lang));
      const QString text = pdfText(pdf).simplified();
      if (lang == QLatin1String("zh_CN"))
        QVERIFY(text.contains(QStringLiteral("未连接参考")));
      else  // no network without a reference: said in one sentence, no empty chart
        QVERIFY2(text.contains(QStringLiteral("No network was trained: without a reference IMU")),
                 qPrintable(text));
    }
    QCOMPARE(runMagcal({"report", session, "-o", d + "/session.html"}), 0);
    QFile html(d + "/session.html");
    QVERIFY(html.open(QIODevice::ReadOnly));
    QCOMPARE(html.readAll().count("<svg"), 4);

    // A session that recorded the training curve (the wizard's, with a reference) carries it
    // into the report: one chart more, holding its series.
    auto trained = broadSession();
    trained.reference = {"xsens", "/dev/ttyUSB1", 115200, "xsens on /dev/ttyUSB1"};
    trained.trainingLoss = trainingCurve();
    trained.trainingWarnings = {kShortTrainingWarning};
    const QString trainedPath = d + "/session-trained.json";
    ui::writeSessionFile(trainedPath.toStdString(), trained);
    const auto back = ui::readSessionFile(trainedPath.toStdString());
    QVERIFY(back.trainingWarnings == trained.trainingWarnings);
    QCOMPARE(back.trainingLoss.size(), trained.trainingLoss.size());
    QCOMPARE(back.trainingLoss.back().validation, trained.trainingLoss.back().validation);
    QString err;
    QCOMPARE(runMagcal({"report", trainedPath, "-o", d + "/session-trained.pdf"}, &err), 0);
    QVERIFY2(err.contains(QStringLiteral("5 charts")), qPrintable(err));
  }

  // Bad input: exit 2 naming the file and the key, nothing written.
  void damagedSessionIsRefused() {
    const QString d = dir_.path();
    QFile bad(d + "/bad-session.json");
    QVERIFY(bad.open(QIODevice::WriteOnly));
    bad.write(R"({"format": "magcal-session", "version": 1, "created_utc": 5})");
    bad.close();
    QString err;
    QCOMPARE(runMagcal({"report", bad.fileName(), "-o", d + "/bad.pdf"}, &err), 2);
    QVERIFY2(err.contains(QStringLiteral("bad-session.json")) &&
                 err.contains(QStringLiteral("created_utc")),
             qPrintable(err));
    QVERIFY(!QFile::exists(d + "/bad.pdf"));
  }

  // In process with a heading comparison: every chart placed holds its series colour.
  void everyChartHasItsSeries() {
    for (const QString& lang : {QStringLiteral("en"), QStringLiteral("zh_CN")}) {
      QTranslator translator;
      if (lang != QLatin1String("en")) {
        QVERIFY(translator.load(QStringLiteral("magcal_") + lang,
                                QStringLiteral(MAGCAL_BIN_DIR "/translations")));
        QCoreApplication::installTranslator(&translator);
      }
      const auto session = broadSession();
      report::ReportModel m = report::reportModelFromCalibration(*session.calibration, "");
      m.kind = "wizard";
      m.raw = session.raw;
      m.heading = headingSection();
      m.chosenMethod = "network";
      m.trainingLoss = trainingCurve();
      m.trainingWarnings = {kShortTrainingWarning};
      m.validationKnown = m.validationPassed = true;
      m.validateRmsLimitDeg = 1.5;
      m.validateMaxLimitDeg = 4.0;
      m.writeBackKnown = m.writeBack.attempted = m.writeBack.ok = true;
      m.writeBack.steps = {"sent the calibration", "read it back: equal"};
      const QString pdf = dir_.path() + "/wizard-" + lang + ".pdf";
      const auto layout = report::writeReportPdf(m, pdf);
      QCoreApplication::removeTranslator(&translator);
      // histogram, 3 projections, heading error, training loss
      QCOMPARE(static_cast<int>(layout.charts.size()), 6);
      const auto pages = checkPages(pdf, "wizard-" + lang);
      QCOMPARE(static_cast<int>(pages.size()), layout.pages);
      // The core's verdict warnings, solver and model notes come out in the report's language
      // (BROAD 01 every 10th sample: 39 % MotionCal gaps, residual 3.8 % of R: two warnings).
      const QString text = pdfText(pdf).simplified().remove(QLatin1Char(' '));
      const auto& verdict = session.calibration->fit.verdict;
      QVERIFY(!verdict.warnings.empty());
      // The training's coverage warning, translated like the verdict's.
      QVERIFY2(text.contains(lang == QLatin1String("zh_CN")
                                 ? QStringLiteral("训练数据块只含15s带参考的数据")
                                 : QStringLiteral("maynotcarryovertootherrecordings")),
               qPrintable(text.right(600)));
      if (lang == QLatin1String("zh_CN")) {
        QVERIFY2(text.contains(QStringLiteral("航向校正网络训练")), qPrintable(text));
        QVERIFY2(text.contains(QStringLiteral("覆盖：空缺")), qPrintable(text));
        QVERIFY2(text.contains(QStringLiteral("已收敛")), qPrintable(text));
        QVERIFY2(text.contains(QStringLiteral("预期航向误差")), qPrintable(text));
        for (const auto& w : verdict.warnings)  // none left in English
          QVERIFY2(!text.contains(QString::fromStdString(w).remove(QLatin1Char(' '))), w.c_str());
      }
      for (const auto& c : layout.charts) {
        const int n = seriesPixels(pages[c.page], c.rectMm, c.seriesColor);
        QVERIFY2(n >= kMinSeriesPixels,
                 qPrintable(QStringLiteral("%1: chart '%2' has %3 pixels of its series colour")
                                .arg(lang, c.caption)
                                .arg(n)));
      }
      // The check can fail: the title block (no chart) holds none of the calibrated colour.
      QVERIFY(seriesPixels(pages[0], QRectF(18, 18, 174, 20), report::kCalibratedColor) <
              kMinSeriesPixels);
    }
  }

 private:
  QTemporaryDir dir_{magcal::test::outputDir() + QStringLiteral("/report-XXXXXX")};
};

MAGCAL_GUI_TEST_MAIN(ReportPdfTest)
#include "ui_report_pdf_test.moc"
