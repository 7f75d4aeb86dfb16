#pragma once
// Host side of the Xsens configuration exchange over a running stream: GoToConfig (MTData2 still
// in flight is ignored), ReqDID, then the optional ReqProductCode, ReqFWRev, ReqHardwareVersion
// (a device that refuses one, or does not answer, is noted and the set-up goes on),
// SetOutputConfiguration with the ack compared against what was asked, GoToMeasurement (also
// after a failed configuration, so the device is not left silent in config state). Error
// messages from the device are reported with their meaning.
#include <cstdint>
#include <string>
#include <vector>

#include "device/codecs/xsens_messages.h"
#include "device/stream/stream_reader.h"

namespace magcal::device {

struct XsensSetupResult {
  bool ok = false;
  std::uint32_t deviceId = 0;
  std::string productCode;         ///< empty if the device refused or did not answer
  std::string firmwareRevision;    ///< "1.8.2" (build and svn revision after, when sent)
  std::string hardwareVersion;     ///< "2.0"
  std::vector<std::string> notes;  ///< optional requests refused or unanswered (not failures)
  std::vector<codec::xsens::OutputConfig> applied;  ///< what the device acknowledged
  std::vector<std::string> problems;                ///< which step failed and why
};

/// What the workstation needs from a reference: counter, time, quaternion, acc, gyro, field,
/// status word, all in float32 at `rateHz`.
[[nodiscard]] std::vector<codec::xsens::OutputConfig> referenceOutputs(std::uint16_t rateHz);

[[nodiscard]] XsensSetupResult configureXsens(
    StreamReader& stream, const std::vector<codec::xsens::OutputConfig>& outputs,
    int timeoutMs = 1000);

}  // namespace magcal::device
