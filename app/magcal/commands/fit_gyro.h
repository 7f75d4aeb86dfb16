#pragma once
// magcal fit: the gyroscope and time columns of a CSV input, so the fit can take the hard iron
// from rotation (core/calibration/gyro_hard_iron.h). Optional columns: when they are missing or
// unusable the fit runs without them and a note says why.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/io/magnetometer_reader.h"

namespace magcal::cli {

struct GyroColumns {
  std::vector<Eigen::Vector3d> gyro;  ///< rad/s (deg/s columns converted), empty when unusable
  std::vector<double> time;           ///< s
  std::string note;                   ///< why they were not used (empty when used or absent)
};

/// Columns gyr_x / gyro_x / gx / "Gyroscope X (deg/s)" ... and t_s / time / t / "Time (s)" /
/// time_ms. Units: rad/s unless the name says deg/s or dps; seconds unless it says ms.
GyroColumns gyroColumnsOf(const io::MagnetometerData& data);

}  // namespace magcal::cli
