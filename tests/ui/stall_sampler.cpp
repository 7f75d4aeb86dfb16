#include "stall_sampler.h"

#include "proc_stat.h"

#include <execinfo.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <chrono>
#include <cstring>

namespace magcal::test {
namespace {

// A tick is 2 ms apart; a frame of the live dashboard takes 20-30 ms (soak figures,
// docs/workstation.md), so sampling starts only once a pass runs past most frames.
constexpr long long kLateMs = 30;
constexpr long long kSampleEveryMs = 3;
constexpr double kReportMs = 45.0;  // just under the 50 ms limit
constexpr int kMaxSamples = 64;     // 190 ms of stall at kSampleEveryMs
constexpr int kMaxFrames = 48;

struct Stack {
  void* frames[kMaxFrames];
  std::atomic<int> depth{-1};  // -1 until the handler has run
  double lateMs = 0;
  char state = '?';                       // from /proc: R running or runnable, S/D waiting
  unsigned long long majorFaults = 0;     // pages the thread has read back from disk so far
  long long onCpuNs = 0, runQueueNs = 0;  // /proc schedstat: ran, and runnable but not running
};
Stack gStacks[kMaxSamples];
std::atomic<int> gCurrent{0};

void recordStack(int) {
  Stack& s = gStacks[gCurrent.load()];
  s.depth.store(backtrace(s.frames, kMaxFrames));
}

long long nowNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

// Time the thread has run on a CPU and waited for one while runnable (ns, since it started).
void schedStat(int tid, long long& onCpuNs, long long& runQueueNs) {
  char path[64];
  std::snprintf(path, sizeof path, "/proc/self/task/%d/schedstat", tid);
  std::FILE* f = std::fopen(path, "r");
  if (!f) return;
  if (std::fscanf(f, "%lld %lld", &onCpuNs, &runQueueNs) != 2) onCpuNs = runQueueNs = 0;
  std::fclose(f);
}

const int kSignal = SIGRTMIN + 5;

// Major page faults of the calling thread (a syscall of about a microsecond, cheap per tick).
long threadMajorFaults() {
  rusage usage{};
  return getrusage(RUSAGE_THREAD, &usage) == 0 ? usage.ru_majflt : 0;
}

}  // namespace

StallSampler::StallSampler(const QString& path) {
  out_ = std::fopen(path.toLocal8Bit().constData(), "a");
  guiTid_ = static_cast<int>(syscall(SYS_gettid));
  void* warm[4];
  backtrace(warm, 4);  // loads the unwinder now, not inside the first signal
  struct sigaction action {};
  action.sa_handler = recordStack;
  action.sa_flags = SA_RESTART;
  sigemptyset(&action.sa_mask);
  sigaction(kSignal, &action, nullptr);
  startNs_ = nowNs();
  lastTickNs_ = startNs_;
  heartbeat_.setInterval(2);
  heartbeat_.setTimerType(Qt::PreciseTimer);
  QObject::connect(&heartbeat_, &QTimer::timeout, this, [this] {
    lastTickMajorFaults_ = threadMajorFaults();
    lastTickNs_ = nowNs();
  });
  heartbeat_.start();
  watcher_ = std::thread([this] { watch(); });
}

StallSampler::~StallSampler() {
  stop_ = true;
  watcher_.join();
  signal(kSignal, SIG_DFL);
  if (out_) std::fclose(out_);
}

void StallSampler::watch() {
  int samples = 0;
  long long stallTick = 0;  // the tick the current stall started after
  long faultsAtStallStart = 0;
  while (!stop_) {
    std::this_thread::sleep_for(std::chrono::milliseconds(kSampleEveryMs));
    const long long tick = lastTickNs_.load();
    const double lateMs = (nowNs() - tick) / 1e6;
    if (lateMs > kLateMs) {
      if (tick != stallTick)
        samples = 0, stallTick = tick, faultsAtStallStart = lastTickMajorFaults_.load();
      if (samples < kMaxSamples) sampleGuiThread(samples++, lateMs);
    } else if (stallTick != 0 && tick != stallTick) {
      // The loop ticked again: the stall lasted from stallTick to the first tick after it.
      const double stallMs = (tick - stallTick) / 1e6;
      if (stallMs > kReportMs)
        report(stallMs, (stallTick - startNs_) / 1e9, samples,
               lastTickMajorFaults_.load() - faultsAtStallStart);
      stallTick = 0, samples = 0;
    }
  }
}

void StallSampler::sampleGuiThread(int sampleIndex, double lateMs) {
  Stack& s = gStacks[sampleIndex];
  s.depth = -1;
  s.lateMs = lateMs;
  char path[64];
  std::snprintf(path, sizeof path, "/proc/self/task/%d/stat", guiTid_);
  const ProcStat stat = readProcStat(path);
  s.state = stat.state;
  s.majorFaults = stat.majorFaults;
  schedStat(guiTid_, s.onCpuNs, s.runQueueNs);
  gCurrent = sampleIndex;
  syscall(SYS_tgkill, getpid(), guiTid_, kSignal);
  // The handler runs as soon as the kernel schedules the GUI thread; wait for it briefly.
  for (int i = 0; i < 20 && s.depth.load() < 0; ++i)
    std::this_thread::sleep_for(std::chrono::microseconds(100));
}

void StallSampler::report(double stallMs, double atS, int samples, long majorFaults) {
  ++reported_;
  if (!out_) return;
  // Major faults are the GUI thread's own, from the last tick before the stall to the first after.
  std::fprintf(out_, "=== stall %.1f ms at %.3f s, %d samples, %ld major page faults\n", stallMs,
               atS, samples, majorFaults);
  for (int i = 0; i < samples; ++i) {
    const Stack& s = gStacks[i];
    // CPU and run-queue time since the first sample: work of its own, or waiting for a core.
    std::fprintf(out_,
                 "--- sample %d late %.1f ms state %c on-cpu %+.1f ms run-queue %+.1f ms "
                 "major-faults %+lld\n",
                 i, s.lateMs, s.state, (s.onCpuNs - gStacks[0].onCpuNs) / 1e6,
                 (s.runQueueNs - gStacks[0].runQueueNs) / 1e6,
                 static_cast<long long>(s.majorFaults - gStacks[0].majorFaults));
    std::fflush(out_);
    if (s.depth > 0) backtrace_symbols_fd(s.frames, s.depth, fileno(out_));
  }
  std::fflush(out_);
}

}  // namespace magcal::test
