// Tools > History...: a SQLite history filled through core/history with one device whose hard
// iron drifts, and another device; the view is opened from the menu with mouse clicks, the
// device chosen, the table and the drift series checked against what was recorded, and a
// rollback written into the simulated AHRS, read back from it, and recorded as a new record.
#include <QComboBox>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QPushButton>
#include <QTableWidget>
#include <QtCharts/QChartView>
#include <QtCharts/QXYSeries>
#include <QtTest>

#include "core/history/history_store.h"
#include "ui/device_link.h"
#include "ui/device_session.h"
#include "ui/history_recording.h"
#include "ui/history_view.h"
#include "ui/main_window.h"
#include "ui/session_file.h"
#include "ui/wizard/wizard_state.h"
#include "ui_test_support.h"

using namespace magcal;
using namespace magcal::ui;

namespace {

// The simulated AHRS of the demo rig reports this identity (device/simulator/simulated_ahrs.cpp),
// so the rollback record lands on the same device as the records below.
const std::string kSerial = "SIM-1";
const std::string kModel = "magcal-sim micro-AHRS";
constexpr int kRecords = 6;

// Hard iron drifting by a known step per record (a magnet moving closer over six weeks).
Eigen::Vector3d hardIronOf(int i) { return {10.0 + 0.75 * i, -4.0 - 0.25 * i, 30.0 + 0.5 * i}; }
double fieldOf(int i) { return 48.0 + 0.1 * i; }
double predictedHeadingOf(int i) { return 0.4 + 0.05 * i; }

history::HistoryRecord recordFor(const std::string& serial, int i) {
  history::HistoryRecord r;
  r.recordedUtc = QDateTime(QDate(2026, 11, 2).addDays(7 * i), QTime(9, 30), Qt::UTC)
                      .toString(Qt::ISODate)
                      .toStdString();
  r.kind = "wizard";
  r.station = "bench-2";
  r.operatorName = "Ada";
  r.device = {kModel, serial, "sim 1.0", "mahrs"};
  auto& f = r.calibration;
  f.fit.calibration.hardIron = hardIronOf(i);
  f.fit.calibration.softIron << 1.02, 0.01, -0.02, 0.01, 0.98, 0.03, -0.02, 0.03, 1.005;
  f.fit.calibration.fieldStrength = fieldOf(i);
  f.fit.calibration.unit = "uT";
  f.outputUnit = "uT";
  f.fit.verdict.pass = true;
  f.fit.sampleCount = 400;
  f.fit.residualRms = 0.2;
  f.fit.residualRmsPercent = 0.4;
  f.fit.predictedHeadingErrorDeg = predictedHeadingOf(i);
  f.fit.coverage.fraction = 0.9;
  f.provenance.createdUtc = r.recordedUtc;
  f.provenance.software = "ui_history_test";
  f.provenance.inputFile = "magcal-workstation session";
  f.provenance.inputSha256 = std::string(64, 'b');
  r.validation = history::validationOf(f.fit);
  if (i % 2 == 0) r.validation.headingRmsDeg = 0.6 + 0.1 * i;  // every other run had a reference
  r.writeBack = "verified";
  return r;
}

}  // namespace

class HistoryTest : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() {
    database_ = QDir(magcal::test::outputDir()).filePath(QStringLiteral("ui_history.sqlite"));
    QFile::remove(database_);
    auto store = history::HistoryStore::open(database_.toStdString(), true);
    for (int i = 0; i < kRecords; ++i) store.add(recordFor(kSerial, i));
    for (int i = 0; i < 2; ++i) store.add(recordFor("OTHER-7", i));  // must not show
    setHistoryDatabase(database_);
  }

  void showsTableAndDriftOfOneDeviceAndRollsBack() {
    // The simulated AHRS is connected: rollback writes to it.
    MainWindow window(magcal::test::demoOptions());
    QVERIFY(magcal::test::showAndWaitExposed(window, {1400, 900}));
    magcal::test::clickMenu(window, window.tr("Tools"), window.tr("History..."));
    QTRY_VERIFY(window.historyView() && window.historyView()->isVisible());
    HistoryView* view = window.historyView();
    QVERIFY(QTest::qWaitForWindowExposed(view));

    // Choose the device in the box with the keyboard, as a person would.
    QComboBox* box = view->deviceBox();
    QCOMPARE(box->count(), 2);
    const int index = box->findData(QString::fromStdString(kSerial));
    QVERIFY(index >= 0);
    box->setFocus();
    box->setCurrentIndex(index == 0 ? 1 : 0);
    QTest::keyClick(box, index == 0 ? Qt::Key_Up : Qt::Key_Down);
    QCOMPARE(box->currentData().toString(), QString::fromStdString(kSerial));

    QCOMPARE(view->table()->rowCount(), kRecords);
    QCOMPARE(view->table()->item(0, 0)->text(), QStringLiteral("2026-11-02T09:30:00Z"));
    QCOMPARE(view->table()->item(kRecords - 1, 4)->text(), QString::fromStdString(kModel));
    const char* axes[] = {"hard iron x", "hard iron y", "hard iron z"};
    for (int axis = 0; axis < 3; ++axis) {
      auto* s = view->series(HistoryView::tr(axes[axis]));
      QVERIFY(s);
      QCOMPARE(s->count(), kRecords);
      for (int i = 0; i < kRecords; ++i) QCOMPARE(s->at(i).y(), hardIronOf(i)(axis));
    }
    auto* field = view->series(HistoryView::tr("|B|"));
    auto* predicted = view->series(HistoryView::tr("predicted error"));
    auto* headingRms = view->series(HistoryView::tr("RMS against reference"));
    QVERIFY(field && predicted && headingRms);
    QCOMPARE(field->count(), kRecords);
    QCOMPARE(predicted->count(), kRecords);
    QCOMPARE(headingRms->count(), (kRecords + 1) / 2);  // only the runs with a reference
    for (int i = 0; i < kRecords; ++i) {
      QCOMPARE(field->at(i).y(), fieldOf(i));
      QCOMPARE(predicted->at(i).y(), predictedHeadingOf(i));
      // x is the record's time: one week apart.
      if (i > 0) QCOMPARE(field->at(i).x() - field->at(i - 1).x(), 7 * 24 * 3600 * 1000.0);
    }
    magcal::test::saveScreenshot(view, QStringLiteral("history_drift"));
    magcal::test::saveScreenshot(view->driftView(), QStringLiteral("history_drift_chart"));

    // Roll back to the second record: write into the simulated AHRS, confirm, read back.
    QVERIFY(!view->rollbackButton()->isEnabled());  // nothing selected yet
    const int row = 1;
    const QRect cell = view->table()->visualItemRect(view->table()->item(row, 0));
    QTest::mouseClick(view->table()->viewport(), Qt::LeftButton, {}, cell.center());
    QTRY_VERIFY(view->rollbackButton()->isEnabled());
    QSignalSpy finished(view, &HistoryView::rollbackFinished);
    QTimer::singleShot(300, [] {
      auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
      if (box) QTest::mouseClick(box->button(QMessageBox::Yes), Qt::LeftButton);
    });
    QTest::mouseClick(view->rollbackButton(), Qt::LeftButton);
    QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, 30000);
    QVERIFY2(finished.first().first().toBool(), qPrintable(view->statusText()));

    std::string why;
    const auto held = window.session()->link(DeviceRole::Ahrs)->readCalibration(why);
    QVERIFY2(held, why.c_str());
    QVERIFY((held->hardIron - hardIronOf(row)).norm() < 1e-4);
    QVERIFY(std::abs(held->fieldStrength - fieldOf(row)) < 1e-4);

    // The rollback is a new record of the same device, pointing at the one restored.
    QCOMPARE(view->table()->rowCount(), kRecords + 1);
    auto store = history::HistoryStore::open(database_.toStdString(), false);
    const auto records = store.list(kSerial);
    QCOMPARE(static_cast<int>(records.size()), kRecords + 1);
    const auto& rollback = records.back();
    QCOMPARE(QString::fromStdString(rollback.kind), QStringLiteral("rollback"));
    QVERIFY(rollback.rollbackOf && *rollback.rollbackOf == records[row].id);
    QCOMPARE(QString::fromStdString(rollback.writeBack), QStringLiteral("verified"));
    QVERIFY((rollback.calibration.fit.calibration.hardIron - hardIronOf(row)).norm() < 1e-12);
    QCOMPARE(view->series(HistoryView::tr("hard iron x"))->count(), kRecords + 1);
    magcal::test::saveScreenshot(view, QStringLiteral("history_after_rollback"));
  }

  // The Finish page's record of a wizard run (ui/history_recording.h), checked field by field in
  // a database of its own; the identity comes from the mahrs write-back's steps.
  void wizardRunIsRecordedWithTheWrittenDevice() {
    WizardState st;
    FitResult fit;
    fit.calibration.hardIron = Eigen::Vector3d(4.5, -2.25, 17.0);
    fit.calibration.fieldStrength = 49.5;
    fit.calibration.unit = "uT";
    fit.verdict.pass = true;
    fit.residualRms = 0.31;
    fit.predictedHeadingErrorDeg = 0.7;
    st.fit = fit;
    device::WriteResult written;
    written.steps = {"device magcal-sim micro-AHRS serial SIM-9 firmware sim 1.0, protocol 1",
                     "staged generation 3", "committed"};
    st.writeResult = written;
    SessionFile session = sessionFromWizard(st);
    session.operatorName = "Lin";
    session.dateUtc = "2026-12-17T01:02:03Z";
    session.ahrs.protocol = "mahrs";
    const QString db =
        QDir(magcal::test::outputDir()).filePath(QStringLiteral("ui_history_wizard.sqlite"));
    QFile::remove(db);
    setHistoryDatabase(db);
    const QString line = recordWizardRun(st, session, QStringLiteral("/reports/run-report.pdf"));
    setHistoryDatabase(database_);
    QVERIFY2(line.contains(QStringLiteral("record 1")), qPrintable(line));
    auto store = history::HistoryStore::open(db.toStdString(), false);
    const auto records = store.list("SIM-9");
    QCOMPARE(static_cast<int>(records.size()), 1);
    const auto& r = records.front();
    QCOMPARE(QString::fromStdString(r.kind), QStringLiteral("wizard"));
    QCOMPARE(QString::fromStdString(r.recordedUtc), QStringLiteral("2026-12-17T01:02:03Z"));
    QCOMPARE(QString::fromStdString(r.operatorName), QStringLiteral("Lin"));
    QCOMPARE(QString::fromStdString(r.device.model), QStringLiteral("magcal-sim micro-AHRS"));
    QCOMPARE(QString::fromStdString(r.device.firmware), QStringLiteral("sim 1.0"));
    QCOMPARE(QString::fromStdString(r.device.protocol), QStringLiteral("mahrs"));
    QCOMPARE(QString::fromStdString(r.writeBack), QStringLiteral("verified"));
    QVERIFY(QString::fromStdString(r.writeBackTrace).contains(QStringLiteral("committed")));
    QCOMPARE(QString::fromStdString(r.report), QStringLiteral("/reports/run-report.pdf"));
    QCOMPARE(r.calibration.fit.calibration.hardIron, fit.calibration.hardIron);
    QCOMPARE(r.validation.residualRms, 0.31);
    QVERIFY(r.validation.pass);
    QVERIFY(!r.validation.headingRmsDeg);  // no reference heading validation in this run
  }

 private:
  QString database_;
};

MAGCAL_GUI_TEST_MAIN(HistoryTest)
#include "ui_history_test.moc"
