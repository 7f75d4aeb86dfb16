#pragma once
// The correction every part of the workstation applies: calibrated = softIron * (raw - hardIron).
// softIron is the symmetric W (it does not rotate the sensor frame); calibrated samples then lie on
// a sphere of radius fieldStrength. Fit results, files, device write-back and the GUI share this
// type.
#include <Eigen/Core>
#include <string>

namespace magcal {

struct Calibration {
  Eigen::Vector3d hardIron = Eigen::Vector3d::Zero();      ///< in the raw input unit
  Eigen::Matrix3d softIron = Eigen::Matrix3d::Identity();  ///< symmetric W, row-major in files
  double fieldStrength = 50.0;                             ///< R, radius of the calibrated sphere
  std::string unit = "uT";                                 ///< unit of raw input and of R

  [[nodiscard]] Eigen::Vector3d apply(const Eigen::Vector3d& raw) const {
    return softIron * (raw - hardIron);
  }
};

}  // namespace magcal
