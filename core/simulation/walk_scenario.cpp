#include "core/simulation/walk_scenario.h"

#include <cmath>
#include <random>

#include "core/heading/angles.h"
#include "core/heading/frames.h"

namespace magcal::sim {

HeadingScenario simulateWalk(const WalkOptions& o) {
  using heading::kPi;
  using heading::kRadPerDeg;
  const double dt = 1.0 / o.rateHz;
  const std::size_t n = std::size_t(o.durationS * o.rateHz);
  std::mt19937_64 rng(o.seed);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  std::normal_distribution<double> gauss(0.0, 1.0);
  const double speed = o.speedKmh / 3.6;

  std::vector<double> t(n);
  std::vector<Eigen::Quaterniond> attitude(n);
  std::vector<Eigen::Vector3d> acc(n);
  double yaw = uniform(rng) * 2 * kPi, wander = 0.0;
  double nextTurn = 2.0 + o.turnIntervalS * (0.6 + 0.8 * uniform(rng)), turnSign = 1.0;
  const double rollPhase = 2 * kPi * uniform(rng), pitchPhase = 2 * kPi * uniform(rng);
  for (std::size_t i = 0; i < n; ++i) {
    const double ti = double(i) * dt;
    t[i] = ti;
    // Heading rate: a raised-cosine 90 deg turn, else a slowly varying wander (Ornstein-Uhlenbeck).
    double rate = wander * kRadPerDeg;
    if (ti >= nextTurn) {
      const double tau = (ti - nextTurn) / o.turnDurationS;
      if (tau < 1.0) {
        rate += turnSign * (kPi / 2) / o.turnDurationS * (1 - std::cos(2 * kPi * tau));
      } else {
        nextTurn = ti + o.turnIntervalS * (0.6 + 0.8 * uniform(rng));
        turnSign = uniform(rng) < 0.5 ? -1.0 : 1.0;
      }
    }
    const double relax = dt / 3.0;
    wander += -wander * relax + o.wanderDegS * std::sqrt(2 * relax) * gauss(rng);
    if (i > 0) yaw += rate * dt;
    const double step = 2 * kPi * o.stepHz * ti;
    const double roll = o.tiltDeg * kRadPerDeg * std::sin(2 * kPi * ti / 37.0 + rollPhase) +
                        o.stepTiltDeg * kRadPerDeg * std::sin(0.5 * step);
    const double pitch = o.tiltDeg * kRadPerDeg * std::sin(2 * kPi * ti / 23.0 + pitchPhase) +
                         o.stepTiltDeg * kRadPerDeg * std::sin(step + 1.0);
    attitude[i] = heading::fromEuler(yaw, pitch, roll);
    // Steps: vertical bounce, forward surge, sideways sway at half the step rate; turns: v * rate.
    const Eigen::Vector3d forward(std::cos(yaw), std::sin(yaw), 0),
        right(-std::sin(yaw), std::cos(yaw), 0);
    acc[i] = Eigen::Vector3d(0, 0, o.stepAcc * std::sin(step)) +
             forward * 0.5 * o.stepAcc * std::sin(step + 0.7) +
             right * (0.3 * o.stepAcc * std::sin(0.5 * step) + speed * rate);
  }
  return synthesize(t, attitude, acc, o.disturbance, o.noise, o.referenceLagS, o.seed + 1);
}

}  // namespace magcal::sim
