#pragma once
// Two threads per port. The reader only reads: large reads straight into a lock-free chunk ring,
// each chunk stamped with the monotonic host time, at a raised priority where allowed; it never
// waits on decoding, recording, the disk or a consumer. The decode thread takes chunks from the
// ring, records them raw (the recorder itself writes on its own thread), feeds the codec and
// queues the decoded samples and messages. A vanished device stops both with the reason kept in
// the statistics; everything read before is decoded and stays in the queue.
#include <atomic>
#include <condition_variable>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "device/codecs/decoder.h"
#include "device/stream/chunk_ring.h"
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
  /// Called on the decode thread for every sample, before it is queued (keep it short).
  std::function<void(const Sample&)> onSample;
  /// Between reading and decoding: 8 MiB is ~100 s of the 2 x 1 kHz rig's bytes (~80 kB/s per
  /// port), far longer than the worst decode stall seen under a parallel build (seconds).
  std::size_t ringBytes = 8u << 20;
  std::size_t ringChunks = 1u << 16;  ///< ~65 s of one-frame chunks at 1 kHz
  /// Reader and decode threads at raised priority (thread_priority.h), live transports only.
  bool raisePriority = true;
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
  void readLoop();
  void decodeLoop();
  void decodeChunk(const ChunkRing::Chunk& chunk);
  void finishAfterDisconnect();
  void copyDecoderStats();  ///< caller holds mutex_
  void updateRate(double now);

  std::unique_ptr<Transport> transport_;
  std::unique_ptr<codec::Decoder> decoder_;
  StreamOptions options_;
  SampleQueue samples_;
  ChunkRing ring_;
  std::thread reader_, decodeThread_;
  std::atomic<bool> running_{false}, stopRequested_{false};
  std::atomic<bool> readerDone_{false};
  // Reader -> decoder hand-over: the reader only notifies when the decoder said it sleeps.
  std::mutex wakeMutex_;
  std::condition_variable wake_;
  std::atomic<bool> decoderSleeping_{false}, readerWaitingForRoom_{false};
  // Written by the reader only (atomics, so stats() never waits on it).
  std::atomic<std::uint64_t> bytes_{0}, chunks_{0}, ringFullWaits_{0}, ringHighWater_{0};
  std::atomic<double> firstDataTime_{0.0}, lastDataTime_{0.0};
  std::string disconnectReason_;  ///< set by the reader before readerDone_
  double vanishedAt_ = 0.0;

  mutable std::mutex mutex_;  // guards stats_, messages_
  std::condition_variable messageReady_;
  StreamStats stats_;
  PreConnectGapFilter preConnect_;  ///< used on the decode thread only
  std::vector<codec::Message> messages_;
  double rateWindowStart_ = 0.0;
  std::uint64_t rateWindowSamples_ = 0;
};

}  // namespace magcal::device
