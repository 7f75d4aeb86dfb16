#pragma once
// One reader thread per port: reads chunks from a transport, stamps each with the monotonic host
// time, optionally records it raw, feeds the codec and queues the decoded samples and messages.
// A vanished device stops the thread with the reason kept in the statistics; everything decoded
// before stays in the queue.
#include <atomic>
#include <condition_variable>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "device/codecs/decoder.h"
#include "device/stream/pre_connect_gaps.h"
#include "device/stream/sample_queue.h"
#include "device/stream/stream_stats.h"
#include "device/transport/transport.h"

namespace magcal::device {

class Recorder;

struct StreamOptions {
  std::size_t queueCapacity = 1 << 17;
  int pollMs = 50;                ///< longest a read blocks, bounds stop() and disconnect latency
  Recorder* recorder = nullptr;   ///< raw bytes go here too when set
  std::uint8_t recorderPort = 0;  ///< index of this port in the recording
  /// Called on the reader thread for every sample, before it is queued (keep it short).
  std::function<void(const Sample&)> onSample;
  /// Counter gaps in the backlog a device sent before the port was opened are not lost frames.
  PreConnectGapOptions preConnect;
};

class StreamReader {
 public:
  StreamReader(std::unique_ptr<Transport> transport, std::unique_ptr<codec::Decoder> decoder,
               StreamOptions options = {});
  ~StreamReader();
  StreamReader(const StreamReader&) = delete;
  StreamReader& operator=(const StreamReader&) = delete;

  void start();
  /// Stops the thread and closes the port; decoded data stays available.
  void stop();

  [[nodiscard]] SampleQueue& samples() { return samples_; }
  [[nodiscard]] StreamStats stats() const;
  [[nodiscard]] bool running() const { return running_; }

  /// Messages (acks, echoes, config answers) decoded so far and not yet taken.
  [[nodiscard]] std::vector<codec::Message> takeMessages();
  /// Waits until a message satisfying `match` is queued (returns and removes it; others stay),
  /// the timeout expires or the device vanishes (nullopt).
  std::optional<codec::Message> waitForMessage(
      const std::function<bool(const codec::Message&)>& match, int timeoutMs);

  /// Sends bytes to the device from the caller's thread (one writer thread besides the reader).
  void send(const std::vector<std::uint8_t>& bytes, int timeoutMs = 1000);
  [[nodiscard]] Transport& transport() { return *transport_; }

 private:
  void run();
  void updateRate(double now);

  std::unique_ptr<Transport> transport_;
  std::unique_ptr<codec::Decoder> decoder_;
  StreamOptions options_;
  SampleQueue samples_;
  std::thread thread_;
  std::atomic<bool> running_{false}, stopRequested_{false};

  mutable std::mutex mutex_;  // guards stats_, messages_
  std::condition_variable messageReady_;
  StreamStats stats_;
  PreConnectGapFilter preConnect_;  ///< used on the reader thread only
  std::vector<codec::Message> messages_;
  double rateWindowStart_ = 0.0;
  std::uint64_t rateWindowSamples_ = 0;
};

}  // namespace magcal::device
