#pragma once
// One reader of a /proc stat line (the process's /proc/self/stat or a thread's
// /proc/self/task/TID/stat) for the soak test and its stall sampler.

namespace magcal::test {

struct ProcStat {
  bool valid = false;
  char state = '?';                    ///< R running, S sleeping, D waiting for I/O, ...
  double cpuSeconds = 0;               ///< user + system
  unsigned long long majorFaults = 0;  ///< pages read back from disk: each one a stall
};

/// All zero with valid false when the file cannot be read or parsed.
ProcStat readProcStat(const char* statPath);

}  // namespace magcal::test
