#pragma once
// Host side of the calibration write, over a running StreamReader (its thread decodes the
// answers while this thread sends):
//  - MotionCal boards: the 68-byte packet, then the Cal1:/Cal2: echoes must match what was sent
//    (resent up to `attempts` times);
//  - mahrs: device info, status, CalBegin, CalWrite chunks (each acked), read back the staging
//    slot and compare bytes and CRC-32, CalCommit, then status and the active slot read back.
#include <optional>

#include "core/calibration/calibration.h"
#include "device/codecs/mahrs_messages.h"
#include "device/codecs/motioncal_messages.h"
#include "device/stream/stream_reader.h"
#include "device/writeback/write_result.h"

namespace magcal::device {

/// The MotionCal packet's content for a calibration in uT (accel/gyro offsets zero).
[[nodiscard]] codec::motioncal::Calibration toMotionCal(const Calibration& calibration);
/// The mahrs image for a calibration; instrument parameters stay neutral unless given.
[[nodiscard]] codec::mahrs::CalibrationImage toMahrsImage(const Calibration& calibration);

[[nodiscard]] WriteResult writeMotionCal(StreamReader& stream,
                                         const codec::motioncal::Calibration& calibration,
                                         const WriteOptions& options);
[[nodiscard]] WriteResult writeMahrs(StreamReader& stream,
                                     const codec::mahrs::CalibrationImage& image,
                                     const WriteOptions& options);

/// Reads the active calibration of a mahrs device (nullopt and `why` filled when it cannot).
[[nodiscard]] std::optional<codec::mahrs::CalibrationImage> readActiveMahrs(
    StreamReader& stream, int timeoutMs, std::string& why, std::uint32_t* generation = nullptr);

}  // namespace magcal::device
