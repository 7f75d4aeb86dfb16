#pragma once
// Raising the calling thread's scheduling priority where the system allows it, so a reader of a
// live device is not starved by a parallel build: first SCHED_RR at a low real-time priority,
// else a lower nice value, else nothing. Never fails; the outcome is returned as text for the
// statistics. MAGCAL_NO_PRIORITY=1 turns it off (to measure without it). Measured effect:
// docs/device-layer.md, "Tests and measurements" (the soak under a parallel build).
#include <string>

namespace magcal::device {

/// Real-time priorities used: readers and simulated devices above decode threads, all of them
/// low among real-time priorities (kernel interrupt threads run at 50).
constexpr int kReaderPriority = 10;
constexpr int kDecoderPriority = 5;

/// E.g. "SCHED_RR 10", "nice -10", or "normal (Operation not permitted)".
std::string raiseThreadPriority(int realtimePriority = kReaderPriority);

}  // namespace magcal::device
