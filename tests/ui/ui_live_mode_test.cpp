// Live mode for a few seconds on the simulated devices: both streams arrive at their rate, the
// cloud grows, heading error is paired and binned, and a calibration applied to the dashboard
// brings |B| onto the expected field.
#include <QtTest>

#include "core/calibration/fit.h"
#include "ui/device_session.h"
#include "ui/live_dashboard.h"
#include "ui/main_window.h"
#include "ui/point_cloud_view.h"
#include "ui/sample_math.h"
#include "ui_test_support.h"

using namespace magcal::ui;

class LiveModeTest : public QObject {
  Q_OBJECT
 private slots:
  void streamsForSecondsWithStatistics() {
    MainWindowOptions options;
    options.demo = true;
    MainWindow window(options);
    window.resize(1500, 900);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    // Gather the raw field while live, fit it with the core fitter, apply it to the dashboard.
    std::vector<Eigen::Vector3d> raw;
    std::vector<magcal::Sample> latest;
    connect(window.session(), &DeviceSession::samplesArrived, this,
            [&](DeviceRole role, const std::vector<magcal::Sample>& samples) {
              if (role != DeviceRole::Ahrs) return;
              for (const auto& s : samples)
                if (s.mag) raw.push_back(*s.mag);
              latest = samples;
            });
    QTest::qWait(6000);
    const LinkStatus ahrs = window.session()->status(DeviceRole::Ahrs);
    const LinkStatus ref = window.session()->status(DeviceRole::Reference);
    qInfo("after 6 s: AHRS %.1f Hz %llu samples, reference %.1f Hz %llu samples, %zu paired",
          ahrs.rateHz, static_cast<unsigned long long>(ahrs.samples), ref.rateHz,
          static_cast<unsigned long long>(ref.samples), window.dashboard()->pairedSamples());
    QVERIFY(ahrs.rateHz > 80 && ahrs.rateHz < 120);  // the simulator streams at 100 Hz
    QVERIFY(ref.rateHz > 80 && ref.rateHz < 120);
    QVERIFY(ahrs.samples > 400);
    QCOMPARE(ahrs.checksumErrors, 0ull);
    QVERIFY(window.dashboard()->pairedSamples() > 200);
    QVERIFY(window.dashboard()->view()->pointCount() >= raw.size() * 9 / 10);
    QVERIFY(window.dashboard()->statistics().windowStats().count > 100);

    // Six seconds cover only part of the sphere, so the test checks what the dashboard applies
    // on the samples the fit saw: calibrated |B| lies on the fitted sphere.
    magcal::FitOptions fitOptions;
    fitOptions.model = magcal::FitModel::Sphere;
    const auto fit = magcal::fitCalibration(raw, fitOptions);
    window.dashboard()->setCalibration(fit.calibration, QStringLiteral("fitted in the test"));
    QTest::qWait(1000);
    QVERIFY(!latest.empty());
    double meanAbs = 0;
    for (const auto& m : raw) {
      magcal::Sample s;
      s.mag = m;
      meanAbs += std::abs(*fieldMagnitude(s, window.dashboard()->calibration()) -
                          fit.calibration.fieldStrength);
    }
    meanAbs /= raw.size();
    qInfo("calibrated |B|: mean deviation %.3f uT from R = %.2f uT", meanAbs,
          fit.calibration.fieldStrength);
    QVERIFY2(meanAbs < 0.05 * fit.calibration.fieldStrength, qPrintable(QString::number(meanAbs)));
    magcal::test::saveScreenshot(&window, QStringLiteral("live_mode"));
  }
};

MAGCAL_GUI_TEST_MAIN(LiveModeTest)
#include "ui_live_mode_test.moc"
