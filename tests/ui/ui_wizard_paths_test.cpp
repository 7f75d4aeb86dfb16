// The wizard's paths without a reference IMU, clicked through as a person would: the device panel's
// Connect button, the path radio buttons, Next. (b) Magnetometer only: the AHRS alone, collect,
// fit, held-out validation, a verified write-back, a report that says why the heading pages were
// skipped. (c) Verify only: the calibration the device holds is read back and judged on new
// samples; keep or recalibrate; nothing written. Screenshots of the connect page in each state and
// of every page go to $MAGCAL_TEST_OUTPUT/ui.
#include <QAbstractButton>
#include <QFile>
#include <QLabel>
#include <QPushButton>
#include <QRadioButton>
#include <QTemporaryDir>
#include <QtTest>
#include <nlohmann/json.hpp>

#include "core/calibration/fit_quality.h"
#include "device/codecs/mahrs.h"
#include "device/simulator/flash_store.h"
#include "device/simulator/physics.h"
#include "ui/device_link.h"
#include "ui/device_session.h"
#include "ui/wizard/calibration_wizard.h"
#include "ui/wizard/pages.h"
#include "ui_test_support.h"

using namespace magcal::ui;

namespace {

// The simulated rig's AHRS (seed 1, tumble; ui/simulated_rig.cpp) and what a perfect
// calibration of it is: the truth the fits are checked against.
magcal::Calibration truthOfSimulatedAhrs() {
  return magcal::sim::typicalAhrsErrors(1, false).calibration(50.0);
}

const ExpectedField kField{50.0, 64.0, 3.0};  // the simulator's Earth field (physics.h)

QPushButton* connectButtonOf(QWidget* page, const QString& panelTitle) {
  for (auto* p : page->findChildren<DevicePanel*>())
    if (p->title() == panelTitle) return p->findChild<QPushButton*>(QStringLiteral("connect"));
  return nullptr;
}

void clickNext(QWizard& wizard) {
  QAbstractButton* next = wizard.button(QWizard::NextButton);
  QVERIFY(next->isEnabled());
  QTest::mouseClick(next, Qt::LeftButton);
}

QString readText(const QString& path) {
  QFile f(path);
  if (!f.open(QIODevice::ReadOnly)) return {};
  return QString::fromUtf8(f.readAll());
}

}  // namespace

class WizardPathsTest : public QObject {
  Q_OBJECT
 private:
  void shot(QWizard& wizard, const char* name) {
    QTest::qWait(400);  // charts and the 3-D view draw their latest data
    magcal::test::saveScreenshot(&wizard, QString::fromLatin1(name));
  }
  // Fewer samples and a looser coverage gate than the defaults (300, gaps < 15 %): the simulated
  // unit tumbles in real time and covers the sphere to 15 % gaps only after a minute or more on a
  // loaded machine; the paths, not the coverage gate, are under test here (ui_wizard_test keeps
  // the defaults' 15 %). The held-out check uses the same gate.
  static void fastCollection(WizardState& st) {
    st.settings.collectTarget = 120;
    st.settings.gapsLimitPercent = 30.0;
  }
  // Collect until the coverage target (real time: the simulated unit tumbles through the sphere).
  void collect(CalibrationWizard& wizard) {
    QCOMPARE(wizard.currentId(), int(CalibrationWizard::Collect));
    QTRY_VERIFY_WITH_TIMEOUT(wizard.currentPage()->isComplete(), 150000);
  }

 private slots:
  void magnetometerOnlyWritesAVerifiedCalibration() {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString flash = dir.filePath(QStringLiteral("ahrs.flash"));
    DeviceSession session;
    session.setSimulatorFlashPath(flash);
    CalibrationWizard wizard(&session, kField);
    auto& st = wizard.state();
    fastCollection(st);
    wizard.show();
    QVERIFY(QTest::qWaitForWindowExposed(&wizard));
    auto* connectPage = qobject_cast<ConnectPage*>(wizard.currentPage());
    QVERIFY(connectPage);
    QVERIFY(!connectPage->isComplete());
    shot(wizard, "paths_connect_no_devices");

    // The AHRS panel's port is "Simulated devices" by default: one click, no reference.
    QPushButton* ahrsConnect =
        connectButtonOf(connectPage, QStringLiteral("AHRS under calibration"));
    QVERIFY(ahrsConnect);
    QTest::mouseClick(ahrsConnect, Qt::LeftButton);
    QTRY_VERIFY_WITH_TIMEOUT(connectPage->isComplete(), 10000);
    QVERIFY(session.link(DeviceRole::Reference) == nullptr);
    QVERIFY(!connectPage->allows(WizardPath::WithReference));
    QVERIFY(connectPage->allows(WizardPath::MagnetometerOnly));
    QVERIFY(connectPage->allows(WizardPath::VerifyOnly));
    QCOMPARE(int(st.path), int(WizardPath::MagnetometerOnly));  // chosen from the devices
    const QString allowed = connectPage->findChild<QLabel*>(QStringLiteral("allowedPaths"))->text();
    QVERIFY2(allowed.contains(QStringLiteral("needs the reference IMU streaming")),
             qPrintable(allowed));
    shot(wizard, "paths_connect_ahrs_only");
    // The titles follow the path: the held-out check is step 4, write 5, finish 6.
    QVERIFY(wizard.page(CalibrationWizard::MagValidate)->title().startsWith(QStringLiteral("4. ")));
    QVERIFY(wizard.page(CalibrationWizard::Finish)->title().startsWith(QStringLiteral("6. ")));
    clickNext(wizard);

    collect(wizard);
    shot(wizard, "paths_mag_2_collect");
    clickNext(wizard);

    QCOMPARE(wizard.currentId(), int(CalibrationWizard::Fit));
    QTRY_VERIFY_WITH_TIMEOUT(st.fit.has_value(), 60000);
    QVERIFY2(st.fit->verdict.pass, st.fit->report().c_str());
    shot(wizard, "paths_mag_3_fit");
    clickNext(wizard);

    // Held-out validation instead of the heading pages.
    QCOMPARE(wizard.currentId(), int(CalibrationWizard::MagValidate));
    QTRY_VERIFY_WITH_TIMEOUT(st.magValidation.has_value(), 60000);
    const auto& v = *st.magValidation;
    qInfo(
        "held-out: %zu/%zu samples, residual %.3f uT (train %.3f), spread %.2f %% -> %.2f %%, "
        "heading before %.2f deg, after %.3f +- %.3f deg, one reading %.2f +- %.2f deg, gaps "
        "%.1f %%",
        v.trainCount, v.heldOutCount, v.heldOutResidualRms, v.trainResidualRms,
        v.spreadBeforePercent, v.spreadAfterPercent, v.headingBeforeDeg, v.headingAfterDeg,
        v.headingAfterUncertaintyDeg, v.readingHeadingDeg, v.readingHeadingSigmaDeg,
        v.coverage.gapsPercent);
    QVERIFY2(v.pass, v.failures.empty() ? "" : v.failures.front().c_str());
    QCOMPARE(v.heldOutCount, st.raw.size() / 5);
    // Against the simulator's truth: the training fit recovers the sensor's calibration, and the
    // heading it gives is within its own prediction of the truth's.
    const magcal::Calibration truth = truthOfSimulatedAhrs();
    const double hardIronError = (v.trainFit.calibration.hardIron - truth.hardIron).norm();
    const double headingVsTruth =
        magcal::headingDifferenceDeg(v.trainFit.calibration, truth, kField.dipDeg);
    qInfo("training fit vs truth: hard iron %.3f uT, heading %.3f deg RMS", hardIronError,
          headingVsTruth);
    QVERIFY2(hardIronError < 1.0, qPrintable(QString::number(hardIronError)));
    QVERIFY2(headingVsTruth < 3 * v.headingAfterDeg + 0.1,
             qPrintable(QString::number(headingVsTruth)));
    // Before calibration the simulated board's hard iron turns heading by tens of degrees.
    QVERIFY(v.headingBeforeDeg > 5.0);
    QVERIFY(v.spreadAfterPercent < v.spreadBeforePercent / 3);
    QVERIFY(wizard.currentPage()->isComplete());
    shot(wizard, "paths_mag_4_validate");
    clickNext(wizard);

    QCOMPARE(wizard.currentId(), int(CalibrationWizard::Write));
    QPushButton* write = nullptr;
    for (auto* b : wizard.currentPage()->findChildren<QPushButton*>())
      if (b->text() == QStringLiteral("Write calibration to the device")) write = b;
    QVERIFY(write && write->isEnabled());
    QTest::mouseClick(write, Qt::LeftButton);
    QTRY_VERIFY_WITH_TIMEOUT(st.writeResult.has_value(), 20000);
    QVERIFY2(st.writeResult->ok(), st.writeResult->reason.c_str());
    shot(wizard, "paths_mag_5_write");
    clickNext(wizard);

    QCOMPARE(wizard.currentId(), int(CalibrationWizard::Finish));
    QVERIFY(wizard.button(QWizard::FinishButton)->isVisible());
    auto* finish = qobject_cast<FinishPage*>(wizard.currentPage());
    const QStringList files = finish->saveAll(magcal::test::outputDir());
    QCOMPARE(files.size(), 5);
    const QString html = readText(files[2]);
    QVERIFY(html.contains(QStringLiteral("heading pages were skipped because no reference IMU")));
    QVERIFY(html.contains(QStringLiteral("Validation on held-out samples")));
    const auto json = nlohmann::json::parse(readText(files[4]).toStdString());
    QCOMPARE(QString::fromStdString(json.at("path").get<std::string>()),
             QStringLiteral("magnetometer_only"));
    QVERIFY(json.at("magnetometer_validation").at("pass").get<bool>());
    QVERIFY(!json.contains("heading"));
    shot(wizard, "paths_mag_6_finish");

    // The flash holds exactly the calibration fitted on all samples, with no heading network.
    const magcal::sim::FlashStore store(flash.toStdString());
    const auto& active = store.state().active;
    QVERIFY(active.generation > 0);
    const auto image = magcal::codec::mahrs::decodeImage(active.image.data(), active.image.size());
    QVERIFY((image.hardIron - st.fit->calibration.hardIron).norm() < 1e-4);
    QVERIFY((image.softIron - st.fit->calibration.softIron).norm() < 1e-6);
    QVERIFY(image.neuralModel.empty());
  }

  void verifyOnlySaysKeepOrRecalibrateAndWritesNothing() {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString flash = dir.filePath(QStringLiteral("ahrs.flash"));
    DeviceSession session;
    session.setSimulatorFlashPath(flash);
    CalibrationWizard wizard(&session, kField);
    auto& st = wizard.state();
    fastCollection(st);
    wizard.show();
    QVERIFY(QTest::qWaitForWindowExposed(&wizard));
    auto* connectPage = qobject_cast<ConnectPage*>(wizard.currentPage());

    // Both devices first (the simulated-devices button): every path is open.
    QPushButton* both = nullptr;
    for (auto* b : connectPage->findChildren<QPushButton*>())
      if (b->text() == QStringLiteral("Use the simulated devices")) both = b;
    QVERIFY(both);
    QTest::mouseClick(both, Qt::LeftButton);
    QTRY_VERIFY_WITH_TIMEOUT(connectPage->allows(WizardPath::WithReference), 10000);
    QCOMPARE(int(st.path), int(WizardPath::WithReference));
    shot(wizard, "paths_connect_both");

    // The unit was calibrated before: the simulated AHRS holds its true calibration.
    DeviceLink* link = session.link(DeviceRole::Ahrs);
    QVERIFY(link);
    const auto before = link->writeCalibration(truthOfSimulatedAhrs(), true);
    QVERIFY2(before.ok(), before.reason.c_str());
    const std::uint32_t generation =
        magcal::sim::FlashStore(flash.toStdString()).state().active.generation;

    auto* verify = connectPage->findChild<QRadioButton*>(QStringLiteral("pathVerifyOnly"));
    QVERIFY(verify);
    QTest::mouseClick(verify, Qt::LeftButton);
    QCOMPARE(int(st.path), int(WizardPath::VerifyOnly));
    QVERIFY(wizard.page(CalibrationWizard::Verify)->title().startsWith(QStringLiteral("3. ")));
    shot(wizard, "paths_connect_verify");
    clickNext(wizard);

    collect(wizard);
    clickNext(wizard);

    QCOMPARE(wizard.currentId(), int(CalibrationWizard::Verify));
    auto* page = qobject_cast<VerifyPage*>(wizard.currentPage());
    QTRY_VERIFY_WITH_TIMEOUT(st.verification.has_value() || !st.verificationError.isEmpty(), 60000);
    QVERIFY2(st.verification.has_value(), qPrintable(st.verificationError));
    const auto& c = *st.verification;
    qInfo(
        "verify: %s; heading difference %.3f deg, stored residual %.3f uT (%.2f %%), fresh "
        "predicted %.3f deg",
        magcal::ui::verdictName(c.verdict), c.headingDifferenceDeg, c.storedResidualRms,
        c.storedResidualPercent, c.fresh.predictedHeadingErrorDeg);
    QCOMPARE(int(c.verdict), int(StoredVerdict::Keep));
    QVERIFY(c.stored && (c.stored->hardIron - truthOfSimulatedAhrs().hardIron).norm() < 1e-4);
    QVERIFY(page->verdictText().contains(QStringLiteral("KEEP")));
    shot(wizard, "paths_verify_3_keep");

    // The same samples judge a calibration gone stale (a part magnetised: 4 uT more hard iron
    // across the horizontal field, ~10 deg of heading at H = 22 uT) and a unit that holds none.
    magcal::Calibration stale = *c.stored;
    stale.hardIron += Eigen::Vector3d(4.0, 0.0, 0.0);
    const auto staleCheck =
        checkStoredCalibration(stale, st.raw, c.fresh, kField.dipDeg, StoredCalibrationLimits{});
    qInfo("stale: %s, heading difference %.2f deg", verdictName(staleCheck.verdict),
          staleCheck.headingDifferenceDeg);
    QCOMPARE(int(staleCheck.verdict), int(StoredVerdict::Recalibrate));
    QCOMPARE(int(checkStoredCalibration(std::nullopt, st.raw, c.fresh, kField.dipDeg).verdict),
             int(StoredVerdict::Recalibrate));
    clickNext(wizard);

    QCOMPARE(wizard.currentId(), int(CalibrationWizard::Finish));
    auto* finish = qobject_cast<FinishPage*>(wizard.currentPage());
    const QStringList files = finish->saveAll(magcal::test::outputDir());
    QCOMPARE(files.size(), 4);  // session and report: no calibration file
    const QString html = readText(files[1]);
    QVERIFY(html.contains(QStringLiteral("Verdict: KEEP")));
    const auto json = nlohmann::json::parse(readText(files[3]).toStdString());
    QCOMPARE(QString::fromStdString(json.at("verification").at("verdict").get<std::string>()),
             QStringLiteral("keep"));
    QVERIFY(!json.at("verification").at("written").get<bool>());
    QVERIFY(!json.contains("write"));
    shot(wizard, "paths_verify_4_finish");
    // Nothing was written: the flash still holds the calibration from before, same generation.
    QCOMPARE(magcal::sim::FlashStore(flash.toStdString()).state().active.generation, generation);
    QVERIFY(!st.writeResult);
  }
};

MAGCAL_GUI_TEST_MAIN(WizardPathsTest)
#include "ui_wizard_paths_test.moc"
