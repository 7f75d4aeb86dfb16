#pragma once
// Writing a calibration file's content into a device, verified by read-back: shared by
// `magcal write-cal` and `magcal history rollback`.
#include <string>

#include "core/io/calibration_file.h"
#include "device/writeback/write_result.h"

namespace magcal::cli {

struct DeviceWriteTarget {
  std::string protocol;  ///< motioncal | mahrs (UsageError otherwise)
  std::string port;
  int baud = 115200;
  int answerTimeoutMs = 1500;
};

/// Throws UsageError for a protocol that cannot be written, InputError(source) for a calibration
/// not in uT. The caller checks the verdict first; this sends whatever it is given as validated.
void checkWritable(const DeviceWriteTarget& target, const io::CalibrationFile& file,
                   const std::string& source);

/// Opens the port, writes and verifies; the result names the failing step. TransportError when
/// the port cannot be opened.
device::WriteResult writeCalibrationToDevice(const DeviceWriteTarget& target,
                                             const io::CalibrationFile& file);

}  // namespace magcal::cli
