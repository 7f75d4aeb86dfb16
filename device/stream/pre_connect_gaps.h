#pragma once
// Counter gaps that are history, not loss. A device that streamed before the port was opened has
// frames waiting in its own or the adapter's buffer (a USB bridge, the simulator's UART outbox);
// they arrive first, in a burst, and the next frame the device makes after them carries a counter
// far ahead: the frames in between were sent before anybody listened. The decoder counts that
// jump as lost frames ("3004 lost frames" the moment one connects). This filter recognises such a
// gap and takes the counter baseline from the frame after it instead.
#include <cstdint>
#include <optional>

#include "core/common/sample.h"

namespace magcal::device {

struct PreConnectGapOptions {
  /// How long after the first byte the connect-time backlog may still be arriving. Measured: with
  /// the simulator's 64 KiB outbox full (1 kHz, 2.5 s unread, on a pseudo-terminal) the first
  /// fresh frame came 16 ms after the first byte (tests/device/device_stream_backlog_test.cpp
  /// prints it, on the shared 2-core machine at load ~20); FTDI / CP210x bridges hold at most a
  /// few KiB, sent within one 16 ms latency-timer period. 2 s leaves room for a host busy while
  /// it connects. 0 turns the filter off (replays: their gaps all count).
  double windowS = 2.0;
  /// A gap is history only when the device clock jumped across it by this much more than the
  /// host clock did between the two frames' arrivals: frames lost in transit while we listen span
  /// the same time on both clocks (up to USB latency, 50 ms read polls and 100 ppm crystals).
  double clockJumpS = 0.25;
};

class PreConnectGapFilter {
 public:
  explicit PreConnectGapFilter(PreConnectGapOptions options = {}) : options_(options) {}
  /// Called for every decoded sample with the decoder's running totals, which already include a
  /// gap between the previous sample and this one.
  void observe(const Sample& sample, std::uint64_t lostFrames, std::uint64_t counterGaps);
  /// Frames and gaps that were history from before the connection (not counted as lost).
  [[nodiscard]] std::uint64_t excludedFrames() const { return excludedFrames_; }
  [[nodiscard]] std::uint64_t excludedGaps() const { return excludedGaps_; }

 private:
  PreConnectGapOptions options_;
  std::optional<double> firstHostTime_;
  double previousHost_ = 0.0, previousDevice_ = 0.0;
  std::uint64_t lastLost_ = 0, lastGaps_ = 0;
  std::uint64_t excludedFrames_ = 0, excludedGaps_ = 0;
};

}  // namespace magcal::device
