#pragma once
// Hands decoded samples from a reader thread to any consumer (the GUI polls at 30-60 Hz, the CLI
// writes CSV). Bounded: when nobody drains it the oldest samples go first and are counted, so a
// stalled consumer can never grow memory without limit or block the reader.
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <mutex>
#include <vector>

#include "core/common/sample.h"

namespace magcal::device {

class SampleQueue {
 public:
  explicit SampleQueue(std::size_t capacity = 1 << 17) : capacity_(capacity) {}

  void push(const Sample& sample) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (queue_.size() >= capacity_) {
        queue_.pop_front();
        ++overflowed_;
      }
      queue_.push_back(sample);
    }
    ready_.notify_all();
  }

  /// Everything queued since the last call (possibly nothing); never blocks on the reader.
  [[nodiscard]] std::vector<Sample> takeAll() {
    std::lock_guard<std::mutex> lock(mutex_);
    std::vector<Sample> out(queue_.begin(), queue_.end());
    queue_.clear();
    return out;
  }

  /// Waits up to timeoutMs for at least one sample, then takes everything queued.
  [[nodiscard]] std::vector<Sample> waitAndTake(int timeoutMs) {
    std::unique_lock<std::mutex> lock(mutex_);
    ready_.wait_for(lock, std::chrono::milliseconds(timeoutMs), [&] { return !queue_.empty(); });
    std::vector<Sample> out(queue_.begin(), queue_.end());
    queue_.clear();
    return out;
  }

  [[nodiscard]] std::size_t size() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return queue_.size();
  }
  /// Samples dropped because the queue was full.
  [[nodiscard]] std::uint64_t overflowed() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return overflowed_;
  }

 private:
  mutable std::mutex mutex_;
  std::condition_variable ready_;
  std::deque<Sample> queue_;
  std::size_t capacity_;
  std::uint64_t overflowed_ = 0;
};

}  // namespace magcal::device
