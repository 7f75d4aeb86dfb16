#pragma once
// Rest detection of the robust attitude filter: the unit is at rest when, for restMinS seconds,
// neither the rate nor the specific force leaves a small band around its own 0.5 s low-pass, and
// the low-passed rate is small enough to be a bias. At rest that low-passed rate is the gyro bias.
#include <Eigen/Core>

#include "core/heading/butterworth_lowpass.h"
#include "core/heading/robust_attitude_options.h"

namespace magcal::heading {

class RestDetector {
 public:
  RestDetector() = default;
  RestDetector(const RobustAttitudeOptions& options, double periodS);

  void updateGyro(const Eigen::Vector3d& gyr);
  void updateAcc(const Eigen::Vector3d& acc);

  [[nodiscard]] bool atRest() const { return atRest_; }
  /// Low-passed rate (rad/s), the bias measurement at rest; also tells whether the unit turns.
  [[nodiscard]] const Eigen::Vector3d& lowPassedRate() const { return gyrLp_.output(); }

 private:
  RobustAttitudeOptions opt_;
  double periodS_ = 1;
  ButterworthLowPass<3> gyrLp_, accLp_;
  double restS_ = 0;
  bool atRest_ = false;
};

}  // namespace magcal::heading
