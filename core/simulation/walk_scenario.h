#pragma once
// The paper's experiment 2 as a simulation: a walker at 5 km/h carrying the AHRS and the reference
// IMU on one rigid mount, a 90 deg turn every few seconds, both at 50 Hz. The street heading
// between turns wanders slowly, so every heading gets covered; the hand tilts the mount slowly and
// with each step; the steps shake it with about 1 m/s^2 at 1.8 Hz and turns add centripetal
// acceleration.
#include <cstdint>

#include "core/simulation/walk_disturbance.h"

namespace magcal::sim {

struct WalkOptions {
  double durationS = 600.0;
  double rateHz = 50.0;
  double speedKmh = 5.0;
  double turnIntervalS = 5.0;  ///< mean time between 90 deg turns (uniform 0.6 to 1.4 times this)
  double turnDurationS = 1.5;
  double wanderDegS = 4.0;  ///< sigma of the slowly varying heading rate between turns
  double stepAcc = 1.0;     ///< m/s^2, vertical amplitude of the steps
  double stepHz = 1.8;
  double tiltDeg = 8.0;            ///< amplitude of the slow hand tilt (roll and pitch)
  double stepTiltDeg = 1.5;        ///< tilt wobble at the step frequency
  double referenceLagS = 0.27;     ///< the reference's clock offset (a fraction of a second)
  HeadingDisturbance disturbance;  ///< kSaturating for "walk", kLinear for "walk-linear"
  SensorNoise noise;
  std::uint64_t seed = 1;
};

[[nodiscard]] HeadingScenario simulateWalk(const WalkOptions& options);

}  // namespace magcal::sim
