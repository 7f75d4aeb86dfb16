#pragma once
// A family of motion conditions for the heading correction: hand-held walks of every kind a
// technician produces (turning on the spot, turning while walking with the centripetal
// acceleration that implies, brisk, slow with stops, swinging the hand), units whose soft iron is
// linear, saturating or drifting with temperature, and a vehicle-like member (smooth turns,
// sustained acceleration). Each member is one unit (its soft iron is fixed) moved by a different
// person on each seed: speed, step frequency, bounce, surge, sway, turn times, stops, the
// reference's lag (never a multiple of the sample period) and noise are drawn from the member's
// ranges per seed. A correction trained on one seed of a member is judged on another.
#include <cstdint>
#include <string>
#include <vector>

#include "core/simulation/walk_disturbance.h"

namespace magcal::sim {

struct Range {
  double lo = 0, hi = 0;
};

enum class SoftIronKind { kLinear, kSaturating, kTemperatureDrift };

struct FamilyMember {
  std::string name;
  std::string description;
  bool vehicle = false;
  bool varyingPace = false;    ///< the pace changes within a recording (within speedMps)
  Range speedMps;              ///< walking speed (vehicle: cruise speeds chosen between)
  Range stepHz{1.3, 2.4};      ///< step frequency
  Range bounceMps2{0.3, 2.5};  ///< vertical step acceleration amplitude
  Range surgeMps2{0.2, 1.0};   ///< fore-aft step acceleration amplitude
  Range swayDeg{1.0, 4.0};     ///< hand sway: roll/pitch/yaw amplitude
  Range swayHz{0.3, 0.8};
  Range swayM{0.0, 0.05};         ///< sideways hand displacement amplitude (its acceleration)
  Range turnS{0.8, 3.0};          ///< duration of one turn
  Range turnDeg{45.0, 180.0};     ///< size of one turn (either way)
  Range turnIntervalS{4.0, 9.0};  ///< time from the end of one turn to the next
  bool stepsOnlyInTurns = false;  ///< turning on the spot: the feet move only while turning
  Range stopEveryS{0.0, 0.0};     ///< 0: never stops
  Range stopS{0.0, 0.0};
  Range accelerationMps2{0.3, 1.0};  ///< vehicle: sustained speed changes
  Range lagS{0.0, 0.3};
  Range refNoiseDeg{0.1, 0.4};
  SoftIronKind softIron = SoftIronKind::kSaturating;
  HeadingDisturbance disturbance;
  double driftPerDegC = 0.0;         ///< kTemperatureDrift: relative change of the soft iron per C
  Range temperatureRiseC{0.0, 0.0};  ///< warm-up over the recording (exponential, 120 s)
};

/// What one seed drew (reported beside the recording).
struct FamilyDraw {
  double speedMps = 0, stepHz = 0, bounceMps2 = 0, surgeMps2 = 0, swayDeg = 0, swayHz = 0;
  double swayM = 0, lagS = 0, refNoiseDeg = 0, temperatureRiseC = 0, mountRollDeg = 0,
         mountPitchDeg = 0;
};

struct FamilyScenario {
  HeadingScenario scenario;
  FamilyDraw draw;
};

/// The members, in a fixed order (at least eight).
[[nodiscard]] const std::vector<FamilyMember>& motionFamily();
/// Throws std::invalid_argument listing the names when `name` is not a member.
[[nodiscard]] const FamilyMember& familyMember(const std::string& name);

/// A gyro's linear errors, drawn per seed from their own generator (each seed's motion stays as it
/// was): every scale factor 1 + U(-scale, scale), every symmetric cross-axis term
/// U(-crossAxis, crossAxis). Zero (default): an ideal gyro, as the family's bar was established on.
/// BROAD's gyros (against the optical reference): scale 0.990-0.999, symmetric cross-axis parts of
/// a few 0.1 %, so {0.01, 0.005} is BROAD-like.
struct GyroErrorRanges {
  double scale = 0.0;
  double crossAxis = 0.0;
};

/// `noise`: the sensors (its reference noise is replaced by the seed's draw, its gyro response by
/// a draw from `gyroErrors`).
[[nodiscard]] FamilyScenario simulateFamilyMember(const FamilyMember& member, std::uint64_t seed,
                                                  double durationS, double rateHz = 50.0,
                                                  SensorNoise noise = {},
                                                  GyroErrorRanges gyroErrors = {});

}  // namespace magcal::sim
