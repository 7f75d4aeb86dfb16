#include "device/stream/thread_priority.h"

#include <pthread.h>
#include <sched.h>
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>

namespace magcal::device {
namespace {

// Real-time priorities are above every normal thread (a compiler, the GUI) and the ones used
// here below the kernel's interrupt threads (50), so the serial driver itself still runs first.
// The threads sleep in poll() or on a condition between chunks, so they take little CPU even at
// this priority (and Linux's RT throttling keeps 5 % for normal threads whatever happens).
// Fallback without CAP_SYS_NICE / RLIMIT_RTPRIO: a nice value an unprivileged user may lower to
// only with RLIMIT_NICE, so this also often fails; it is tried because it costs nothing.
constexpr int kNiceValue = -10;

}  // namespace

std::string raiseThreadPriority(int realtimePriority) {
  if (const char* off = std::getenv("MAGCAL_NO_PRIORITY"); off && *off && *off != '0')
    return "normal (MAGCAL_NO_PRIORITY)";
  sched_param param{};
  param.sched_priority = realtimePriority;
  const int rt = pthread_setschedparam(pthread_self(), SCHED_RR, &param);
  if (rt == 0) return "SCHED_RR " + std::to_string(realtimePriority);
  // setpriority on a thread id changes only this thread on Linux.
  const auto tid = static_cast<id_t>(::syscall(SYS_gettid));
  if (::setpriority(PRIO_PROCESS, tid, kNiceValue) == 0)
    return "nice " + std::to_string(kNiceValue);
  return std::string("normal (") + std::strerror(rt) + ")";
}

}  // namespace magcal::device
