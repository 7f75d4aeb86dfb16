#pragma once
// The attitude filter of the workstation (the paper's "EKF heading"): a multiplicative quaternion
// extended Kalman filter with gyro-bias states. Gyro rates propagate the attitude; the
// accelerometer corrects roll and pitch only, the magnetometer corrects heading only (a
// tilt-compensated heading measurement), so a disturbed field never tilts the estimate and a
// walker's steps never turn it. Magnetic disturbances are rejected when |B| or the dip angle leave
// the expected band.
//
// Frames as in frames.h: body FRD, world NED (magnetic north unless the caller rotates the field).
// State error: 3 attitude angles in the world frame and 3 gyro-bias components in the body frame.
// One instance per stream, no shared state: safe to use from any thread, one thread at a time.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <vector>

#include "core/heading/frames.h"

namespace magcal::heading {

struct EkfOptions {
  double gyroNoise = 0.005;        ///< rad/s/sqrt(Hz), angle random walk density
  double gyroBiasWalk = 2e-5;      ///< rad/s^2/sqrt(Hz), bias random walk density
  double initialBiasSigma = 0.02;  ///< rad/s
  double accNoise = 0.3;      ///< m/s^2, sensor noise plus the motion accelerations not modelled
  double accRejection = 2.0;  ///< m/s^2: ignore the accelerometer when ||a| - g| exceeds this
  /// rad/s: above this heading rate the accelerometer noise grows with the rate^4, because turning
  /// while moving carries centripetal acceleration that |a| alone does not reveal. 0 = off.
  double turnRate = 0.0;
  /// m/s along body x (a walker's or vehicle's speed, 0 = unknown): the centripetal acceleration
  /// rate x velocity is removed from the accelerometer before it corrects the tilt.
  double forwardSpeed = 0.0;
  double magHeadingNoiseDeg = 6.0;  ///< sigma of one field heading measurement
  double gravity = 9.81;
  /// Expected |B| (unit of the field given) and dip (deg, positive down); learned from the first
  /// `learnSamples` field samples when empty.
  std::optional<double> expectedField;
  std::optional<double> expectedDipDeg;
  int learnSamples = 50;
  double fieldTolerance = 0.10;  ///< relative |B| deviation beyond which a field sample is rejected
  double dipToleranceDeg = 5.0;  ///< dip deviation beyond which a field sample is rejected
  /// runEkf only: also run the filter backwards in time and combine both passes weighted by their
  /// covariances (two-filter smoother). For recordings, not for live use.
  bool smooth = false;

  /// Defaults suit a unit rotated by hand without translation (BROAD's trials). A walker adds step
  /// and centripetal accelerations and carries soft iron whose heading error lasts seconds: trust
  /// the gyro more and the field less, and remove the centripetal acceleration of a 5 km/h walk.
  [[nodiscard]] static EkfOptions walking() {
    EkfOptions o;
    o.gyroNoise = 0.001;
    o.accNoise = 0.6;
    o.magHeadingNoiseDeg = 40.0;
    o.forwardSpeed = 5.0 / 3.6;  // the paper's walking protocol
    return o;
  }
};

/// What one filter step did, for live views and for the rejection statistics.
struct EkfStep {
  bool accUsed = false;
  bool magUsed = false;
  bool magRejected = false;  ///< field present but outside the |B| / dip band
};

class AttitudeEkf {
 public:
  explicit AttitudeEkf(EkfOptions options = {});

  /// Starts from tilt (accelerometer) and heading (field); needs a reading at rest-ish.
  void initialize(const Eigen::Vector3d& accFrd, const Eigen::Vector3d& magFrd);
  /// Starts from a known attitude (body FRD to NED).
  void initialize(const Eigen::Quaterniond& frdToNed);
  [[nodiscard]] bool initialized() const { return initialized_; }

  /// One step: propagate by gyro over dt seconds, then correct with the accelerometer and, when
  /// given, the calibrated field (all FRD). dt <= 0 skips the propagation.
  EkfStep update(double dt, const Eigen::Vector3d& gyrFrd, const Eigen::Vector3d& accFrd,
                 const std::optional<Eigen::Vector3d>& magFrd);

  [[nodiscard]] const Eigen::Quaterniond& attitude() const { return q_; }  ///< FRD to NED
  [[nodiscard]] const Eigen::Vector3d& gyroBias() const { return bias_; }
  [[nodiscard]] double headingDeg() const;
  [[nodiscard]] Tilt tilt() const;
  [[nodiscard]] const Eigen::Matrix<double, 6, 6>& covariance() const { return p_; }

 private:
  void applyCorrection(const Eigen::Matrix<double, 6, 1>& dx);
  bool magAcceptable(const Eigen::Vector3d& mag);

  EkfOptions opt_;
  bool initialized_ = false;
  Eigen::Quaterniond q_ = Eigen::Quaterniond::Identity();
  Eigen::Vector3d bias_ = Eigen::Vector3d::Zero();
  Eigen::Matrix<double, 6, 6> p_ = Eigen::Matrix<double, 6, 6>::Identity();
  int learned_ = 0;
  double fieldSum_ = 0, dipSum_ = 0;
};

/// Output of a batch run, one entry per input sample.
struct EkfTrack {
  std::vector<Eigen::Quaterniond> attitude;  ///< FRD to NED
  std::vector<double> headingDeg;
  std::vector<Tilt> tilt;
  int magRejected = 0;
};

/// Runs the filter over a recording (times in s; mag may be empty for a 6-axis run). The filter is
/// initialized from the mean of the first `initSamples` accelerometer and field readings. With
/// options.smooth, a backward pass from the end is combined with the forward one.
[[nodiscard]] EkfTrack runEkf(const std::vector<double>& t, const std::vector<Eigen::Vector3d>& gyr,
                              const std::vector<Eigen::Vector3d>& acc,
                              const std::vector<Eigen::Vector3d>& mag, const EkfOptions& options,
                              int initSamples = 10);

}  // namespace magcal::heading
