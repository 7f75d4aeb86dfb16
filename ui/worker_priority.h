#pragma once
// Long jobs (fit, heading preparation, training, write-back) run on pool threads. On a loaded
// machine a busy worker competes with the GUI thread for the same cores; lowering the worker's
// nice value lets the GUI thread win every time it has an event to handle.
namespace magcal::ui {

/// Call at the start of a worker job; affects only the calling thread (Linux nice is per thread).
void lowerCurrentThreadPriority();

}  // namespace magcal::ui
