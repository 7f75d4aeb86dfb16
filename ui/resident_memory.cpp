#include "ui/resident_memory.h"

#include <sys/mman.h>
#include <sys/resource.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <mutex>

namespace magcal::ui {
namespace {

constexpr int kCapIpcLock = 14;  // linux/capability.h: CAP_IPC_LOCK

// The effective capability set from /proc/self/status ("CapEff:\t<hex>").
bool hasIpcLockCapability() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind("CapEff:", 0) != 0) continue;
    const unsigned long long caps = std::strtoull(line.c_str() + 7, nullptr, 16);
    return (caps >> kCapIpcLock) & 1ULL;
  }
  return false;
}

// With a finite limit and no capability, MCL_FUTURE would make every mapping past the limit fail
// (malloc returning null deep inside Qt or VTK), so the lock is taken only when it cannot.
bool lockCannotExhaustLimit() {
  if (hasIpcLockCapability()) return true;
  rlimit limit{};
  return getrlimit(RLIMIT_MEMLOCK, &limit) == 0 && limit.rlim_cur == RLIM_INFINITY;
}

ResidentLockResult lockOnce() {
  if (memoryLockTurnedOff())
    return {ResidentLock::NotPermitted, "turned off by MAGCAL_NO_MEMORY_LOCK"};
  if (!lockCannotExhaustLimit())
    return {ResidentLock::NotPermitted,
            "needs CAP_IPC_LOCK or an unlimited memlock limit (ulimit -l unlimited)"};
  if (mlockall(MCL_CURRENT | MCL_FUTURE | MCL_ONFAULT) != 0)
    return {ResidentLock::Failed, std::string("mlockall: ") + std::strerror(errno)};
  return {ResidentLock::Locked, "pages touched by the process stay in RAM"};
}

}  // namespace

bool memoryLockTurnedOff() {
  const char* off = std::getenv("MAGCAL_NO_MEMORY_LOCK");
  return off && *off && std::strcmp(off, "0") != 0;
}

ResidentLockResult keepTouchedPagesResident() {
  static std::once_flag once;
  static ResidentLockResult result;
  std::call_once(once, [] { result = lockOnce(); });
  return result;
}

}  // namespace magcal::ui
