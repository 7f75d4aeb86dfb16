// Drives the whole calibration wizard against the in-process simulated AHRS and reference, from
// connect to write-back, then reads the simulator's flash file and checks that it holds the
// calibration the wizard computed. Screenshots of every page go to the test output folder; the
// longest event-loop stall during the fit and during training must stay under 50 ms.
#include <QElapsedTimer>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QtTest>

#include "core/evaluation/method_choice.h"
#include "core/heading/angles.h"
#include "core/io/calibration_file.h"
#include "device/codecs/mahrs.h"
#include "device/simulator/flash_store.h"
#include "ui/device_session.h"
#include "ui/point_cloud_view.h"
#include "ui/session_file.h"
#include "ui/wizard/calibration_wizard.h"
#include "ui/wizard/pages.h"
#include "ui_test_support.h"

using namespace magcal::ui;

class WizardTest : public QObject {
  Q_OBJECT
 private slots:
  void completeWizardWritesTheFittedCalibration() {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString flash = dir.filePath(QStringLiteral("ahrs.flash"));
    DeviceSession session;
    session.setSimulatorFlashPath(flash);
    // The field the simulator's physics uses, as the WMM would give it at the site.
    ExpectedField expected{50.0, 64.0, 3.0};
    CalibrationWizard wizard(&session, expected);
    auto& st = wizard.state();
    st.settings.collectTarget = 200;
    // Turntable steps of 30 deg every 5 s: 60 s visit all twelve bins of Table 1, and the
    // default 1 s split blocks put validation and test blocks on (almost) every step.
    st.settings.headingSeconds = 60;
    st.settings.headingMotion = magcal::sim::Scenario::Turntable;
    st.settings.headingBinsRequired = 12;
    st.settings.maxEpochs = 80;
    wizard.show();
    QVERIFY(QTest::qWaitForWindowExposed(&wizard));
    // MAGCAL_SCREENSHOT_SIZES=1 adds each page at 1280x800 and at the minimum size (layout
    // checks by eye; off by default to keep the run short).
    const bool sizes = qEnvironmentVariableIsSet("MAGCAL_SCREENSHOT_SIZES");
    auto shot = [&](const char* name) {
      QTest::qWait(400);  // let charts and the 3-D view draw their latest data
      magcal::test::saveScreenshot(&wizard, QString::fromLatin1(name));
      if (!sizes) return;
      const QSize normal = wizard.size();
      for (const QSize& size : {QSize(1280, 800), wizard.minimumSizeHint()}) {
        wizard.resize(size);
        QTest::qWait(300);
        magcal::test::saveScreenshot(&wizard, QStringLiteral("%1_%2x%3")
                                                  .arg(QString::fromLatin1(name))
                                                  .arg(wizard.width())
                                                  .arg(wizard.height()));
      }
      wizard.resize(normal);
    };

    // 1. Connect: refuses without data, then the simulated devices.
    QCOMPARE(wizard.currentId(), int(CalibrationWizard::Connect));
    QVERIFY(!wizard.currentPage()->isComplete());
    shot("wizard_1_connect_no_devices");
    session.connectDevice(DeviceRole::Ahrs,
                          {QStringLiteral("mahrs"), QStringLiteral("simulated"), 115200});
    session.connectDevice(DeviceRole::Reference,
                          {QStringLiteral("xsens"), QStringLiteral("simulated"), 115200});
    QTRY_VERIFY_WITH_TIMEOUT(wizard.currentPage()->isComplete(), 10000);
    shot("wizard_1_connect");
    wizard.next();

    // 2. Collect until the coverage target is reached. The simulated unit turns in real time:
    // 60 s on a quiet machine, 125 s seen on a loaded one, so the limit leaves room for both.
    QCOMPARE(wizard.currentId(), int(CalibrationWizard::Collect));
    QTRY_VERIFY_WITH_TIMEOUT(wizard.currentPage()->isComplete(), 240000);
    shot("wizard_2_collect");
    wizard.next();
    QVERIFY(st.raw.size() >= 200);

    // 3. Fit in a worker. The first run also pays for the page's first show (VTK's OpenGL set-up
    // in software rendering); the stall is measured over a second run ("Fit again"), from the
    // click until the worker reports back, so it is the fit that must not block the GUI thread.
    QCOMPARE(wizard.currentId(), int(CalibrationWizard::Fit));
    QTRY_VERIFY_WITH_TIMEOUT(st.fit.has_value(), 60000);
    auto* fitPage = qobject_cast<FitPage*>(wizard.currentPage());
    QTest::qWait(500);
    magcal::test::StallMonitor fitStall;
    QElapsedTimer fitClock;
    connect(fitPage, &FitPage::workerFinished, this, [&] { fitStall.stop(); });
    fitStall.start();
    fitClock.start();
    fitPage->start();
    QTRY_VERIFY_WITH_TIMEOUT(st.fit.has_value(), 60000);
    qInfo(
        "fit of %zu samples took %lld ms in the worker; longest event-loop stall meanwhile: %.1f "
        "ms",
        st.raw.size(), fitClock.elapsed(), fitStall.longestStallMs());
    QVERIFY2(st.fit->verdict.pass, st.fit->report().c_str());
    // The simulated AHRS streams gyroscope, accelerometer and its clock: the collection kept
    // that stream and the fit's model choice was checked against the gyroscope, as `magcal fit`
    // does with those columns (core/calibration/gyro_heading.h).
    QVERIFY(st.stream && st.stream->time.size() > st.raw.size());
    for (const auto& c : st.fit->candidates) QVERIFY2(c.gyroHeadingRmsDeg, c.note.c_str());
    QVERIFY(wizard.currentPage()->isComplete());
    shot("wizard_3_fit");
    wizard.next();

    // 4. Heading data: the rig walks with turns; the streams are aligned.
    QCOMPARE(wizard.currentId(), int(CalibrationWizard::HeadingData));
    QTRY_VERIFY_WITH_TIMEOUT(wizard.currentPage()->isComplete(), 180000);
    QVERIFY(st.headingData.has_value());
    qInfo("heading data: %zu AHRS samples, offset %.1f ms", st.headingData->t.size(),
          st.headingData->alignment.offsetS * 1e3);
    // The recording itself covers every 30 deg bin of reference heading with a held heading.
    std::array<int, 12> recorded{};
    for (double h : st.recording.refHeadingDeg)
      ++recorded[std::size_t(std::lround(magcal::heading::wrap360(h) / 30.0)) % 12];
    for (int b = 0; b < 12; ++b)
      QVERIFY2(recorded[std::size_t(b)] >= 150,
               qPrintable(
                   QStringLiteral("bin %1: %2 samples").arg(30 * b).arg(recorded[std::size_t(b)])));
    shot("wizard_4_heading_data");
    wizard.next();

    // 5. Train in a worker with a live loss curve; the stall is measured over "Train again".
    QCOMPARE(wizard.currentId(), int(CalibrationWizard::Train));
    QTRY_VERIFY_WITH_TIMEOUT(wizard.currentPage()->isComplete(), 150000);
    auto* trainPage = qobject_cast<TrainPage*>(wizard.currentPage());
    QTest::qWait(500);
    magcal::test::StallMonitor trainStall;
    QElapsedTimer trainClock;
    connect(trainPage, &TrainPage::workerFinished, this, [&] { trainStall.stop(); });
    trainStall.start();
    trainClock.start();
    trainPage->start();
    QTRY_VERIFY_WITH_TIMEOUT(wizard.currentPage()->isComplete(), 150000);
    qInfo("training took %lld ms (%d epochs); longest event-loop stall meanwhile: %.1f ms",
          trainClock.elapsed(), st.models->report.epochs, trainStall.longestStallMs());
    shot("wizard_5_train");
    wizard.next();

    // 6. Validate: chosen on the validation blocks, judged on the disjoint test blocks.
    QCOMPARE(wizard.currentId(), int(CalibrationWizard::Validate));
    QTest::qWait(200);
    qInfo("%s", magcal::evaluation::formatComparison(*st.comparison).c_str());
    qInfo("%s",
          magcal::evaluation::formatBinTable(*st.comparison, {"network", "deviation_table", "none"})
              .c_str());
    QVERIFY(st.choice.has_value());
    qInfo("chosen %s: %s", st.choice->method.c_str(), st.choice->why.c_str());
    QCOMPARE(st.chosenMethod.toStdString(), st.choice->method);
    for (const auto& i : st.split.test)  // selection and judgement on disjoint samples
      QVERIFY(!std::binary_search(st.split.validation.begin(), st.split.validation.end(), i));
    // Whatever was chosen must not be worse than no correction on the held-out test blocks.
    const double chosenRms = st.comparison->of(st.choice->method).blocks.rmsDeg;
    const double noneRms = st.comparison->of("none").blocks.rmsDeg;
    QVERIFY2(chosenRms <= noneRms, qPrintable(QStringLiteral("%1 %2 deg vs none %3 deg")
                                                  .arg(QString::fromStdString(st.choice->method))
                                                  .arg(chosenRms)
                                                  .arg(noneRms)));
    QVERIFY2(st.validationPassed, "held-out heading error outside the limits");
    // Table 1 by bin: a row for every 30 deg bin, N matching the test blocks, empty ones marked.
    auto* validate = qobject_cast<ValidatePage*>(wizard.currentPage());
    QVERIFY(validate);
    const QTableWidget* bins = validate->binTable();
    QCOMPARE(bins->rowCount(), 12);
    int filled = 0;
    for (int b = 0; b < 12; ++b) {
      QCOMPARE(bins->item(b, 0)->text(), QString::number(30 * b));
      const std::size_t n = st.comparison->of("none").bins[std::size_t(b)].count;
      QCOMPARE(bins->item(b, 1)->text(), QString::number(n));
      if (n == 0) {
        QVERIFY(bins->item(b, 2)->text().contains(QStringLiteral("no held-out data")));
      } else {
        ++filled;
        QVERIFY(!bins->item(b, 2 + 3 * 2 + 1)->text().isEmpty());  // none's RMS
      }
    }
    qInfo("Table 1: %d of 12 bins have held-out test blocks", filled);
    QVERIFY2(filled >= 10, qPrintable(QString::number(filled)));
    shot("wizard_6_validate");
    wizard.next();

    // 7. Write, read back, compare.
    QCOMPARE(wizard.currentId(), int(CalibrationWizard::Write));
    auto* write = qobject_cast<WritePage*>(wizard.currentPage());
    QVERIFY(write);
    write->write();
    QTRY_VERIFY_WITH_TIMEOUT(st.writeResult.has_value(), 20000);
    QVERIFY2(st.writeResult->ok(), st.writeResult->reason.c_str());
    shot("wizard_7_write");
    wizard.next();

    // 8. Finish: calibration file, session, report.
    QCOMPARE(wizard.currentId(), int(CalibrationWizard::Finish));
    auto* finish = qobject_cast<FinishPage*>(wizard.currentPage());
    const QStringList files = finish->saveAll(magcal::test::outputDir());
    QCOMPARE(files.size(), 5);
    for (const QString& f : files) QVERIFY2(QFileInfo(f).size() > 500, qPrintable(f));
    // What Finish saved opens again: the calibration file and the session (File > Open session).
    const auto calFile = magcal::io::readCalibrationFile(files[0].toStdString());
    QVERIFY((calFile.fit.calibration.hardIron - st.fit->calibration.hardIron).norm() < 1e-9);
    const auto saved = magcal::ui::readSessionFile(files[1].toStdString());
    QCOMPARE(saved.raw.size(), st.raw.size());
    QVERIFY(saved.calibration.has_value());
    QCOMPARE(saved.chosenMethod, st.chosenMethod.toStdString());
    shot("wizard_8_finish");

    // The flash file (what survives a power cycle) holds exactly the fitted calibration.
    const magcal::sim::FlashStore store(flash.toStdString());
    const auto& active = store.state().active;
    QVERIFY(active.generation > 0);
    const auto image = magcal::codec::mahrs::decodeImage(active.image.data(), active.image.size());
    const auto& cal = st.fit->calibration;
    QVERIFY2((image.hardIron - cal.hardIron).norm() < 1e-4, "hard iron in flash differs");
    QVERIFY2((image.softIron - cal.softIron).norm() < 1e-6, "soft iron in flash differs");
    QVERIFY(std::abs(image.fieldStrengthUt - cal.fieldStrength) < 1e-4);
    QVERIFY(!image.neuralModel.empty() || st.chosenMethod != QLatin1String("network"));
    QVERIFY(st.readBack.has_value());
    QVERIFY((st.readBack->hardIron - cal.hardIron).norm() < 1e-4);

    QVERIFY2(fitStall.longestStallMs() < 50.0,
             qPrintable(QString::number(fitStall.longestStallMs())));
    QVERIFY2(trainStall.longestStallMs() < 50.0,
             qPrintable(QString::number(trainStall.longestStallMs())));
  }
};

MAGCAL_GUI_TEST_MAIN(WizardTest)
#include "ui_wizard_test.moc"
