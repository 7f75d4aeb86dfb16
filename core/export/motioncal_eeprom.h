#pragma once
// The 68-byte calibration image NXP/PJRC MotionCal sends and Adafruit_Sensor_Calibration_EEPROM
// stores (saveCalibration/loadCalibration): magic 0x75 0x54; 16 little-endian float32 =
// accelerometer zero-g [3] (m/s^2), gyro zero-rate [3] (rad/s), mag hard iron [3] (uT),
// field strength (uT), soft iron W00 W11 W22 W01 W02 W12; CRC-16/MODBUS, low byte first, over
// bytes 0..65. The board applies m = softiron * (raw_uT - hardiron).
#include <array>
#include <cstdint>

#include "core/export/export_correction.h"

namespace magcal::exporting {

inline constexpr std::size_t kMotionCalImageSize = 68;

/// Accelerometer and gyro offsets are written as zero: magcal calibrates the magnetometer only,
/// and the image replaces a board's whole stored calibration.
[[nodiscard]] std::array<std::uint8_t, kMotionCalImageSize> motionCalEepromImage(
    const Eigen::Matrix3d& symmetricMatrix, const MicroteslaCorrection& correction);

/// CRC-16/MODBUS (reflected poly 0xA001, init 0xFFFF): the image's checksum.
[[nodiscard]] std::uint16_t crc16Modbus(const std::uint8_t* data, std::size_t size);

}  // namespace magcal::exporting
