#pragma once
// Gyro-bias estimation of the robust attitude filter: a three-state Kalman filter on the bias.
// At rest the low-passed rate is a direct measurement of the bias. In motion the inclination
// correction is the measurement: an uncorrected bias b makes the gyro-integrated attitude drift
// at R b (R body -> world), which the accelerometer correction then has to undo, so the
// correction rate measures the horizontal part of R b (the idea of Laidig and Seel 2023,
// section 3.3; implemented here from that description).
#include <Eigen/Core>

#include "core/heading/butterworth_lowpass.h"
#include "core/heading/robust_attitude_options.h"

namespace magcal::heading {

class GyroBiasEstimator {
 public:
  GyroBiasEstimator() = default;
  GyroBiasEstimator(const RobustAttitudeOptions& options, double periodS);

  /// One accelerometer step. bodyToWorld: attitude after this step's inclination correction
  /// (z up). correctionRate: the horizontal angular rate (rad/s, world x and y) the inclination
  /// correction applied this step. restRate: the low-passed rate when at rest, else nullptr.
  void update(const Eigen::Matrix3d& bodyToWorld, const Eigen::Vector2d& correctionRate,
              const Eigen::Vector3d* restRate);

  [[nodiscard]] const Eigen::Vector3d& bias() const { return bias_; }     ///< rad/s, body frame
  [[nodiscard]] const Eigen::Matrix3d& covariance() const { return p_; }  ///< (rad/s)^2
  /// rad/s, a bound on the bias error from the covariance (largest absolute row sum).
  [[nodiscard]] double sigma() const;

 private:
  void kalmanUpdate(const Eigen::Matrix3d& h, const Eigen::Vector3d& innovation,
                    const Eigen::Vector3d& noise);

  RobustAttitudeOptions opt_;
  double clip_ = 0;                                 ///< rad/s
  double p0_ = 0;                                   ///< initial variance
  double v_ = 0;                                    ///< variance added per step
  double wMotion_ = 0, wVertical_ = 0, wRest_ = 0;  ///< measurement variances
  Eigen::Vector3d bias_ = Eigen::Vector3d::Zero();
  Eigen::Matrix3d p_ = Eigen::Matrix3d::Zero();
  ButterworthLowPass<9> rotationLp_;  ///< R low-passed like the specific force
  ButterworthLowPass<2> driftLp_;     ///< horizontal part of R b, low-passed the same way
};

}  // namespace magcal::heading
