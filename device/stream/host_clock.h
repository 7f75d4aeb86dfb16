#pragma once
// The one host clock every chunk and sample is stamped with: monotonic (never jumps with NTP),
// in seconds. Shared by reader threads, the recorder and latency measurements.
#include <chrono>

namespace magcal::device {

inline double hostNow() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace magcal::device
