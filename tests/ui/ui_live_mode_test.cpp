// Live mode for a few seconds on the simulated devices: both streams arrive at their rate, the
// cloud grows, heading error is paired and binned, and a calibration applied to the dashboard
// brings |B| onto the expected field. Also the 3-D view's axes grid, which keeps the axes from
// being rebuilt every frame while the cloud grows.
#include <QtTest>
#include <random>

#include "core/calibration/fit.h"
#include "ui/axes_grid.h"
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
    MainWindow window(magcal::test::demoOptions());
    QVERIFY(magcal::test::showAndWaitExposed(window, {1500, 900}));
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

  void niceStepsFollowTheOneTwoFiveLadder() {
    QCOMPARE(niceStepAtLeast(0.3), 0.5);
    QCOMPARE(niceStepAtLeast(1.0), 1.0);
    QCOMPARE(niceStepAtLeast(1.2), 2.0);
    QCOMPARE(niceStepAtLeast(4.0), 5.0);
    QCOMPARE(niceStepAtLeast(7.0), 10.0);
    QCOMPARE(niceStepAtLeast(250.0), 500.0);
  }

  // A cloud growing as a hand turns the unit (a random walk over the sphere, offset by hard iron):
  // the snapped axes always hold the cloud, reach at most a quarter span past it, and move only
  // while the cloud's extent still grows.
  void axesBoundsSnapToAGridThatRarelyMoves() {
    std::mt19937 rng(7);
    std::normal_distribution<double> turn(0.0, 0.03);
    const Eigen::Vector3d hardIron(12.0, -31.0, 4.5);
    Eigen::Vector3d direction = Eigen::Vector3d::UnitX();
    Bounds cloud = {HUGE_VAL, -HUGE_VAL, HUGE_VAL, -HUGE_VAL, HUGE_VAL, -HUGE_VAL};
    Bounds shown{};
    int changes = 0, changesInSecondHalf = 0, exactChanges = 0;
    constexpr int kSamples = 30000;  // five minutes at 100 Hz
    for (int i = 0; i < kSamples; ++i) {
      direction = (direction + Eigen::Vector3d(turn(rng), turn(rng), turn(rng))).normalized();
      const Eigen::Vector3d p = hardIron + 48.0 * direction;
      const Bounds before = cloud;
      for (int a = 0; a < 3; ++a) {
        cloud[2 * a] = std::min(cloud[2 * a], p[a]);
        cloud[2 * a + 1] = std::max(cloud[2 * a + 1], p[a]);
      }
      exactChanges += cloud != before;
      const Bounds snapped = snappedAxesBounds(cloud);
      if (snapped != shown) {
        ++changes;
        if (i >= kSamples / 2) ++changesInSecondHalf;
        shown = snapped;
      }
      const double span = std::max({cloud[1] - cloud[0], cloud[3] - cloud[2], cloud[5] - cloud[4]});
      for (int a = 0; a < 3; ++a) {
        QVERIFY(shown[2 * a] <= cloud[2 * a] && cloud[2 * a] - shown[2 * a] <= 0.25 * span);
        QVERIFY(shown[2 * a + 1] >= cloud[2 * a + 1] &&
                shown[2 * a + 1] - cloud[2 * a + 1] <= 0.25 * span);
      }
    }
    qInfo("axes moved %d times over %d samples (%d in the second half); exact bounds: %d", changes,
          kSamples, changesInSecondHalf, exactChanges);
    // Exact bounds move on every new extreme; the grid a few dozen times, and not at all once the
    // sphere is covered.
    QVERIFY2(changes <= 60 && 5 * changes < exactChanges, qPrintable(QString::number(changes)));
    QCOMPARE(changesInSecondHalf, 0);
  }
};

MAGCAL_GUI_TEST_MAIN(LiveModeTest)
#include "ui_live_mode_test.moc"
