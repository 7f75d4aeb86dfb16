#pragma once
// Live mode reads devices at up to 1 kHz and redraws at 30 Hz; a page fault that has to read a
// library's code back from disk stalls the GUI thread for tens of milliseconds. Kernels reclaim
// pages a process has not touched for a while (on the project's test VM a DAMON "pageout" scheme
// drops file pages idle for 60 s, see docs/workstation.md), and the code behind a rare event (an
// axis re-layout, a chart rescale) is exactly such a page. Locking the pages the process has
// touched keeps them in RAM, as real-time audio programs do.
#include <string>

namespace magcal::ui {

enum class ResidentLock {
  Locked,        // pages touched from now on (and already resident) stay in RAM
  NotPermitted,  // no CAP_IPC_LOCK and a finite RLIMIT_MEMLOCK: left as it was
  Failed,        // mlockall refused (the reason is in `detail`)
};

struct ResidentLockResult {
  ResidentLock outcome = ResidentLock::NotPermitted;
  std::string detail;
};

/// Once per process (later calls return the first result): mlockall(MCL_CURRENT | MCL_FUTURE |
/// MCL_ONFAULT) where it cannot make a later allocation fail, that is with CAP_IPC_LOCK or an
/// unlimited RLIMIT_MEMLOCK. MCL_ONFAULT locks pages as they are touched, so nothing is read in
/// or allocated ahead. MAGCAL_NO_MEMORY_LOCK=1 turns it off (for measuring its effect).
ResidentLockResult keepTouchedPagesResident();

/// MAGCAL_NO_MEMORY_LOCK is set to anything but empty or "0" (the one rule the lock and its test
/// read the variable by).
bool memoryLockTurnedOff();

}  // namespace magcal::ui
