// The complementary tilt filter (gyro + accelerometer, no field, no assumed speed): a gyro bias is
// learned at rest, the real-time pass flags its settling time, and on every member of the motion
// family (steps, turns while walking, stops, a vehicle's sustained acceleration) the offline tilt
// stays within a fraction of a degree of the truth where the accelerometer alone is degrees off.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/heading/angles.h"
#include "core/heading/complementary_tilt.h"
#include "core/simulation/motion_family.h"

using namespace magcal;
using namespace magcal::heading;

namespace {

struct TiltError {
  double rmsDeg = 0, maxDeg = 0;
};

TiltError tiltError(const sim::HeadingScenario& s, const std::vector<Tilt>& tilt,
                    const std::vector<bool>& converged) {
  double sq = 0, mx = 0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < s.t.size(); ++i) {
    if (!converged[i]) continue;
    const double er = wrap180(tilt[i].rollRad * kDegPerRad - s.trueRollDeg[i]);
    const double ep = wrap180(tilt[i].pitchRad * kDegPerRad - s.truePitchDeg[i]);
    sq += er * er + ep * ep;
    mx = std::max({mx, std::abs(er), std::abs(ep)});
    n += 2;
  }
  return {std::sqrt(sq / double(n)), mx};
}

}  // namespace

TEST(ComplementaryTilt, LearnsTheGyroBiasAtRestAndFlagsItsSettlingTime) {
  const double dt = 0.02;
  const Eigen::Quaterniond q = fromEuler(0.3, -5.0 * kRadPerDeg, 10.0 * kRadPerDeg);
  const Eigen::Vector3d bias(0.01, -0.008, 0.005);
  std::vector<double> t;
  std::vector<Eigen::Vector3d> gyr, acc;
  // 100 s: the critically damped PI loop's double pole has time constant 2 tau = 10 s, so a bias
  // error decays as (1 + t/10 s) exp(-t/10 s), 5e-4 of its start by the end.
  for (int i = 0; i < 5000; ++i) {
    t.push_back(i * dt);
    gyr.push_back(bias);
    acc.push_back(q.toRotationMatrix().transpose() * Eigen::Vector3d(0, 0, -9.81));
  }
  ComplementaryTiltOptions o;
  o.smooth = false;
  const TiltTrack track = complementaryTilt(t, gyr, acc, o);
  EXPECT_FALSE(track.converged.front());
  EXPECT_FALSE(track.converged[std::size_t(0.9 * o.settleS / dt)]);
  EXPECT_TRUE(track.converged[std::size_t(1.1 * o.settleS / dt)]);
  // A gyro bias not learned would leave bias x tau = 1.7 deg of tilt error.
  EXPECT_NEAR(track.tilt.back().rollRad * kDegPerRad, 10.0, 0.05);
  EXPECT_NEAR(track.tilt.back().pitchRad * kDegPerRad, -5.0, 0.05);
  // The horizontal bias is learned (the part along gravity is not observable from tilt): the
  // vertical rate left is the bias along gravity, no more.
  const Eigen::Vector3d down = -acc.back().normalized();
  EXPECT_NEAR(track.verticalRateRadS.back(), bias.dot(down), 0.001);
}

TEST(ComplementaryTilt, HoldsOnEveryFamilyMemberWhereTheAccelerometerDoesNot) {
  for (const sim::FamilyMember& m : sim::motionFamily()) {
    const sim::HeadingScenario s = sim::simulateFamilyMember(m, 3, 300.0).scenario;
    const TiltTrack track = complementaryTilt(s.t, s.gyr, s.acc);
    const TiltError e = tiltError(s, track.tilt, track.converged);
    std::vector<Tilt> raw;
    for (const auto& a : s.acc) raw.push_back(tiltFromAccelerometer(a));
    const TiltError r = tiltError(s, raw, track.converged);
    std::printf("%-18s tilt error rms %.3f max %.3f deg (accelerometer alone %.2f / %.2f)\n",
                m.name.c_str(), e.rmsDeg, e.maxDeg, r.rmsDeg, r.maxDeg);
    // Seed 3 played no part in choosing the filter's constants (seed 12 did). Hand-held: 0.11-0.29
    // deg RMS measured; the vehicle's sustained acceleration leaves 0.47 deg.
    EXPECT_LT(e.rmsDeg, m.vehicle ? 0.6 : 0.35) << m.name;
    EXPECT_LT(e.rmsDeg, 0.2 * r.rmsDeg) << m.name;
  }
}

TEST(ComplementaryTilt, MismatchedInputIsRefused) {
  EXPECT_THROW((void)complementaryTilt({0.0, 0.02}, {Eigen::Vector3d::Zero()},
                                       {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()}),
               std::invalid_argument);
}
