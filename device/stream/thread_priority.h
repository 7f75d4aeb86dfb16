#pragma once
// Raising the calling thread's scheduling priority where the system allows it, so a reader of a
// live device is not starved by a parallel build: first SCHED_RR at a low real-time priority,
// else a lower nice value, else nothing. Never fails; the outcome is returned as text for the
// statistics. MAGCAL_NO_PRIORITY=1 turns it off (to measure without it).
#include <string>

namespace magcal::device {

/// E.g. "SCHED_RR 10", "nice -10", or "normal (Operation not permitted)".
std::string raiseThreadPriority();

}  // namespace magcal::device
