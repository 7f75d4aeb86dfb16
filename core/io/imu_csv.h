#pragma once
// Reads a 9-axis IMU recording from CSV: t (or t_s, seconds), mag_x..mag_z, acc_x..acc_z (m/s^2),
// gyr_x..gyr_z (rad/s), in the file's own body axes; other columns are ignored. A row whose field
// cells are empty or nan has no field sample; every other cell must be a number.
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

namespace magcal::io {

struct ImuRecording {
  std::string source;
  std::vector<long> lines;  ///< source line of each sample
  std::vector<double> t;    ///< s, strictly increasing
  std::vector<std::optional<Eigen::Vector3d>> mag;
  std::vector<Eigen::Vector3d> acc, gyr;
};

/// Throws magcal::InputError naming the file, line and column for a missing column, a cell that is
/// not a number, time that does not increase, or fewer than two samples.
[[nodiscard]] ImuRecording parseImuCsv(const std::string& text, const std::string& source);
[[nodiscard]] ImuRecording readImuCsv(const std::string& path);

}  // namespace magcal::io
