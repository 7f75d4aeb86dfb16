#pragma once
// The turntable protocol: the unit on a tilting turntable, stepped through 0, 30, ..., 330 deg of
// heading at each of several tilts, dwelling at every step, with the reference on the same table.
#include <cstdint>
#include <utility>
#include <vector>

#include "core/simulation/walk_disturbance.h"

namespace magcal::sim {

struct TurntableOptions {
  double rateHz = 50.0;
  double stepDeg = 30.0;
  double dwellS = 3.0;  ///< at rest at each step
  double moveS = 1.0;   ///< rotating to the next step
  /// (roll, pitch) in degrees, one full turn at each.
  std::vector<std::pair<double, double>> tiltsDeg{{0, 0},  {10, 0},  {-10, 0},
                                                  {0, 10}, {0, -10}, {15, 15}};
  double referenceLagS = 0.15;
  HeadingDisturbance disturbance;
  SensorNoise noise;
  std::uint64_t seed = 1;
};

[[nodiscard]] HeadingScenario simulateTurntable(const TurntableOptions& options);

}  // namespace magcal::sim
