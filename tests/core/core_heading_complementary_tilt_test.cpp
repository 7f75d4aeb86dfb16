// The complementary tilt filter (gyro + accelerometer, no field, no assumed speed): a gyro bias is
// learned at rest, the real-time pass flags its settling time, and on every member of the motion
// family (steps, turns while walking, stops, a vehicle's sustained acceleration) the offline tilt
// stays within a fraction of a degree of the truth where the accelerometer alone is degrees off.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/heading/angles.h"
#include "core/heading/complementary_tilt.h"
#include "core/heading/robust_attitude_tilt.h"
#include "core/simulation/motion_family.h"
#include "core/simulation/walk_scenario.h"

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

/// Played no part in choosing any tilt constant (seeds 1-3 did).
constexpr std::uint64_t kHeldOutSeed = 42;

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
    const sim::HeadingScenario s = sim::simulateFamilyMember(m, kHeldOutSeed, 300.0).scenario;
    const TiltTrack track = complementaryTilt(s.t, s.gyr, s.acc);
    const TiltError e = tiltError(s, track.tilt, track.converged);
    std::vector<Tilt> raw;
    for (const auto& a : s.acc) raw.push_back(tiltFromAccelerometer(a));
    const TiltError r = tiltError(s, raw, track.converged);
    std::printf("%-18s tilt error rms %.3f max %.3f deg (accelerometer alone %.2f / %.2f)\n",
                m.name.c_str(), e.rmsDeg, e.maxDeg, r.rmsDeg, r.maxDeg);
    // Seed 42, measured: 0.07-0.22 deg RMS hand-held, 0.60 the vehicle (sustained acceleration).
    EXPECT_LT(e.rmsDeg, m.vehicle ? 0.7 : 0.35) << m.name;
    EXPECT_LT(e.rmsDeg, 0.2 * r.rmsDeg) << m.name;
  }
}

TEST(ComplementaryTilt, MismatchedInputIsRefused) {
  EXPECT_THROW((void)complementaryTilt({0.0, 0.02}, {Eigen::Vector3d::Zero()},
                                       {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()}),
               std::invalid_argument);
}

// The default tilt of the heading correction (complementary and robust filters combined, weight
// chosen on seeds 1-3) against either alone, on held-out seeds 12, 22 and 32 of every member: its
// mean tilt RMS over members is the lowest (measured over every converged sample: 0.170 deg
// against the complementary filter's 0.173 and the robust filter's 0.286; the vehicle is worse
// combined).
TEST(CombinedTilt, HeldOutSeedsMeanBelowEitherFilterAlone) {
  double combined = 0, complementary = 0, robust = 0;
  int runs = 0;
  for (std::uint64_t seed : {12u, 22u, 32u})
    for (const sim::FamilyMember& m : sim::motionFamily()) {
      const sim::HeadingScenario s = sim::simulateFamilyMember(m, seed, 300.0).scenario;
      const CombinedTiltOptions o;
      const TiltTrack c = combinedTilt(s.t, s.gyr, s.acc, o);
      const TiltTrack a = complementaryTilt(s.t, s.gyr, s.acc, o.complementary);
      const TiltTrack r = robustTilt(s.t, s.gyr, s.acc, o.robust);
      ASSERT_EQ(c.tilt.size(), s.t.size());
      combined += tiltError(s, c.tilt, c.converged).rmsDeg;
      complementary += tiltError(s, a.tilt, a.converged).rmsDeg;
      robust += tiltError(s, r.tilt, r.converged).rmsDeg;
      ++runs;
    }
  std::printf(
      "mean tilt rms over members and seeds: combined %.3f, complementary %.3f, robust %.3f\n",
      combined / runs, complementary / runs, robust / runs);
  EXPECT_LT(combined, complementary);
  EXPECT_LT(combined, robust);
}

// The paper's walking protocol (5 km/h, street heading wander, 90 deg turns): printed for
// docs/heading-and-network.md; each filter must hold the tilt within a degree of the truth.
TEST(CombinedTilt, PaperWalkTiltOfEachSource) {
  sim::WalkOptions w;
  w.durationS = 300.0;
  w.seed = 12;
  const sim::HeadingScenario s = sim::simulateWalk(w);
  const CombinedTiltOptions o;
  const TiltTrack c = combinedTilt(s.t, s.gyr, s.acc, o);
  const TiltTrack a = complementaryTilt(s.t, s.gyr, s.acc, o.complementary);
  const TiltTrack r = robustTilt(s.t, s.gyr, s.acc, o.robust);
  const TiltError ec = tiltError(s, c.tilt, c.converged), ea = tiltError(s, a.tilt, a.converged),
                  er = tiltError(s, r.tilt, r.converged);
  std::printf(
      "paper walk tilt rms / max deg: combined %.3f / %.2f, complementary %.3f / %.2f, "
      "robust %.3f / %.2f\n",
      ec.rmsDeg, ec.maxDeg, ea.rmsDeg, ea.maxDeg, er.rmsDeg, er.maxDeg);
  EXPECT_LT(ec.rmsDeg, 1.0);
  EXPECT_LT(ea.rmsDeg, 1.0);
  EXPECT_LT(er.rmsDeg, 1.0);
}

// Real time: the robust tilt is flagged unconverged for its settling time, then follows a static
// tilt to a small fraction of a degree.
TEST(RobustTilt, RealTimeFlagsItsSettlingTime) {
  const double dt = 0.02;
  const Eigen::Quaterniond q = fromEuler(0.3, -5.0 * kRadPerDeg, 10.0 * kRadPerDeg);
  std::vector<double> t;
  std::vector<Eigen::Vector3d> gyr, acc;
  for (int i = 0; i < 1500; ++i) {
    t.push_back(i * dt);
    gyr.push_back(Eigen::Vector3d::Zero());
    acc.push_back(q.toRotationMatrix().transpose() * Eigen::Vector3d(0, 0, -9.81));
  }
  RobustTiltOptions o;
  o.offline = false;
  const TiltTrack track = robustTilt(t, gyr, acc, o);
  EXPECT_FALSE(track.converged[std::size_t(0.9 * o.realTimeSettleS / dt)]);
  EXPECT_TRUE(track.converged[std::size_t(1.1 * o.realTimeSettleS / dt)]);
  EXPECT_NEAR(track.tilt.back().rollRad * kDegPerRad, 10.0, 0.05);
  EXPECT_NEAR(track.tilt.back().pitchRad * kDegPerRad, -5.0, 0.05);
  EXPECT_THROW((void)robustTilt(t, gyr, {}, o), std::invalid_argument);
}
