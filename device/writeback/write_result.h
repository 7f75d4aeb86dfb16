#pragma once
// The outcome of a calibration write: success, or exactly which step failed and why. Nothing is
// ever written unless the caller states that the calibration passed validation.
#include <cstdint>
#include <string>
#include <vector>

namespace magcal::device {

enum class WriteFailure {
  None,
  NotValidated,      ///< refused before sending anything
  NoAnswer,          ///< the device did not answer a request in time
  DeviceVanished,    ///< the port went away (unplugged, power loss) during the write
  Rejected,          ///< the device answered with a Nack / error code
  ReadBackMismatch,  ///< what the device holds differs from what was sent
  EchoMismatch,      ///< MotionCal Cal1:/Cal2: echoes differ from the packet
  LinkError,         ///< the port refused the bytes
};
[[nodiscard]] const char* failureName(WriteFailure f);

struct WriteResult {
  WriteFailure failure = WriteFailure::None;
  std::string reason;              ///< one sentence naming the step and the cause
  std::vector<std::string> steps;  ///< what was done, in order, for the report
  std::uint32_t generation = 0;    ///< mahrs: active generation after the commit
  [[nodiscard]] bool ok() const { return failure == WriteFailure::None; }
};

struct WriteOptions {
  bool validationPassed = false;  ///< must be true, else nothing is sent
  int answerTimeoutMs = 1500;     ///< per request
  int attempts = 3;               ///< MotionCal: packet resends until the echo matches
};

}  // namespace magcal::device
