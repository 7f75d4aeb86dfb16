#include "device/writeback/write_result.h"

namespace magcal::device {

const char* failureName(WriteFailure f) {
  switch (f) {
    case WriteFailure::None:
      return "ok";
    case WriteFailure::NotValidated:
      return "not validated";
    case WriteFailure::NoAnswer:
      return "no answer";
    case WriteFailure::DeviceVanished:
      return "device vanished";
    case WriteFailure::Rejected:
      return "rejected by device";
    case WriteFailure::ReadBackMismatch:
      return "read-back mismatch";
    case WriteFailure::EchoMismatch:
      return "echo mismatch";
    case WriteFailure::LinkError:
      return "link error";
  }
  return "?";
}

}  // namespace magcal::device
