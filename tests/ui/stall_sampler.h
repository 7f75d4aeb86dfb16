// Diagnostic for rare GUI-thread stalls (issue 12, the one-hour live run): a stall that happens
// once in ten minutes cannot be found with a profiler's averages. While the GUI thread's event
// loop has not ticked for kLateMs, a watcher thread interrupts it every kSampleEveryMs with a
// signal whose handler records its call stack, and reads whether the thread was running or
// waiting. When the loop ticks again after a stall longer than kReportMs, the samples are
// appended to a text file as backtrace_symbols lines (module(symbol+offset) or module(+offset),
// which addr2line resolves for the project's own code).
#pragma once

#include <QObject>
#include <QString>
#include <QTimer>
#include <atomic>
#include <cstdio>
#include <thread>

namespace magcal::test {

class StallSampler : public QObject {
 public:
  /// Constructed on the GUI thread: that is the thread it samples. Writes to `path`.
  explicit StallSampler(const QString& path);
  ~StallSampler() override;
  StallSampler(const StallSampler&) = delete;
  StallSampler& operator=(const StallSampler&) = delete;

  [[nodiscard]] int stallsReported() const { return reported_.load(); }

 private:
  void watch();
  void sampleGuiThread(int sampleIndex, double lateMs);
  void report(double stallMs, double atS, int samples, long majorFaults);

  QTimer heartbeat_;
  std::atomic<long long> lastTickNs_{0};
  std::atomic<long> lastTickMajorFaults_{0};  // the GUI thread's, read at each tick
  std::atomic<bool> stop_{false};
  std::atomic<int> reported_{0};
  long long startNs_ = 0;
  int guiTid_ = 0;
  std::FILE* out_ = nullptr;
  std::thread watcher_;
};

}  // namespace magcal::test
