#pragma once
// MotionCal / Adafruit board protocol message types (text lines board -> PC, 68-byte packet PC ->
// board).
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <string>
#include <variant>

namespace magcal::codec::motioncal {

/// The calibration a MotionCal packet carries; board applies softIron * (raw_uT - hardIron).
struct Calibration {
  Eigen::Vector3d accelZeroG = Eigen::Vector3d::Zero();    ///< m/s^2
  Eigen::Vector3d gyroZeroRate = Eigen::Vector3d::Zero();  ///< rad/s
  Eigen::Vector3d hardIron = Eigen::Vector3d::Zero();      ///< uT
  double fieldUt = 50.0;                                   ///< geomagnetic field magnitude, uT
  Eigen::Matrix3d softIron = Eigen::Matrix3d::Identity();  ///< symmetric (only 6 values travel)
};

/// `Cal1:` echo: accel_zerog[3], gyro_zerorate[3], mag_hardiron[3], mag_field.
struct Cal1Echo {
  std::array<double, 10> values{};
};
/// `Cal2:` echo: mag_softiron[9], row-major.
struct Cal2Echo {
  std::array<double, 9> values{};
};
/// The 68-byte packet (decoded on the board side, e.g. by the simulator).
struct CalPacket {
  Calibration calibration;
};
/// Any other complete text line (e.g. "Wrote calibration"), for logs.
struct TextLine {
  std::string text;
};

struct Message {
  double hostTime = 0.0;
  std::variant<Cal1Echo, Cal2Echo, CalPacket, TextLine> body;
};

}  // namespace magcal::codec::motioncal
