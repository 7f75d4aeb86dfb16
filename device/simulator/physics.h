#pragma once
// What the simulated sensors measure: the Earth field and gravity seen in the body frame, distorted
// by core's sensor error model (core/calibration/error_model.h) and noise. The AHRS reports the raw
// distorted field in uT (FRD axes); the Xsens reference reports its own calibrated field in a.u.,
// attitude body(FLU)-to-ENU, in its FLU sensor axes, as a real MTi does.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <random>

#include "core/calibration/error_model.h"
#include "device/simulator/motion.h"

namespace magcal::sim {

struct EarthField {
  double strengthUt = 50.0;
  double inclinationDeg = 64.0;
  double declinationDeg = 3.0;
  [[nodiscard]] Eigen::Vector3d ned() const;
};

struct AhrsReading {
  Eigen::Vector3d mag, acc, gyr;  ///< uT (raw), m/s^2, rad/s; FRD
  double temperatureC = 25.0;
};

struct ReferenceReading {
  Eigen::Quaterniond fluToEnu;    ///< attitude as the MTi reports it
  Eigen::Vector3d eulerDeg;       ///< roll, pitch, yaw of fluToEnu (Xsens ENU convention)
  Eigen::Vector3d mag, acc, gyr;  ///< a.u., m/s^2, rad/s; FLU
};

/// A plausible small-board error model (hard iron ~ tens of uT, a few % scale/soft iron), seeded.
[[nodiscard]] ErrorModel typicalAhrsErrors(unsigned seed, bool softIronPiece);

class Physics {
 public:
  Physics(const ErrorModel& ahrsErrors, EarthField field, unsigned seed);
  [[nodiscard]] AhrsReading ahrs(const Pose& pose);
  [[nodiscard]] ReferenceReading reference(const Pose& pose);
  [[nodiscard]] const ErrorModel& ahrsErrors() const { return errors_; }
  [[nodiscard]] const EarthField& field() const { return field_; }

 private:
  Eigen::Vector3d noise(double sigma);
  ErrorModel errors_;
  EarthField field_;
  std::mt19937 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
};

}  // namespace magcal::sim
