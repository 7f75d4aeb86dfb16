#pragma once
// The robust attitude filter (robust_attitude_filter.h) as a tilt source for the heading
// correction (TiltFilterFn, complementary_tilt.h): its 6D part only (gyroscope and accelerometer,
// no field), so the tilt never depends on the field whose heading error is being corrected. Its
// inclination comes from the specific force low-pass filtered in the almost-inertial frame, where
// sustained linear accelerations (a vehicle, a walker changing pace) average out as long as the
// velocity does not grow without bound, and the centripetal acceleration of turning while moving
// is removed with a forward speed estimated from the turns.
#include "core/heading/complementary_tilt.h"
#include "core/heading/robust_attitude_options.h"
#include "core/heading/velocity_aided_tilt.h"

namespace magcal::heading {

struct RobustTiltOptions {
  RobustAttitudeOptions filter;
  /// Offline (zero-phase, whole recording: what `train` and `evaluate` use); false runs the
  /// real-time filter (what a live display shows).
  bool offline = true;
  /// s of data the real-time filter needs before its tilt is trusted: the start-up average of
  /// tauAcc and then 3 tauAcc for the low-pass to forget a wrong initial gyro bias.
  double realTimeSettleS = 12.0;
};

[[nodiscard]] TiltTrack robustTilt(const std::vector<double>& t,
                                   const std::vector<Eigen::Vector3d>& gyr,
                                   const std::vector<Eigen::Vector3d>& acc,
                                   const RobustTiltOptions& options = {});

[[nodiscard]] TiltFilterFn robustTiltFilter(const RobustTiltOptions& options = {});

/// The default tilt source of the heading correction: the complementary filter's and the robust
/// filter's estimates of the direction of down, averaged with weight `robustWeight` on the robust
/// one. Their errors come from different mechanisms (the complementary filter leans towards a
/// sustained acceleration over its time constant; the robust filter's low-pass in the
/// almost-inertial frame averages accelerations whose velocity change stays bounded, but
/// integrates gyro errors over its longer effective memory), so they are partly independent.
/// Chosen on family seeds 1-3 only (300 s of each of the 9 members, tilt RMS against the truth,
/// rule: lowest mean over members): complementary alone 0.231 deg (its own constants chosen the
/// same way), robust alone 0.26-0.49, averages with weight 0.2-0.5 and robust tauAcc 4-8 s
/// 0.221-0.283; weight 0.2 with tauAcc 4 s gave 0.221. Held-out seeds 12, 22, 32: 0.234 against
/// the complementary filter's 0.238, better on 8 members, worse on the vehicle (0.73 vs 0.61).
struct CombinedTiltOptions {
  CombinedTiltOptions() { robust.filter.tauAccS = 4.0; }
  ComplementaryTiltOptions complementary;
  RobustTiltOptions robust;
  double robustWeight = 0.2;
  /// Offline only (complementary.smooth): the average above refined by a bounded horizontal
  /// velocity (velocity_aided_tilt.h); its weight there is velocity.weight (default 1, 0 = off).
  VelocityAidedTiltOptions velocity;
};

[[nodiscard]] TiltTrack combinedTilt(const std::vector<double>& t,
                                     const std::vector<Eigen::Vector3d>& gyr,
                                     const std::vector<Eigen::Vector3d>& acc,
                                     const CombinedTiltOptions& options = {});

}  // namespace magcal::heading
