#pragma once
// Tilt (roll and pitch) for the tilt-compensated magnetic heading, from the gyroscope and the
// accelerometer only: the field never enters it, so a soft-iron heading error cannot leak into the
// tilt and from there back into the heading.
//
// A complementary filter on the direction of gravity in the body frame (Mahony's PI form): the gyro
// turns the estimate, the accelerometer pulls it back with time constant `timeConstantS`, and an
// integral term estimates the horizontal gyro bias. While the unit turns (vertical rate smoothed
// over `turnWindowS`) the accelerometer is trusted less and less: a turn made while moving
// carries a centripetal acceleration the accelerometer cannot tell from tilt, and no forward speed
// is assumed. Samples whose |a| is far from g (shocks) are not used at all.
//
// Offline (`smooth`, recordings): a backward pass converges the state at the start, a forward pass
// from there and a second backward pass from its end are averaged, so every sample is converged
// and the step-rate residue of the two passes (opposite phase) cancels. Real time: the forward pass
// only, not converged before `settleS`.
//
// TiltTrack / TiltFilterFn are the small interface the heading pipeline calls, so another tilt
// source (a VQF-like filter) can replace this one without touching its callers.
#include <Eigen/Core>
#include <functional>
#include <vector>

#include "core/heading/frames.h"

namespace magcal::heading {

struct TiltTrack {
  std::vector<Tilt> tilt;
  std::vector<double> verticalRateRadS;   ///< bias-corrected rate about world down (heading rate)
  std::vector<bool> converged;            ///< false while the filter has not settled
  std::vector<Eigen::Vector3d> gyroBias;  ///< rad/s, body; empty if the source does not give it
};

/// A tilt source: times (s, ascending), gyro (rad/s, the rate sampled at each time)
/// and specific force (m/s^2), all body FRD, one output per sample.
using TiltFilterFn =
    std::function<TiltTrack(const std::vector<double>& t, const std::vector<Eigen::Vector3d>& gyr,
                            const std::vector<Eigen::Vector3d>& acc)>;

struct ComplementaryTiltOptions {
  /// s: accelerometer correction time constant. Attenuates step accelerations (>= 1.3 Hz) by
  /// 1 / (2 pi f tau) >= 40 per pass. Chosen with turnRateRadS and refineTimeConstantS on family
  /// seeds 1-3 only (9 members x 300 s, tilt RMS against the truth, lowest mean over members;
  /// grid 2/3/5/8 s x 0.03/0.05/0.1/0.2 rad/s x refine 0/5/10/15/20 s): 5 s, 0.1 rad/s, 10 s gave
  /// 0.231 deg (the earlier 3 s, 0.05 rad/s, chosen on seed 12, 0.250); 8 s was worse (0.29-0.35,
  /// a gyro bias error grows before it is learned).
  double timeConstantS = 5.0;
  /// rad/s of smoothed vertical rate where the accelerometer weight has halved (w =
  /// 1/(1+(r/r0)^2)): 5.7 deg/s (see timeConstantS for the choice).
  double turnRateRadS = 0.1;
  /// s: the turn rate is the net heading change over this window (centred offline, trailing in
  /// real time), so a hand's yaw swing, which comes back, does not gate the accelerometer at the
  /// swing's rhythm (that rectifies the swing's acceleration into a tilt error).
  double turnWindowS = 2.0;
  /// m/s^2: samples with ||a| - g| beyond this are shocks, not gravity. Walking bounce reaches
  /// 2.5 m/s^2 (family's range), so the band is wider than that.
  double accRejectionMps2 = 4.0;
  double gravity = 9.81;
  /// s of data a pass needs before its output is trusted: 3 tau for the proportional part. The
  /// bias (integral) part settles with 2 tau = 10 s and is nearly done after 40 s; offline the
  /// backward settling pass gives every sample that much.
  double settleS = 15.0;
  bool smooth = true;  ///< offline forward-backward (recordings); false: real time
  /// Offline only, s (0 = off): a second forward-backward stage with the first stage's mean gyro
  /// bias held fixed and this longer time constant, which rejects slower accelerations (a hand
  /// swinging at 0.3 Hz, a walker starting and stopping). 10 s: chosen on family seeds 1-3 with
  /// timeConstantS (0 s: 0.28 deg mean tilt RMS, 10 s: 0.23, 20 s: 0.27; longer integrates gyro
  /// noise and bias error).
  double refineTimeConstantS = 10.0;
  /// The gyro samples are rates at their instants (a MEMS gyro's output): each step turns by the
  /// mean of its two end samples (attitude_steps.h, stepRates). false: by the end sample alone,
  /// which is exact only for a gyro that reports the mean rate over the interval.
  bool twoSampleIntegration = true;
};

[[nodiscard]] TiltTrack complementaryTilt(const std::vector<double>& t,
                                          const std::vector<Eigen::Vector3d>& gyr,
                                          const std::vector<Eigen::Vector3d>& acc,
                                          const ComplementaryTiltOptions& options = {});

/// The default tilt source of the heading pipeline: complementaryTilt with `options`.
[[nodiscard]] TiltFilterFn complementaryTiltFilter(const ComplementaryTiltOptions& options = {});

}  // namespace magcal::heading
