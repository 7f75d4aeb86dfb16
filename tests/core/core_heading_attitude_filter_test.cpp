// The robust attitude filter on synthetic data with known truth: it converges from any attitude
// within its flagged start-up time, estimates a gyro bias at rest, ignores a field that changes
// strength, and stays finite on broken samples.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <random>

#include "core/heading/angles.h"
#include "core/heading/frames.h"
#include "core/heading/robust_attitude_filter.h"
#include "core/simulation/walk_scenario.h"

using namespace magcal::heading;

namespace {

constexpr double kPeriod = 0.01;  // 100 Hz
constexpr double kGravity = 9.81;
const Eigen::Vector3d kFieldNed(20.0, 0.0, 45.0);  // uT, dip about 66 deg

// A unit held still at `attitude` (FRD to NED) with gyro bias `bias` and a little noise.
std::vector<ImuSample> stillUnit(const Eigen::Quaterniond& attitude, const Eigen::Vector3d& bias,
                                 double seconds, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0.0, 1.0);
  std::vector<ImuSample> out;
  const Eigen::Matrix3d toBody = attitude.toRotationMatrix().transpose();
  for (int i = 0; i < int(seconds / kPeriod); ++i) {
    ImuSample s;
    s.t = i * kPeriod;
    s.gyr = bias + 0.002 * Eigen::Vector3d(n(rng), n(rng), n(rng));
    s.acc =
        toBody * Eigen::Vector3d(0, 0, -kGravity) + 0.02 * Eigen::Vector3d(n(rng), n(rng), n(rng));
    s.mag = toBody * kFieldNed + 0.3 * Eigen::Vector3d(n(rng), n(rng), n(rng));
    out.push_back(s);
  }
  return out;
}

// Turns about the vertical at `rateDegS` for `turnS` seconds, then holds still: the filter accepts
// a field as its reference only after seeing it steady while turning.
std::vector<ImuSample> turnThenHold(double rateDegS, double turnS, double seconds, unsigned seed,
                                    Eigen::Quaterniond* finalAttitude) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0.0, 1.0);
  const Eigen::Quaterniond tilt = fromEuler(0.0, 0.1, 0.1);
  std::vector<ImuSample> out;
  for (int i = 0; i < int(seconds / kPeriod); ++i) {
    const double t = i * kPeriod;
    const double rate = t < turnS ? rateDegS * kRadPerDeg : 0.0;
    const double yaw = rateDegS * kRadPerDeg * std::min(t, turnS);
    const Eigen::Quaterniond q =
        Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ())) * tilt;
    const Eigen::Matrix3d toBody = q.toRotationMatrix().transpose();
    ImuSample s;
    s.t = t;
    s.gyr = toBody * Eigen::Vector3d(0, 0, rate) + 0.002 * Eigen::Vector3d(n(rng), n(rng), n(rng));
    s.acc = toBody * Eigen::Vector3d(0, 0, -kGravity);
    s.mag = toBody * kFieldNed + 0.3 * Eigen::Vector3d(n(rng), n(rng), n(rng));
    out.push_back(s);
    *finalAttitude = q;
  }
  return out;
}

double angleDeg(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  return a.angularDistance(b) * kDegPerRad;
}

}  // namespace

TEST(RobustAttitudeFilter, ConvergesFromAnyAttitudeWithinTheFlaggedTime) {
  for (int k = 0; k < 6; ++k) {
    // Headings and tilts all round, including nearly upside down.
    const Eigen::Quaterniond truth =
        fromEuler((37.0 + 61.0 * k) * kRadPerDeg, (-60.0 + 25.0 * k) * kRadPerDeg,
                  (-170.0 + 60.0 * k) * kRadPerDeg);
    const auto samples = stillUnit(truth, Eigen::Vector3d::Zero(), 30.0, 7 + k);
    RobustAttitudeFilter filter(kPeriod);
    bool sawUnconverged = false;
    for (const auto& s : samples) {
      const AttitudeEstimate e = filter.update(s);
      if (!e.converged()) {
        sawUnconverged = true;
        continue;
      }
      ASSERT_LT(angleDeg(e.bodyToNed, truth), 2.0) << "case " << k << " t " << s.t;
    }
    EXPECT_TRUE(sawUnconverged);  // the start-up is flagged, not hidden
    const AttitudeEstimate last = filter.estimate();
    EXPECT_TRUE(last.converged());
    EXPECT_LT(angleDeg(last.bodyToNed, truth), 0.5) << "case " << k;
  }
}

TEST(RobustAttitudeFilter, EstimatesGyroBiasAtRest) {
  const Eigen::Vector3d bias =
      Eigen::Vector3d(0.4, -0.7, 0.5) * kRadPerDeg;  // within the 2 deg/s clip
  const Eigen::Quaterniond truth = fromEuler(1.0, 0.2, -0.3);
  const auto samples = stillUnit(truth, bias, 60.0, 3);
  const auto estimates = estimateAttitude(samples);
  EXPECT_TRUE(estimates.back().atRest);
  EXPECT_LT((estimates.back().gyroBias - bias).norm() * kDegPerRad, 0.02);
  // With the bias learned, the heading no longer drifts between field corrections.
  EXPECT_LT(angleDeg(estimates.back().bodyToNed, truth), 0.5);
}

TEST(RobustAttitudeFilter, RejectsAFieldThatChangesStrength) {
  Eigen::Quaterniond truth;
  auto samples = turnThenHold(40.0, 15.0, 60.0, 5, &truth);
  // 30 s in, a magnet doubles the field and turns it: the heading must stay where it was.
  for (auto& s : samples)
    if (s.t > 30.0) *s.mag = 2.0 * *s.mag + Eigen::Vector3d(30, -20, 0);
  RobustAttitudeFilter filter(kPeriod);
  int rejected = 0, disturbed = 0;
  for (const auto& s : samples) {
    const AttitudeEstimate e = filter.update(s);
    if (s.t > 31.0) ++disturbed, rejected += e.magRejected;
  }
  EXPECT_EQ(rejected, disturbed);
  EXPECT_LT(angleDeg(filter.estimate().bodyToNed, truth), 1.0);
}

TEST(RobustAttitudeFilter, StaysFiniteOnBrokenSamples) {
  const Eigen::Quaterniond truth = fromEuler(0.5, -0.2, 0.4);
  auto samples = stillUnit(truth, Eigen::Vector3d::Zero(), 20.0, 9);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t i = 500; i < 520; ++i) {
    samples[i].gyr.x() = nan;
    samples[i].acc = Eigen::Vector3d::Zero();
    samples[i].mag->y() = std::numeric_limits<double>::infinity();
  }
  samples[800].t = nan;
  samples[900].t = samples[899].t - 5.0;  // time jumps back
  for (const auto& run : {estimateAttitude(samples), estimateAttitudeOffline(samples)}) {
    for (std::size_t i = 0; i < run.size(); ++i) {
      ASSERT_TRUE(run[i].bodyToNed.coeffs().allFinite()) << i;
      ASSERT_TRUE(run[i].gyroBias.allFinite()) << i;
    }
    EXPECT_TRUE(run[510].accRejected);
    EXPECT_TRUE(run[510].magRejected);
    EXPECT_LT(angleDeg(run.back().bodyToNed, truth), 1.0);
  }
}

TEST(RobustAttitudeFilter, OfflineIsConvergedFromTheFirstSample) {
  const Eigen::Quaterniond truth = fromEuler(-2.5, 0.3, 0.6);
  const auto samples = stillUnit(truth, Eigen::Vector3d::Zero(), 30.0, 11);
  const auto offline = estimateAttitudeOffline(samples);
  EXPECT_TRUE(offline.front().converged());
  EXPECT_LT(angleDeg(offline.front().bodyToNed, truth), 1.0);
  EXPECT_LT(angleDeg(offline.back().bodyToNed, truth), 1.0);
}

// Simulated walks (steps, 90 deg turns in 1.5 s with their centripetal acceleration, hand tilt)
// at speeds the filter is not told: turning on the spot up to a brisk 7 km/h. The forward-speed
// estimate was set up on seed 1 at 5 km/h; the other speeds and seeds are held out. VQF's approach
// without it: 1.43 deg real-time tilt RMS at 5 km/h, 1.97 at 7 km/h.
TEST(RobustAttitudeFilter, WalkTiltAtAnySpeedWithoutBeingToldIt) {
  struct Case {
    double kmh;
    std::uint64_t seed;
  };
  for (const Case c : {Case{5.0, 1}, Case{0.0, 4}, Case{3.0, 5}, Case{7.0, 6}}) {
    magcal::sim::WalkOptions w;
    w.durationS = 200;
    w.speedKmh = c.kmh;
    w.seed = c.seed;
    const magcal::sim::HeadingScenario s = magcal::sim::simulateWalk(w);
    std::vector<ImuSample> samples(s.t.size());
    for (std::size_t i = 0; i < s.t.size(); ++i) {
      samples[i].t = s.t[i];
      samples[i].gyr = s.gyr[i];
      samples[i].acc = s.acc[i];
      samples[i].mag = s.calibration.apply(s.mag[i]);
    }
    for (const bool offline : {false, true}) {
      const auto est = offline ? estimateAttitudeOffline(samples) : estimateAttitude(samples);
      double sq = 0, sqAcc = 0;
      int n = 0;
      for (std::size_t i = 0; i < s.t.size(); ++i) {
        if (s.t[i] < 30) continue;
        const Tilt t = est[i].tilt(), a = tiltFromAccelerometer(s.acc[i]);
        const double er = t.rollRad * kDegPerRad - s.trueRollDeg[i];
        const double ep = t.pitchRad * kDegPerRad - s.truePitchDeg[i];
        const double ar = a.rollRad * kDegPerRad - s.trueRollDeg[i];
        const double ap = a.pitchRad * kDegPerRad - s.truePitchDeg[i];
        sq += er * er + ep * ep;
        sqAcc += ar * ar + ap * ap;
        ++n;
      }
      const double tiltRms = std::sqrt(sq / (2.0 * n)), accRms = std::sqrt(sqAcc / (2.0 * n));
      const double biasError = (est.back().gyroBias - w.noise.gyroBias).norm();
      std::printf(
          "walk %.0f km/h seed %d %s: tilt RMS %.3f deg (accelerometer alone %.2f), speed %.2f "
          "m/s, bias error %.4f rad/s\n",
          c.kmh, int(c.seed), offline ? "offline" : "real-time", tiltRms, accRms,
          est.back().forwardSpeed, biasError);
      EXPECT_LT(tiltRms, offline ? 0.25 : 0.4) << c.kmh << " km/h";
      EXPECT_NEAR(est.back().forwardSpeed, c.kmh / 3.6, 0.3) << c.kmh << " km/h";
      EXPECT_LT(biasError, 0.006) << c.kmh << " km/h";  // the truth is 0.014 rad/s
    }
  }
}
