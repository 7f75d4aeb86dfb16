// Live mode Record and Replay: a few seconds of both simulated devices are recorded raw (crash-safe
// device/recording), then played back into the dashboard faster than real time. The replay must
// deliver exactly the samples the file holds, which match what the dashboard counted while
// recording, and give the same heading-error statistics.
#include <QDir>
#include <QFile>
#include <QtTest>
#include <cmath>

#include "core/heading/angles.h"
#include "ui/device_session.h"
#include "ui/heading_pairing.h"
#include "ui/live_dashboard.h"
#include "ui/main_window.h"
#include "ui/recording_summary.h"
#include "ui_test_support.h"

using namespace magcal::ui;

class LiveRecordTest : public QObject {
  Q_OBJECT
 private slots:
  // The pairing behind the live statistics: by time stamp, whatever order the batches come in,
  // interpolated across north, and never across a gap in the reference.
  void pairingIsByTimeNotByArrival() {
    HeadingPairing pairing(0.1);
    // Reference turns at 100 deg/s through north: 350 deg at t = 0, 10 deg at t = 0.2.
    auto ref = [](double t) { return std::fmod(350.0 + 100.0 * t, 360.0); };
    // AHRS batch first (reads 2 deg more than the reference), reference batch after it.
    for (int i = 0; i < 20; ++i)
      pairing.addAhrs(0.005 + 0.01 * i, std::fmod(ref(0.005 + 0.01 * i) + 2.0, 360.0));
    QVERIFY(pairing.take().empty());  // nothing to compare against yet
    for (int i = 0; i <= 20; ++i) pairing.addReference(0.01 * i, ref(0.01 * i));
    const auto pairs = pairing.take();
    QCOMPARE(pairs.size(), std::size_t(20));
    for (const auto& p : pairs) {
      QVERIFY(std::abs(p.errorDeg - 2.0) < 1e-9);
      QVERIFY(std::abs(magcal::heading::wrap180(p.refDeg - ref(p.time))) < 1e-9);
    }
    // A 0.5 s hole in the reference: AHRS samples inside it are not paired.
    pairing.addAhrs(0.45, 0.0);
    pairing.addReference(0.7, ref(0.7));
    QVERIFY(pairing.take().empty());
  }

  void recordThenReplayGivesTheSameCountsAndStatistics() {
    const QString path = magcal::test::outputDir() + QStringLiteral("/live_record_test.magrec");
    QFile::remove(path);  // the recorder refuses to overwrite
    MainWindow window(magcal::test::demoOptions());
    QVERIFY(magcal::test::showAndWaitExposed(window, {1500, 900}));
    LiveDashboard* dash = window.dashboard();
    DeviceSession* session = window.session();
    QTRY_VERIFY_WITH_TIMEOUT(
        session->isStreaming(DeviceRole::Ahrs) && session->isStreaming(DeviceRole::Reference),
        10000);

    dash->startRecording(path);
    QVERIFY(session->recording());
    QTest::qWait(4000);
    QVERIFY2(dash->recordStatusText().contains(QStringLiteral("live_record_test.magrec")),
             qPrintable(dash->recordStatusText()));
    magcal::test::saveScreenshot(&window, QStringLiteral("live_recording"));
    dash->stopRecording();
    QVERIFY(!session->recording());
    const std::size_t liveAhrs = dash->ahrsSamples(), liveRef = dash->referenceSamples();
    const std::size_t livePaired = dash->pairedSamples();
    const ErrorStats liveStats = dash->statistics().windowStats();

    const RecordingSummary file = summarizeRecording(path.toStdString());
    QCOMPARE(file.ports.size(), std::size_t(2));
    QCOMPARE(file.ports[0].protocol, std::string("mahrs"));
    QCOMPARE(file.ports[1].protocol, std::string("xsens"));
    QCOMPARE(file.truncatedTail, std::size_t(0));
    qInfo(
        "recorded: live AHRS %zu ref %zu paired %zu (mean %.3f RMS %.3f deg); file AHRS %zu "
        "ref %zu over %.2f s",
        liveAhrs, liveRef, livePaired, liveStats.mean, liveStats.rms, file.ports[0].samples,
        file.ports[1].samples, file.ports[0].lastTime - file.ports[0].firstTime);
    QVERIFY(file.ports[0].samples > 300);  // 4 s at 100 Hz
    QVERIFY(file.ports[1].samples > 300);
    // The dashboard is flushed when recording starts and stops; only a chunk being decoded at
    // that very moment can fall on the other side.
    auto near = [](std::size_t a, std::size_t b) { return std::max(a, b) - std::min(a, b) <= 3; };
    QVERIFY(near(liveAhrs, file.ports[0].samples));
    QVERIFY(near(liveRef, file.ports[1].samples));
    const QString recorded = dash->recordStatusText();
    QVERIFY2(
        recorded.contains(QStringLiteral("AHRS %1 samples").arg(file.ports[0].samples)) &&
            recorded.contains(QStringLiteral("reference %1 samples").arg(file.ports[1].samples)),
        qPrintable(recorded));

    // Replay at 4x into the dashboard instead of the devices.
    dash->startReplay(path, 4.0);
    QVERIFY(session->replaying());
    QTest::qWait(500);
    QVERIFY2(dash->recordStatusText().contains(QStringLiteral("Replaying")),
             qPrintable(dash->recordStatusText()));
    // The device panels say the data comes from the file.
    QVERIFY2(session->status(DeviceRole::Ahrs)
                 .detail.contains(QStringLiteral("replay of live_record_test.magrec")),
             qPrintable(session->status(DeviceRole::Ahrs).detail));
    magcal::test::saveScreenshot(&window, QStringLiteral("live_replaying"));
    QTRY_VERIFY_WITH_TIMEOUT(session->replayFinished(), 10000);
    QTest::qWait(300);  // the last batch reaches the dashboard on the next poll
    qInfo("replayed: AHRS %zu ref %zu paired %zu (mean %.3f RMS %.3f deg): %s", dash->ahrsSamples(),
          dash->referenceSamples(), dash->pairedSamples(), dash->statistics().windowStats().mean,
          dash->statistics().windowStats().rms, qPrintable(dash->recordStatusText()));
    QCOMPARE(dash->ahrsSamples(), file.ports[0].samples);
    QCOMPARE(dash->referenceSamples(), file.ports[1].samples);
    QVERIFY(dash->recordStatusText().contains(QStringLiteral("finished")));
    // Pairing takes the latest reference heading at each AHRS sample, so a pair may shift by
    // one reference sample (10 ms of motion) between live and replay: statistics agree closely.
    const ErrorStats replayStats = dash->statistics().windowStats();
    QVERIFY(std::abs(double(dash->pairedSamples()) - double(livePaired)) < 0.05 * livePaired + 12);
    QVERIFY2(std::abs(replayStats.rms - liveStats.rms) < 0.05 * liveStats.rms + 0.3,
             qPrintable(QString::number(replayStats.rms)));
    QVERIFY2(std::abs(replayStats.mean - liveStats.mean) < 0.05 * std::abs(liveStats.mean) + 0.3,
             qPrintable(QString::number(replayStats.mean)));
    magcal::test::saveScreenshot(&window, QStringLiteral("live_replay_finished"));

    // A file that is not a recording is refused with its name.
    const QString bogus = magcal::test::outputDir() + QStringLiteral("/not_a_recording.magrec");
    {
      QFile f(bogus);
      QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
      f.write("hello\n");
    }
    bool refused = false;
    try {
      dash->startReplay(bogus, 1.0);
    } catch (const std::exception& e) {
      refused = QString::fromStdString(e.what()).contains(bogus);
    }
    QVERIFY(refused);
  }
};

MAGCAL_GUI_TEST_MAIN(LiveRecordTest)
#include "ui_live_record_test.moc"
