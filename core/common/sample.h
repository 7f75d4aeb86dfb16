#pragma once
// One decoded measurement from any device, as it travels from a codec to the collectors and views.
// Every field a protocol does not carry stays empty; units are SI except where noted.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <limits>
#include <optional>

namespace magcal {

struct Sample {
  double hostTime = 0.0;  ///< s, monotonic host clock when the bytes arrived
  double deviceTime = std::numeric_limits<double>::quiet_NaN();  ///< s, device clock, NaN if none
  std::optional<std::uint32_t> counter;         ///< device packet counter (wraps per protocol)
  std::optional<Eigen::Vector3d> mag;           ///< magnetic field, uT (or device units, e.g. Xsens a.u.)
  std::optional<Eigen::Vector3d> acc;           ///< specific force, m/s^2
  std::optional<Eigen::Vector3d> gyr;           ///< angular rate, rad/s
  std::optional<Eigen::Quaterniond> orientation;  ///< body to ENU
  std::optional<Eigen::Vector3d> eulerDeg;      ///< roll, pitch, yaw in degrees, as the device reports
  std::optional<double> headingDeg;             ///< heading 0..360, clockwise from north
  std::optional<double> temperature;            ///< deg C
  std::optional<std::uint32_t> status;          ///< device status word
};

}  // namespace magcal
