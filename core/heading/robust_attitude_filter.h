#pragma once
// Robust attitude filter for any motion: no assumed speed, no per-recording tuning. It follows
// the approach published as VQF (D. Laidig and T. Seel, Information Fusion 91, 2023), written
// here from the paper and its documentation:
//  - the gyro rate (bias removed) is integrated into an "almost inertial" attitude, as linear
//    between samples with the coning term (the one departure from VQF, which integrates the
//    end-of-step rate; RobustAttitudeOptions::twoSampleIntegration);
//  - the specific force, rotated into that frame, is low-pass filtered there (second-order
//    Butterworth, tau 3 s). Linear accelerations of any motion average out in that frame while
//    gravity does not, so no speed or motion model is needed; the inclination correction turns
//    the filtered vector to the vertical;
//  - turning while moving forward adds a centripetal acceleration that does not average out in
//    any frame; it is removed with a forward speed regressed from the turns (not part of VQF;
//    forward_speed_estimator.h);
//  - the magnetometer corrects heading only, as a separate first-order filter (tau 9 s) on the
//    angle between the horizontal field and north, so a disturbed field never tilts the estimate;
//  - field samples whose strength or dip leave the learned reference are rejected;
//  - rest detection measures the gyro bias directly; in motion a Kalman filter estimates it from
//    the inclination corrections.
// Start-up: the accelerometer filter averages its first tauAcc seconds and the heading gain is at
// least 1/n for the n-th field sample during the first tauMag seconds, so both converge from any
// initial attitude within those times; the estimate flags when each has (tiltConverged,
// headingConverged). Bias and its innovations are clipped and quaternions renormalised every
// step, and non-finite or zero samples are skipped, so the state stays bounded.
//
// Frames as in frames.h: vectors in body FRD, output attitude body FRD to NED with magnetic north
// (the field defines north). Gyro rad/s, accelerometer m/s^2 (specific force), field in any unit.
// One instance per stream; not shared between threads.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <vector>

#include "core/heading/frames.h"
#include "core/heading/gyro_bias_estimator.h"
#include "core/heading/magnetic_disturbance.h"
#include "core/heading/rest_detector.h"
#include "core/heading/robust_attitude_options.h"

namespace magcal::heading {

struct ImuSample {
  double t = 0;                                   ///< s; only differences matter
  Eigen::Vector3d gyr = Eigen::Vector3d::Zero();  ///< rad/s, FRD
  Eigen::Vector3d acc = Eigen::Vector3d::Zero();  ///< m/s^2 specific force, FRD
  std::optional<Eigen::Vector3d> mag;             ///< field, FRD (calibrated if possible)
};

struct AttitudeEstimate {
  Eigen::Quaterniond bodyToNed = Eigen::Quaterniond::Identity();  ///< FRD to NED (magnetic)
  Eigen::Vector3d gyroBias = Eigen::Vector3d::Zero();             ///< rad/s, FRD
  double gyroBiasSigma = 0;                                       ///< rad/s
  double forwardSpeed = 0;  ///< m/s along body x, estimated from the turns (0 when off)
  bool atRest = false;
  bool accRejected = false;       ///< accelerometer sample not finite or zero: not used
  bool magRejected = false;       ///< field sample missing or judged disturbed: not used
  bool tiltConverged = false;     ///< the start-up averaging of the specific force is over
  bool headingConverged = false;  ///< tilt converged and tauMag seconds of field samples used
  [[nodiscard]] bool converged() const { return tiltConverged && headingConverged; }
  [[nodiscard]] double headingDeg() const;  ///< 0..360 clockwise from magnetic north
  [[nodiscard]] Tilt tilt() const;
};

class RobustAttitudeFilter {
 public:
  /// periodS: nominal sample period, which sets the filter coefficients (time stamps give the
  /// integration step of each sample).
  explicit RobustAttitudeFilter(double periodS, RobustAttitudeOptions options = {});

  /// One sample: gyro propagation, inclination correction, bias update, heading correction.
  AttitudeEstimate update(const ImuSample& sample);
  [[nodiscard]] AttitudeEstimate estimate() const;

  /// Internal state for the offline mode: bias covariance (rad/s)^2 and the disturbance flag.
  [[nodiscard]] const Eigen::Matrix3d& biasCovariance() const { return bias_.covariance(); }
  [[nodiscard]] bool magDisturbed() const { return magDetector_.disturbed(); }
  [[nodiscard]] double speedInformation() const { return speed_.information(); }
  [[nodiscard]] const RobustAttitudeOptions& options() const { return opt_; }
  [[nodiscard]] double period() const { return periodS_; }

 private:
  double stepOf(double t);
  /// The accelerometer without the centripetal acceleration of moving forward while turning.
  Eigen::Vector3d withoutCentripetal(const Eigen::Vector3d& acc, const Eigen::Vector3d& gyr);
  void correctInclination(const Eigen::Vector3d& acc);
  void correctHeading(const Eigen::Vector3d& mag);
  [[nodiscard]] Eigen::Quaterniond tiltOnly() const { return accQuat_ * gyrQuat_; }

  RobustAttitudeOptions opt_;
  double periodS_;
  std::optional<double> lastT_;
  std::optional<Eigen::Vector3d> lastRate_;                      ///< previous bias-free rate, rad/s
  Eigen::Quaterniond gyrQuat_ = Eigen::Quaterniond::Identity();  ///< body to almost-inertial
  Eigen::Quaterniond accQuat_ = Eigen::Quaterniond::Identity();  ///< almost-inertial to z-up
  double delta_ = 0;  ///< rad, heading correction about the vertical
  ButterworthLowPass<3> accLp_;
  RestDetector rest_;
  GyroBiasEstimator bias_;
  MagneticDisturbanceDetector magDetector_;
  ForwardSpeedEstimator speed_;
  HeadingGain magGain_;
  double accElapsedS_ = 0;
  bool accRejected_ = false, magRejected_ = true;
};

/// Sample period of a recording: the median time step (s); `fallback` when there is none.
[[nodiscard]] double nominalPeriod(const std::vector<ImuSample>& samples, double fallback = 0.01);

/// Runs the real-time filter over a recording, one estimate per sample.
[[nodiscard]] std::vector<AttitudeEstimate> estimateAttitude(
    const std::vector<ImuSample>& samples, const RobustAttitudeOptions& options = {});

/// Offline mode (smoothing), as VQF's offline variant: the gyro bias of a forward and a backward
/// real-time run combined by their covariances, the specific force filtered forward and backward
/// (zero phase) in the almost-inertial frame, and the heading correction run forward and then
/// backward. Every estimate uses the whole recording, so the flags converged are all set (heading
/// only when there is a field).
[[nodiscard]] std::vector<AttitudeEstimate> estimateAttitudeOffline(
    const std::vector<ImuSample>& samples, const RobustAttitudeOptions& options = {});

}  // namespace magcal::heading
