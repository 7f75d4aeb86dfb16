// The velocity-aided tilt (core/heading/velocity_aided_tilt.h, on by default offline): on a family
// seed that played no part in choosing its constants (seeds 1-3 did), and on BROAD's real
// recordings, where it must not diverge.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/heading/robust_attitude_tilt.h"
#include "core/heading/velocity_aided_tilt.h"
#include "core/simulation/motion_family.h"
#include "core_heading_broad_trial.h"

using namespace magcal;
using namespace magcal::heading;

namespace {

constexpr std::uint64_t kHeldOutSeed = 42;
constexpr double kDurationS = 300.0;
constexpr double kSkipS = 15.0;  ///< start-up left out, as when the constants were chosen

TiltTrack combinedWithout(const std::vector<double>& t, const std::vector<Eigen::Vector3d>& gyr,
                          const std::vector<Eigen::Vector3d>& acc) {
  CombinedTiltOptions o;
  o.velocity.weight = 0;
  return combinedTilt(t, gyr, acc, o);
}

TiltTrack velocityAided(const std::vector<double>& t, const std::vector<Eigen::Vector3d>& gyr,
                        const std::vector<Eigen::Vector3d>& acc, const TiltTrack& base) {
  VelocityAidedTiltOptions o;
  o.weight = 1;
  return velocityAidedTilt(t, gyr, acc, base, o);
}

double tiltRmsDeg(const sim::HeadingScenario& s, const TiltTrack& track) {
  double sq = 0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < s.t.size(); ++i) {
    if (!track.converged[i] || s.t[i] < kSkipS) continue;
    const double er = track.tilt[i].rollRad * kDegPerRad - s.trueRollDeg[i];
    const double ep = track.tilt[i].pitchRad * kDegPerRad - s.truePitchDeg[i];
    sq += er * er + ep * ep;
    n += 2;
  }
  return std::sqrt(sq / double(n));
}

}  // namespace

// Measured on seed 42 (deg, combined -> velocity-aided): mean 0.169 -> 0.069, vehicle 0.582 ->
// 0.093, mixed-linear 0.207 -> 0.078, every member lower.
TEST(VelocityAidedTilt, SustainedAccelerationNoLongerTiltsItOnAHeldOutSeed) {
  double sumBase = 0, sumAided = 0;
  for (const sim::FamilyMember& m : sim::motionFamily()) {
    const sim::HeadingScenario s = sim::simulateFamilyMember(m, kHeldOutSeed, kDurationS).scenario;
    const TiltTrack base = combinedWithout(s.t, s.gyr, s.acc);
    const TiltTrack aided = velocityAided(s.t, s.gyr, s.acc, base);
    const double b = tiltRmsDeg(s, base), a = tiltRmsDeg(s, aided);
    std::printf("%-18s tilt rms combined %.3f, velocity-aided %.3f deg\n", m.name.c_str(), b, a);
    EXPECT_LT(a, b) << m.name;
    EXPECT_LT(a, 0.15) << m.name;
    sumBase += b, sumAided += a;
  }
  EXPECT_LT(sumAided, 0.5 * sumBase);
}

// Real recordings (hand-held rotation, translation, tapping, vibration, a magnet nearby): the angle
// between the estimated and the optical reference's down over the movement phase. Measured RMS /
// max, combined -> velocity-aided (session 9: likelihood-chosen angle random walk, feedback):
// 15 fast translation 6.85 -> 1.77 / 5.05; 28 10.77 -> 1.49 / 4.54; elsewhere 0.53-1.33 RMS, at
// most 4.90 max (06, 930 deg/s rotation). Session 8 (fixed walk, no feedback): 0.67-3.86 RMS,
// at most 12.5 max.
TEST(VelocityAidedTilt, NeverDivergesOnBroad) {
  const char* const files[] = {"01_undisturbed_slow_rotation_A_28p57Hz.csv",
                               "04_undisturbed_slow_rotation_with_breaks_A_28p57Hz.csv",
                               "06_undisturbed_fast_rotation_A_28p57Hz.csv",
                               "15_undisturbed_fast_translation_A_28p57Hz.csv",
                               "26_disturbed_phone_vibration_A_28p57Hz.csv",
                               "28_disturbed_stationary_magnet_A_28p57Hz.csv"};
  for (const char* f : files) {
    const test::BroadTrial b = test::readBroadTrial(f);
    std::vector<double> t;
    std::vector<Eigen::Vector3d> gyr, acc;
    for (const auto& s : b.samples) t.push_back(s.t), gyr.push_back(s.gyr), acc.push_back(s.acc);
    const TiltTrack base = combinedWithout(t, gyr, acc);
    const TiltTrack aided = velocityAided(t, gyr, acc, base);
    double sqBase = 0, sq = 0, mx = 0;
    std::size_t n = 0;
    for (std::size_t i = 0; i < t.size(); ++i) {
      if (!b.evaluate[i] || !b.ref[i].coeffs().allFinite() || !base.converged[i]) continue;
      const double eb = test::inclinationErrorDeg(b, i, base.tilt[i]);
      const double ea = test::inclinationErrorDeg(b, i, aided.tilt[i]);
      sqBase += eb * eb, sq += ea * ea, mx = std::max(mx, ea), ++n;
    }
    ASSERT_GT(n, 2000u) << f;
    const double rmsBase = std::sqrt(sqBase / double(n)), rms = std::sqrt(sq / double(n));
    std::printf("%.2s inclination rms combined %.3f, velocity-aided %.3f / max %.2f deg\n", f,
                rmsBase, rms, mx);
    EXPECT_LT(mx, 7.0) << f;  // no divergence (measured at most 5.05; session 8 12.5)
    EXPECT_LT(rms, rmsBase + 1.0) << f;
    if (std::string(f).rfind("15_", 0) == 0) {
      EXPECT_LT(rms, 0.5 * rmsBase);  // fast translation: the case the velocity is there for
    }
  }
}

// A gyro that loses a rotation (as BROAD 28's does in violent motion: its 28.57 Hz samples are
// picked from 285.7 Hz without an anti-alias filter): 0.5 s of a spurious 0.7 rad/s about x, a
// 20 deg error in the integrated frame. With feedback the filter puts its tilt estimate into the
// frame after every update, so the error model stays linear and the tilt recovers; without it
// the frame keeps the whole error and a small-angle model cannot remove it.
TEST(VelocityAidedTilt, FeedbackRecoversFromARotationTheGyroLost) {
  sim::HeadingScenario s =
      sim::simulateFamilyMember(sim::familyMember("brisk"), kHeldOutSeed, 120.0).scenario;
  constexpr double kBurstStartS = 60.0, kBurstS = 0.5, kBurstRadS = 0.7;
  for (std::size_t i = 0; i < s.t.size(); ++i)
    if (s.t[i] >= kBurstStartS && s.t[i] < kBurstStartS + kBurstS) s.gyr[i].x() += kBurstRadS;
  const TiltTrack base = combinedWithout(s.t, s.gyr, s.acc);
  VelocityAidedTiltOptions on, off;
  off.feedback = false;
  const TiltTrack withFeedback = velocityAidedTilt(s.t, s.gyr, s.acc, base, on);
  const TiltTrack without = velocityAidedTilt(s.t, s.gyr, s.acc, base, off);
  auto rmsAfter = [&](const TiltTrack& track, double fromS) {
    double sq = 0;
    std::size_t n = 0;
    for (std::size_t i = 0; i < s.t.size(); ++i) {
      if (s.t[i] < fromS) continue;
      const double er = track.tilt[i].rollRad * kDegPerRad - s.trueRollDeg[i];
      const double ep = track.tilt[i].pitchRad * kDegPerRad - s.truePitchDeg[i];
      sq += er * er + ep * ep, n += 2;
    }
    return std::sqrt(sq / double(n));
  };
  const double settleS = kBurstStartS + kBurstS + 10.0;
  const double rmsOn = rmsAfter(withFeedback, settleS), rmsOff = rmsAfter(without, settleS);
  const double beforeOn = rmsAfter(withFeedback, kSkipS);
  std::printf("tilt rms from %.0f s: feedback %.3f, without %.3f deg (whole run with: %.3f)\n",
              settleS, rmsOn, rmsOff, beforeOn);
  EXPECT_LT(rmsOn, 0.3);           // measured 0.159
  EXPECT_LT(rmsOn, 0.5 * rmsOff);  // without: 0.575
}
