#pragma once
// Parameters of the robust attitude filter. VQF's own parameters keep its published defaults
// (D. Laidig and T. Seel, "VQF: Highly accurate IMU orientation estimation with bias estimation
// and magnetic disturbance rejection", Information Fusion 91, 2023, and its documentation). The
// paper chose them once on its own data and evaluated them unchanged on BROAD's 39 trials; this
// project uses them unchanged as well, for every recording: none was chosen on a trial here.
// Two additions to VQF: twoSampleIntegration (attitude_steps.h) and forwardSpeedEstimation
// (forward_speed_estimator.h, whose constants say where they come from).
#include "core/heading/forward_speed_estimator.h"

namespace magcal::heading {

struct RobustAttitudeOptions {
  /// s: time constant of the low-pass on the specific force in the almost-inertial frame. Long
  /// enough that a walker's or vehicle's accelerations average out, short enough to follow gyro
  /// drift.
  double tauAccS = 3.0;
  /// s: time constant of the first-order heading correction by the magnetometer.
  double tauMagS = 9.0;

  /// Integrate the rate as linear between samples with the coning term (second-order accurate);
  /// false integrates the end-of-step rate alone, as VQF does (kept to reproduce VQF's figures).
  /// Why it is on: the end rate leads the attitude by half a sample, which at BROAD's 28.6 Hz is
  /// 17.5 ms, 1.6 deg at 90 deg/s; docs/heading-and-network.md has the figures of both.
  bool twoSampleIntegration = true;

  /// Remove the centripetal acceleration of turning while moving forward, with a speed estimated
  /// from the turns (forward_speed_estimator.h); false is VQF's behaviour.
  bool forwardSpeedEstimation = true;
  ForwardSpeedOptions forwardSpeed;

  bool motionBiasEstimation = true;  ///< gyro bias from the inclination corrections while moving
  bool restBiasEstimation = true;    ///< gyro bias from the mean rate while at rest
  bool magDisturbanceRejection = true;

  double biasSigmaInitDegS = 0.5;  ///< deg/s, prior uncertainty of the gyro bias
  /// s: the bias variance grows by (0.1 deg/s)^2 in this time, so old evidence is forgotten.
  double biasForgettingTimeS = 100.0;
  double biasClipDegS = 2.0;  ///< deg/s, bias estimates and bias innovations are clipped to this
  /// deg/s: steady-state bias uncertainty that motion updates alone lead to.
  double biasSigmaMotionDegS = 0.1;
  /// The vertical bias component is not observable from inclination: its update is this much
  /// weaker than the horizontal ones.
  double biasVerticalForgettingFactor = 1e-4;
  double biasSigmaRestDegS = 0.03;  ///< deg/s, steady-state uncertainty from rest updates

  double restMinS = 1.5;        ///< s the rest conditions must hold before "at rest"
  double restFilterTauS = 0.5;  ///< s, low-pass of gyro and accelerometer for rest detection
  double restGyrThDegS = 2.0;   ///< deg/s, allowed deviation of the rate from its low-pass
  double restAccThMs2 = 0.5;    ///< m/s^2, allowed deviation of the specific force

  double magCurrentTauS = 0.05;     ///< s, low-pass of |B| and dip before they are judged
  double magRefTauS = 20.0;         ///< s, time constant with which the |B|/dip reference follows
  double magNormTh = 0.1;           ///< relative |B| deviation from the reference: disturbed
  double magDipThDeg = 10.0;        ///< deg dip deviation from the reference: disturbed
  double magNewTimeS = 20.0;        ///< s of moving in a steady new field before it is accepted
  double magNewFirstTimeS = 5.0;    ///< the same for the very first field
  double magNewMinGyrDegS = 20.0;   ///< deg/s: only time spent turning counts towards that
  double magMinUndisturbedS = 0.5;  ///< s of agreement before a disturbance is declared over
  double magMaxRejectionS = 60.0;   ///< s after which a disturbed field is used again, weakly
  double magRejectionFactor = 2.0;  ///< gain divisor then, and rate at which the budget refills
};

}  // namespace magcal::heading
