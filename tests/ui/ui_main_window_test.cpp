// The main window under Xvfb: it opens, draws a point cloud and the fitted ellipsoid in uT, the
// live charts and statistics take paired samples, and the 3-D view stays fast with 100k points.
#include <QElapsedTimer>
#include <QMenuBar>
#include <QTabWidget>
#include <QWizardPage>
#include <QXmlStreamReader>
#include <QtTest>
#include <algorithm>
#include <cmath>
#include <random>

#include "core/calibration/coverage.h"
#include "core/heading/frames.h"
#include "ui/application_setup.h"
#include "ui/device_session.h"
#include "ui/live_dashboard.h"
#include "ui/main_window.h"
#include "ui/point_cloud_view.h"
#include "ui/wizard/calibration_wizard.h"
#include "ui_test_support.h"

using magcal::Calibration;
using magcal::Sample;
using namespace magcal::ui;

namespace {

// Samples of a known field (50 uT, dip 60 deg) seen through a known distortion: raw = W^-1 m + b.
struct Truth {
  Calibration cal;
  Truth() {
    cal.hardIron = Eigen::Vector3d(12.0, -7.0, 20.0);
    Eigen::Matrix3d w;
    w << 1.10, 0.05, -0.02, 0.05, 0.92, 0.03, -0.02, 0.03, 1.04;
    cal.softIron = w;
    cal.fieldStrength = 50.0;
  }
};

std::vector<Sample> rotatingSamples(const Truth& truth, int count, double t0, double rate) {
  std::vector<Sample> out;
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 0.2);
  const double dip = 60.0 * M_PI / 180.0;
  const Eigen::Vector3d fieldNed(50.0 * std::cos(dip), 0.0, 50.0 * std::sin(dip));
  for (int i = 0; i < count; ++i) {
    const double yaw = 0.05 * i, pitch = 0.8 * std::sin(0.013 * i),
                 roll = 1.2 * std::sin(0.007 * i);
    const Eigen::Quaterniond q = magcal::heading::fromEuler(yaw, pitch, roll);  // body -> NED
    const Eigen::Vector3d mBody = q.conjugate() * fieldNed;
    Sample s;
    s.hostTime = t0 + i / rate;
    s.mag = truth.cal.softIron.inverse() * mBody + truth.cal.hardIron +
            Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
    s.acc = q.conjugate() * Eigen::Vector3d(0, 0, -9.81);
    out.push_back(s);
  }
  return out;
}

// True if the text holds a CJK ideograph, i.e. it was translated rather than left in English.
bool hasChinese(const QString& text) {
  return std::any_of(text.begin(), text.end(),
                     [](QChar c) { return c.unicode() >= 0x4e00 && c.unicode() <= 0x9fff; });
}

// "context: source" of every message in a Qt Linguist file without a finished translation.
QStringList unfinishedMessages(const QString& tsPath) {
  QFile file(tsPath);
  if (!file.open(QIODevice::ReadOnly)) return {tsPath + ": cannot be read"};
  QStringList out;
  QXmlStreamReader xml(&file);
  QString context, source;
  while (!xml.atEnd()) {
    if (xml.readNext() != QXmlStreamReader::StartElement) continue;
    if (xml.name() == QLatin1String("name")) {
      context = xml.readElementText();
    } else if (xml.name() == QLatin1String("source")) {
      source = xml.readElementText();
    } else if (xml.name() == QLatin1String("translation")) {
      const QString type = xml.attributes().value(QLatin1String("type")).toString();
      const bool gone = type == QLatin1String("vanished") || type == QLatin1String("obsolete");
      const QString text = xml.readElementText();
      if (!gone && (type == QLatin1String("unfinished") || text.trimmed().isEmpty()))
        out << context + ": " + source;
    }
  }
  if (xml.hasError()) out << tsPath + ": " + xml.errorString();
  return out;
}

}  // namespace

class MainWindowTest : public QObject {
  Q_OBJECT
 private slots:
  void opensAndDrawsCalibratedCloud() {
    MainWindow window;
    QVERIFY(magcal::test::showAndWaitExposed(window, {1500, 900}));
    Truth truth;
    const auto samples = rotatingSamples(truth, 3000, 100.0, 100.0);
    window.dashboard()->addSamples(DeviceRole::Ahrs, samples);
    window.dashboard()->setCalibration(truth.cal, QStringLiteral("known truth"));
    QCOMPARE(window.dashboard()->view()->pointCount(), std::size_t(3000));
    std::array<int, 100> counts{};
    for (const auto& s : samples) counts[magcal::coverageRegion(truth.cal.apply(*s.mag))]++;
    window.dashboard()->view()->setCoverage(counts, 50.0, truth.cal.hardIron);
    QTest::qWait(300);
    const QImage frame = window.dashboard()->view()->renderImage();
    frame.save(magcal::test::outputDir() + QStringLiteral("/main_window_3d.png"));
    const QString path = magcal::test::saveScreenshot(&window, QStringLiteral("main_window"));
    QVERIFY(QFileInfo::exists(path));
    qInfo("screenshot: %s, 3-D frame %dx%d", qPrintable(path), frame.width(), frame.height());
    QVERIFY2(magcal::test::distinctColours(frame) > 50, "3-D view rendered nothing");
  }

  void demoShowsLiveDataWithoutAClick() {
    MainWindow window(magcal::test::demoOptions());
    QVERIFY(magcal::test::showAndWaitExposed(window, {1500, 900}));
    // Both simulated devices stream within seconds; the cloud and the paired heading error grow.
    QTRY_VERIFY_WITH_TIMEOUT(window.dashboard()->view()->pointCount() > 200, 10000);
    QTRY_VERIFY_WITH_TIMEOUT(window.dashboard()->pairedSamples() > 50, 10000);
    QVERIFY(window.session()->isStreaming(DeviceRole::Ahrs));
    QVERIFY(window.session()->isStreaming(DeviceRole::Reference));
    QTest::qWait(500);
    magcal::test::saveScreenshot(&window, QStringLiteral("demo_main_window"));
  }

  void simplifiedChineseTranslationLoads() {
    // English titles first, to prove the Chinese ones are translations and not the source text.
    QStringList englishTitles;
    {
      DeviceSession session;
      CalibrationWizard wizard(&session, ExpectedField{50.0, 64.0, 3.0});
      for (int id : wizard.pageIds()) englishTitles << wizard.page(id)->title();
    }
    QCOMPARE(englishTitles.size(), 10);  // eight on the reference path, two on the others
    // The .qm is compiled from resources/ui/translations at build time, next to the programs.
    QCOMPARE(installTranslations(QStringLiteral("zh_CN")), QStringLiteral("zh_CN"));
    {
      MainWindow window;
      QVERIFY(magcal::test::showAndWaitExposed(window, {1500, 900}));
      QCOMPARE(window.menuBar()->actions().first()->text(), QString::fromUtf8("文件(&F)"));
      QCOMPARE(window.panel(DeviceRole::Ahrs)->title(), QString::fromUtf8("待校准的 AHRS"));
      // Every menu and every entry in it (a menu left in English fails here).
      int entries = 0;
      for (QAction* menu : window.menuBar()->actions()) {
        QVERIFY2(hasChinese(menu->text()), qPrintable(menu->text()));
        QVERIFY(menu->menu() != nullptr);
        for (QAction* a : menu->menu()->actions()) {
          if (a->isSeparator()) continue;
          QVERIFY2(hasChinese(a->text()), qPrintable(menu->text() + " > " + a->text()));
          ++entries;
        }
      }
      QVERIFY(entries >= 8);
      QTest::qWait(300);
      magcal::test::saveScreenshot(&window, QStringLiteral("main_window_zh_CN"));
    }
    {
      DeviceSession session;
      CalibrationWizard wizard(&session, ExpectedField{50.0, 64.0, 3.0});
      QVERIFY(hasChinese(wizard.windowTitle()));
      const QList<int> ids = wizard.pageIds();
      QCOMPARE(ids.size(), englishTitles.size());
      for (int i = 0; i < ids.size(); ++i) {
        const QString title = wizard.page(ids[i])->title();
        QVERIFY2(hasChinese(title) && title != englishTitles[i], qPrintable(title));
        QVERIFY2(hasChinese(wizard.page(ids[i])->subTitle()) ||
                     wizard.page(ids[i])->subTitle().isEmpty(),
                 qPrintable(wizard.page(ids[i])->subTitle()));
      }
      // The connect page in Chinese with the AHRS alone: path choices and what they need.
      session.connectDevice(DeviceRole::Ahrs,
                            {QStringLiteral("mahrs"), QStringLiteral("simulated"), 115200});
      wizard.show();
      QVERIFY(QTest::qWaitForWindowExposed(&wizard));
      QTRY_VERIFY_WITH_TIMEOUT(wizard.currentPage()->isComplete(), 10000);
      QTest::qWait(300);
      magcal::test::saveScreenshot(&wizard, QStringLiteral("wizard_1_connect_ahrs_only_zh_CN"));
    }
    QCOMPARE(installTranslations(QStringLiteral("en")), QStringLiteral("en"));
    // And the catalogue as a whole: every message lupdate found has a finished translation.
    const QStringList unfinished = unfinishedMessages(
        QStringLiteral(MAGCAL_RESOURCES_DIR) + QStringLiteral("/ui/translations/magcal_zh_CN.ts"));
    QVERIFY2(unfinished.isEmpty(), qPrintable(QString::number(unfinished.size()) +
                                              " untranslated, e.g. " + unfinished.value(0)));
  }

  void pairsReferenceHeadingAndComputesError() {
    LiveDashboard dash;
    dash.resize(1000, 700);
    dash.show();
    Truth truth;
    dash.setCalibration(truth.cal, QStringLiteral("truth"));
    // A level unit turning slowly; the reference reports the true heading, so the calibrated
    // magnetic heading must agree to within the noise.
    const double dip = 60.0 * M_PI / 180.0;
    const Eigen::Vector3d fieldNed(50.0 * std::cos(dip), 0.0, 50.0 * std::sin(dip));
    for (int i = 0; i < 720; ++i) {
      const double yawDeg = i * 0.5;
      const auto q = magcal::heading::fromEuler(yawDeg * M_PI / 180.0, 0, 0);
      Sample ref;
      ref.hostTime = i * 0.02;
      ref.headingDeg = yawDeg;
      dash.addSamples(DeviceRole::Reference, {ref});
      Sample s;
      s.hostTime = i * 0.02 + 0.001;
      s.mag = truth.cal.softIron.inverse() * (q.conjugate() * fieldNed) + truth.cal.hardIron;
      s.acc = q.conjugate() * Eigen::Vector3d(0, 0, -9.81);
      dash.addSamples(DeviceRole::Ahrs, {s});
    }
    QVERIFY(dash.pairedSamples() > 300);
    const auto stats = dash.statistics().windowStats();
    QVERIFY2(stats.rms < 0.05, qPrintable(QString::number(stats.rms)));
    int filledBins = 0;
    for (int b = 0; b < LiveStatistics::kBins; ++b)
      filledBins += dash.statistics().binStats(b).count > 0;
    QCOMPARE(filledBins, LiveStatistics::kBins);
  }

  void renderStaysFastWith100kPoints() {
    PointCloudView view;
    QVERIFY(magcal::test::showAndWaitExposed(view, {900, 700}));
    Truth truth;
    const auto samples = rotatingSamples(truth, 100000, 0.0, 100.0);
    for (const auto& s : samples) view.appendRaw(*s.mag);
    view.setCalibration(truth.cal);
    (void)view.renderImage();
    QCOMPARE(view.pointCount(), std::size_t(100000));
    // Past 12k points only still-empty voxels (1/64 of the extent) are drawn: a shell of radius
    // ~32 voxels has ~13k of them, so the drawn cloud stays between the budget and ~3x it.
    const std::size_t drawn = view.drawnPointCount();
    qInfo("100k points: %zu drawn", drawn);
    QVERIFY2(drawn >= 12000 && drawn < 36000, qPrintable(QString::number(drawn)));
    const double seconds = view.measureRenderSeconds(30);
    qInfo("100k points: %.1f ms per frame (%.0f fps)", seconds * 1e3, 1.0 / seconds);
    // Software OpenGL under Xvfb on a shared machine: the bound is loose, the figure is reported.
    QVERIFY2(seconds < 3.0, qPrintable(QString::number(seconds)));

    // A sample in a region nothing covers yet is drawn without a call: the view has been idle, so
    // it renders at once. Polled every millisecond (QTRY's 50 ms would hide the figure); the
    // count changes in the same event as the render, so this is arrival to frame drawn.
    QTest::qWait(100);
    QElapsedTimer clock;
    clock.start();
    view.appendRaw(truth.cal.hardIron + Eigen::Vector3d(0, 0, 80.0));
    while (view.drawnPointCount() != drawn + 1 && clock.elapsed() < 5000) QTest::qWait(1);
    QCOMPARE(view.drawnPointCount(), drawn + 1);
    qInfo("new sample drawn %lld ms after it arrived", static_cast<long long>(clock.elapsed()));
    // One already covered (same voxel as a drawn one) changes nothing on screen.
    view.appendRaw(*samples.front().mag);
    QTest::qWait(100);
    QCOMPARE(view.drawnPointCount(), drawn + 1);
    QCOMPARE(view.pointCount(), std::size_t(100002));
  }
};

MAGCAL_GUI_TEST_MAIN(MainWindowTest)
#include "ui_main_window_test.moc"
