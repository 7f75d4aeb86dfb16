// The workstation on a full disk (issue 12 item 3): a live recording whose file cannot grow stops
// with a non-modal message naming the file and the reason, keeps streaming and everything shown,
// leaves a file that reads back to its last complete record, and "Record to another file..."
// goes on into a good file; File > Save session onto a file that cannot be written shows a
// dialog naming file and reason, leaves nothing behind, and "Save to another file..." saves.
//
// "Cannot grow" is RLIMIT_FSIZE on this process (SIGXFSZ ignored, so write(2) fails with EFBIG
// instead of killing the process), set only around the write under test: it needs neither root
// nor a mount, and the code paths are those of ENOSPC (a write(2) that fails part-way).
#include <signal.h>
#include <sys/resource.h>

#include <QDir>
#include <QFile>
#include <QFileDialog>
#include <QLineEdit>
#include <QMessageBox>
#include <QPushButton>
#include <QtTest>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <functional>

#include "ui/device_session.h"
#include "ui/live_dashboard.h"
#include "ui/main_window.h"
#include "ui/point_cloud_view.h"
#include "ui/recording_summary.h"
#include "ui/session_file.h"
#include "ui_full_disk_support.h"
#include "ui_test_support.h"

using namespace magcal::ui;
using magcal::test::buttonWithText;
using magcal::test::chooseFile;
using magcal::test::clickInBox;
using magcal::test::FileSizeLimit;
using magcal::test::ModalScript;
using magcal::test::visibleBox;

namespace {

// Small enough that the 1.1 kHz of both simulated streams fill it in well under a second (and
// smaller than the session below), large enough to hold many complete records.
constexpr rlim_t kFileLimitBytes = 16 * 1024;
constexpr int kSessionSamples = 1000;  // ~50 bytes each in the session file: 3 x the limit

}  // namespace

class FullDiskTest : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() {
    // The file-size signal would kill the process; ignored, the write fails with EFBIG.
    signal(SIGXFSZ, SIG_IGN);
    // Qt's own file dialog (no desktop's), so the script can fill it in.
    QCoreApplication::setAttribute(Qt::AA_DontUseNativeDialogs);
  }

  void liveRecordingOntoAFullDiskStopsWithAMessageAndRecordsElsewhere() {
    const QString dir = magcal::test::outputDir();
    const QString full = dir + QStringLiteral("/full_disk_test.magrec");
    const QString good = dir + QStringLiteral("/full_disk_test_elsewhere.magrec");
    QFile::remove(full);
    QFile::remove(good);
    MainWindow window(magcal::test::demoOptions(1000.0));  // fills the limit quickly
    QVERIFY(magcal::test::showAndWaitExposed(window, {1500, 900}));
    LiveDashboard* dash = window.dashboard();
    DeviceSession* session = window.session();
    QTRY_VERIFY_WITH_TIMEOUT(
        session->isStreaming(DeviceRole::Ahrs) && session->isStreaming(DeviceRole::Reference),
        10000);

    QMessageBox* box = nullptr;
    {
      FileSizeLimit limit(kFileLimitBytes);
      QVERIFY(limit.ok());
      dash->startRecording(full);
      QVERIFY(session->recording());
      QTRY_VERIFY_WITH_TIMEOUT((box = visibleBox(QStringLiteral("Recording stopped"))), 15000);
    }
    const QString message = box->text();
    QVERIFY2(message.contains(full), qPrintable(message));
    QVERIFY2(message.contains(QString::fromLocal8Bit(std::strerror(EFBIG))), qPrintable(message));
    QVERIFY(!box->isModal());  // streaming and the views go on while it is up
    QVERIFY(!session->recording());
    QVERIFY2(dash->recordStatusText().contains(QStringLiteral("Recording stopped")),
             qPrintable(dash->recordStatusText()));

    // Nothing shown is lost and live mode goes on.
    const std::size_t ahrsAtFailure = dash->ahrsSamples();
    const std::size_t cloudAtFailure = dash->view()->pointCount();
    QVERIFY(ahrsAtFailure > 0);
    QVERIFY(cloudAtFailure > 0);
    QTRY_VERIFY_WITH_TIMEOUT(dash->ahrsSamples() > ahrsAtFailure + 50, 5000);
    QVERIFY(dash->view()->pointCount() > cloudAtFailure);
    QVERIFY(session->isStreaming(DeviceRole::Ahrs) && session->isStreaming(DeviceRole::Reference));

    // The file stops at its last complete record and reads back.
    const qint64 size = QFileInfo(full).size();
    QVERIFY2(size > 0 && size <= static_cast<qint64>(kFileLimitBytes),
             qPrintable(QString::number(size)));
    QVERIFY2(message.contains(QStringLiteral("keeps %1 bytes").arg(size)), qPrintable(message));
    const RecordingSummary partial = summarizeRecording(full.toStdString());
    QCOMPARE(partial.truncatedTail, std::size_t(0));
    QCOMPARE(partial.ports.size(), std::size_t(2));
    QVERIFY(partial.ports[0].samples > 0);
    QVERIFY(partial.ports[1].samples > 0);

    // "Record to another file..." asks for a file and records into it.
    ModalScript script({chooseFile(good)});
    QAbstractButton* elsewhere = buttonWithText(box, QStringLiteral("Record to another file..."));
    QVERIFY(elsewhere);
    elsewhere->click();
    QTRY_VERIFY_WITH_TIMEOUT(session->recording(), 10000);
    QCOMPARE(session->recordingPath(), good);
    QTest::qWait(1500);
    dash->stopRecording();
    const RecordingSummary rest = summarizeRecording(good.toStdString());
    QCOMPARE(rest.truncatedTail, std::size_t(0));
    QVERIFY(rest.ports[0].samples >= 100);   // 1.5 s at 100 Hz, less start-up
    QVERIFY(rest.ports[1].samples >= 1000);  // at 1 kHz
    QVERIFY(QFileInfo(good).size() > static_cast<qint64>(kFileLimitBytes));
  }

  void savingASessionOntoAFullDiskLeavesNothingAndSavesElsewhere() {
    const QString dir = magcal::test::outputDir() + QStringLiteral("/full_disk_session");
    QDir(dir).removeRecursively();
    QVERIFY(QDir().mkpath(dir));
    const QString full = dir + QStringLiteral("/session_on_full_disk.json");
    const QString good = dir + QStringLiteral("/session_elsewhere.json");
    // A session with samples in it (the one a wizard would have collected), opened.
    const QString opened = magcal::test::outputDir() + QStringLiteral("/full_disk_opened.json");
    SessionFile session;
    session.createdUtc = session.dateUtc = "2026-01-01T00:00:00Z";
    for (int i = 0; i < kSessionSamples; ++i) {
      const double a = 0.1 * i, b = 0.037 * i;
      session.raw.push_back(Eigen::Vector3d(40 * std::cos(a) * std::cos(b),
                                            40 * std::sin(a) * std::cos(b), 40 * std::sin(b)));
      session.acc.push_back(Eigen::Vector3d(0, 0, 9.81));
    }
    writeSessionFile(opened.toStdString(), session);
    MainWindow window;
    QVERIFY(magcal::test::showAndWaitExposed(window, {1200, 800}));
    window.openSession(opened);

    QString failure;
    ModalScript script({chooseFile(full),
                        clickInBox(QStringLiteral("Save to another file..."), &failure),
                        chooseFile(good)});
    {
      FileSizeLimit limit(kFileLimitBytes);
      QVERIFY(limit.ok());
      // The limit is lifted once the failed save's dialog is answered: the good file must fit.
      QTimer lift;
      connect(&lift, &QTimer::timeout, this, [&] {
        if (script.done() >= 2) limit.lift();
      });
      lift.start(20);
      window.saveSessionFile();  // returns when the script has answered every dialog
    }
    QCOMPARE(script.done(), std::size_t(3));
    QVERIFY2(failure.contains(full), qPrintable(failure));
    QVERIFY2(failure.contains(QString::fromLocal8Bit(std::strerror(EFBIG))), qPrintable(failure));
    // Nothing half-written: neither the target nor a temporary file beside it.
    const QStringList left = QDir(dir).entryList(QDir::Files | QDir::Hidden);
    QCOMPARE(left, QStringList{QStringLiteral("session_elsewhere.json")});
    const SessionFile saved = readSessionFile(good.toStdString());
    QCOMPARE(saved.raw.size(), session.raw.size());
    QVERIFY(QFileInfo(good).size() > static_cast<qint64>(kFileLimitBytes));
  }
};

MAGCAL_GUI_TEST_MAIN(FullDiskTest)
#include "ui_full_disk_test.moc"
