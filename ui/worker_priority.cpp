#include "ui/worker_priority.h"

#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

namespace magcal::ui {

void lowerCurrentThreadPriority() {
  // Best effort: a failure leaves the thread at normal priority, which is still correct.
  (void)setpriority(PRIO_PROCESS, static_cast<id_t>(syscall(SYS_gettid)), 10);
}

}  // namespace magcal::ui
