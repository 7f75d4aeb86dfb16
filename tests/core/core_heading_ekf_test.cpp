// The attitude EKF: on BROAD's undisturbed slow-rotation trial against the optical reference it
// must beat the dataset's Madgwick figure (1.6 deg heading RMSE); on a simulated walk its tilt and
// gyro bias must be close to the truth despite step and turn accelerations.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/heading/angles.h"
#include "core/heading/attitude_ekf.h"
#include "core/heading/frames.h"
#include "core/io/table.h"
#include "core/simulation/walk_scenario.h"

using namespace magcal;
using namespace magcal::heading;

namespace {

struct Broad {
  std::vector<double> t;
  std::vector<Eigen::Vector3d> mag, acc, gyr;
  std::vector<Eigen::Quaterniond> ref;  // sensor (z up) to ENU
  std::vector<bool> evaluate;
};

Broad readBroad(const std::string& name) {
  const std::string path = std::string(MAGCAL_TEST_DATA_DIR) + "/broad/" + name;
  const io::Table table = io::parseTable(io::readTextFile(path), path, true);
  Broad b;
  auto col = [&](const char* c) {
    const int i = table.column(c);
    EXPECT_GE(i, 0) << c;
    return i;
  };
  const int t = col("t_s"), mx = col("mag_x"), ax = col("acc_x"), gx = col("gyr_x"),
            qw = col("opt_qw"), mv = col("movement");
  auto num = [](const std::string& s) { return s == "nan" ? NAN : std::stod(s); };
  // BROAD's sensor frame has z up: negate y and z to get FRD.
  const Eigen::Vector3d flip(1, -1, -1);
  for (const auto& row : table.rows) {
    auto v3 = [&](int c) -> Eigen::Vector3d {
      return Eigen::Vector3d(num(row.cells[c]), num(row.cells[c + 1]), num(row.cells[c + 2]))
          .cwiseProduct(flip);
    };
    b.t.push_back(num(row.cells[t]));
    b.mag.push_back(v3(mx));
    b.acc.push_back(v3(ax));
    b.gyr.push_back(v3(gx));
    b.ref.emplace_back(num(row.cells[qw]), num(row.cells[qw + 1]), num(row.cells[qw + 2]),
                       num(row.cells[qw + 3]));
    b.evaluate.push_back(num(row.cells[mv]) == 1.0);
  }
  return b;
}

// BROAD's heading error: the rotation about the vertical of estimate * reference^-1 (valid at
// any attitude), with the constant offset between the optical and magnetic frames removed.
double headingRmse(const Broad& b, const EkfTrack& track, double* maxAbs) {
  std::vector<double> e;
  for (std::size_t i = 0; i < b.t.size(); ++i) {
    if (!b.evaluate[i] || !b.ref[i].coeffs().allFinite()) continue;
    const Eigen::Quaterniond est(worldToNed(WorldFrame::kEnu).transpose() *
                                 track.attitude[i].toRotationMatrix() * bodyToFrd(BodyFrame::kFlu));
    const Eigen::Quaterniond d = est * b.ref[i].normalized().conjugate();
    e.push_back(wrap180(2 * std::atan2(d.z(), d.w()) * kDegPerRad));
  }
  const double offset = wrap180(circularMeanDeg(e));
  double sq = 0;
  *maxAbs = 0;
  for (double x : e) {
    const double y = wrap180(x - offset);
    sq += y * y;
    *maxAbs = std::max(*maxAbs, std::abs(y));
  }
  return std::sqrt(sq / double(e.size()));
}

}  // namespace

TEST(AttitudeEkf, BeatsMadgwickOnBroadUndisturbedSlowRotation) {
  const Broad b = readBroad("01_undisturbed_slow_rotation_A_28p57Hz.csv");
  ASSERT_GT(b.t.size(), 5000u);
  double maxAbs = 0;
  const EkfTrack forward = runEkf(b.t, b.gyr, b.acc, b.mag, EkfOptions{});
  const double rmse = headingRmse(b, forward, &maxAbs);
  std::printf("BROAD 01 EKF heading RMSE %.3f deg (max %.3f), field rejected %d samples\n", rmse,
              maxAbs, forward.magRejected);
  EXPECT_LT(rmse, 1.6);  // the dataset's Madgwick figure for slow trials
  EkfOptions smooth;
  smooth.smooth = true;
  const double smoothed = headingRmse(b, runEkf(b.t, b.gyr, b.acc, b.mag, smooth), &maxAbs);
  std::printf("BROAD 01 two-filter smoother heading RMSE %.3f deg (max %.3f)\n", smoothed, maxAbs);
  EXPECT_LT(smoothed, rmse);
}

// The default noise settings were chosen on trial 01; trial 04 (same sensor, rotation with five
// rests) played no part in that choice, so it is the held-out check of those settings.
TEST(AttitudeEkf, BeatsMadgwickOnHeldOutBroadTrialWithBreaks) {
  const Broad b = readBroad("04_undisturbed_slow_rotation_with_breaks_A_28p57Hz.csv");
  ASSERT_GT(b.t.size(), 5000u);
  double maxAbs = 0;
  const double rmse = headingRmse(b, runEkf(b.t, b.gyr, b.acc, b.mag, EkfOptions{}), &maxAbs);
  std::printf("BROAD 04 (held out) EKF heading RMSE %.3f deg (max %.3f)\n", rmse, maxAbs);
  EXPECT_LT(rmse, 1.6);  // the dataset's Madgwick figure for slow trials
}

TEST(AttitudeEkf, RejectsTheFieldOfAnAttachedMagnet) {
  // Trial 32: a magnet 1 cm from the IMU from ~35 s to ~98 s. The filter must notice.
  const Broad b = readBroad("32_disturbed_attached_magnet_1cm_28p57Hz.csv");
  AttitudeEkf ekf;
  int rejectedWithMagnet = 0, withMagnet = 0, rejectedClean = 0, clean = 0;
  for (std::size_t i = 0; i < b.t.size(); ++i) {
    const EkfStep s = ekf.update(i ? b.t[i] - b.t[i - 1] : 0.0, b.gyr[i], b.acc[i], b.mag[i]);
    if (b.t[i] > 40 && b.t[i] < 89) withMagnet++, rejectedWithMagnet += s.magRejected;
    if (b.t[i] > 5 && b.t[i] < 30) clean++, rejectedClean += s.magRejected;
  }
  EXPECT_GT(rejectedWithMagnet, 0.95 * withMagnet);
  EXPECT_LT(rejectedClean, 0.2 * clean);
}

TEST(AttitudeEkf, WalkTiltAndGyroBiasStayCloseToTruth) {
  sim::WalkOptions w;
  w.durationS = 200;
  const sim::HeadingScenario s = sim::simulateWalk(w);
  std::vector<Eigen::Vector3d> field;
  for (const auto& m : s.mag) field.push_back(s.calibration.apply(m));
  EkfOptions o = EkfOptions::walking();
  AttitudeEkf ekf(o);
  double sq = 0;
  int n = 0;
  for (std::size_t i = 0; i < s.t.size(); ++i) {
    if (i == 0) ekf.initialize(s.acc[0], field[0]);
    ekf.update(i ? s.t[i] - s.t[i - 1] : 0.0, s.gyr[i], s.acc[i], field[i]);
    if (s.t[i] < 30) continue;
    const Tilt t = ekf.tilt();
    const double er = t.rollRad * kDegPerRad - s.trueRollDeg[i];
    const double ep = t.pitchRad * kDegPerRad - s.truePitchDeg[i];
    sq += er * er + ep * ep;
    ++n;
  }
  const double tiltRms = std::sqrt(sq / (2.0 * n));
  std::printf("walk: EKF tilt RMS %.3f deg, gyro bias error %.4f rad/s\n", tiltRms,
              (ekf.gyroBias() - w.noise.gyroBias).norm());
  EXPECT_LT(tiltRms, 0.3);  // an accelerometer-only tilt is off by degrees here
  EXPECT_LT((ekf.gyroBias() - w.noise.gyroBias).norm(), 0.003);

  o.smooth = true;
  const EkfTrack smoothed = runEkf(s.t, s.gyr, s.acc, field, o);
  double sqs = 0, sqAcc = 0;
  int m = 0;
  for (std::size_t i = 0; i < s.t.size(); ++i) {
    const double er = smoothed.tilt[i].rollRad * kDegPerRad - s.trueRollDeg[i];
    sqs += er * er;
    const double ea = tiltFromAccelerometer(s.acc[i]).rollRad * kDegPerRad - s.trueRollDeg[i];
    sqAcc += ea * ea;
    ++m;
  }
  std::printf("walk: smoothed roll RMS %.3f deg, accelerometer-only roll RMS %.3f deg\n",
              std::sqrt(sqs / m), std::sqrt(sqAcc / m));
  EXPECT_LT(std::sqrt(sqs / m), 0.15);
  EXPECT_GT(std::sqrt(sqAcc / m), 1.0);
}
