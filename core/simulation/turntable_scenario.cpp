#include "core/simulation/turntable_scenario.h"

#include <cmath>

#include "core/heading/angles.h"
#include "core/heading/frames.h"

namespace magcal::sim {

HeadingScenario simulateTurntable(const TurntableOptions& o) {
  using heading::kPi;
  using heading::kRadPerDeg;
  const double dt = 1.0 / o.rateHz;
  const int steps = int(std::lround(360.0 / o.stepDeg));
  std::vector<double> t;
  std::vector<Eigen::Quaterniond> attitude;
  double now = 0.0;
  auto hold = [&](double yawDeg, double rollDeg, double pitchDeg, double seconds) {
    for (double s = 0; s < seconds - 1e-9; s += dt, now += dt) {
      t.push_back(now);
      attitude.push_back(
          heading::fromEuler(yawDeg * kRadPerDeg, pitchDeg * kRadPerDeg, rollDeg * kRadPerDeg));
    }
  };
  for (const auto& [roll, pitch] : o.tiltsDeg) {
    for (int k = 0; k < steps; ++k) {
      hold(k * o.stepDeg, roll, pitch, o.dwellS);
      // Smooth move to the next step (raised cosine in angle).
      for (double s = 0; s < o.moveS - 1e-9; s += dt, now += dt) {
        const double f = 0.5 * (1 - std::cos(kPi * s / o.moveS));
        t.push_back(now);
        attitude.push_back(heading::fromEuler((k + f) * o.stepDeg * kRadPerDeg, pitch * kRadPerDeg,
                                              roll * kRadPerDeg));
      }
    }
  }
  return synthesize(t, attitude, {}, o.disturbance, o.noise, o.referenceLagS, o.seed);
}

}  // namespace magcal::sim
