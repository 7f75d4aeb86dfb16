#pragma once
// The common face of every protocol codec: a pure byte-stream state machine. Feed it bytes as they
// arrive (with the host time of the chunk); it emits magcal::Sample for sensor data and typed
// messages for everything else, resynchronising after garbage. No I/O, no threads: one decoder per
// stream, used from one thread.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

#include "core/common/sample.h"
#include "device/codecs/mahrs_messages.h"
#include "device/codecs/motioncal_messages.h"
#include "device/codecs/nmea_messages.h"
#include "device/codecs/xsens_messages.h"

namespace magcal::codec {

/// Everything that is not a plain sensor sample, typed per protocol.
using Message = std::variant<xsens::Message, motioncal::Message, nmea::Message, mahrs::Message>;

/// Counters a stream view or `magcal stream` prints; all monotonic since construction or reset().
struct DecoderStats {
  std::uint64_t bytes = 0;           ///< bytes fed
  std::uint64_t frames = 0;          ///< valid frames/lines/sentences decoded (samples + messages)
  std::uint64_t samples = 0;         ///< Samples emitted
  std::uint64_t checksumErrors = 0;  ///< complete frames rejected by checksum/CRC
  std::uint64_t resyncs = 0;         ///< times bytes had to be skipped to find the next frame start
  std::uint64_t skippedBytes = 0;    ///< bytes discarded while resynchronising
  std::uint64_t malformed = 0;       ///< frames with a valid checksum but impossible content
  std::uint64_t counterGaps = 0;     ///< times the device counter jumped (lost frames upstream)
  std::uint64_t lostFrames = 0;      ///< sum of the missing counter values over all gaps
};

class Decoder {
 public:
  using SampleHandler = std::function<void(const Sample&)>;
  using MessageHandler = std::function<void(const Message&)>;

  virtual ~Decoder() = default;
  /// "xsens", "motioncal", "nmea" or "mahrs".
  [[nodiscard]] virtual std::string_view protocol() const = 0;
  /// Consumes a chunk; frames completed by it are emitted (handler or queue) before it returns.
  virtual void feed(const std::uint8_t* data, std::size_t size, double hostTime) = 0;
  void feed(const std::vector<std::uint8_t>& bytes, double hostTime) {
    feed(bytes.data(), bytes.size(), hostTime);
  }
  /// End of stream: incomplete frames are given up and their bytes rescanned for complete ones.
  virtual void finish() = 0;
  /// Forget buffered bytes (e.g. after a reconnect); statistics are kept.
  virtual void reset() = 0;

  /// With a handler set, items go to it; without, they queue until take*() is called.
  void setSampleHandler(SampleHandler handler) { sampleHandler_ = std::move(handler); }
  void setMessageHandler(MessageHandler handler) { messageHandler_ = std::move(handler); }
  [[nodiscard]] std::vector<Sample> takeSamples() { return std::exchange(samples_, {}); }
  [[nodiscard]] std::vector<Message> takeMessages() { return std::exchange(messages_, {}); }
  [[nodiscard]] const DecoderStats& stats() const { return stats_; }

 protected:
  void emitSample(Sample&& sample);
  void emitMessage(Message&& message);
  /// Tracks a device counter that wraps at `modulus` and counts gaps (not repeats or restarts).
  void noteCounter(std::uint64_t counter, std::uint64_t modulus);
  /// Bytes thrown away while looking for a frame start; one resync per run of skipped bytes.
  void noteSkipped(std::size_t n) {
    if (n == 0) return;
    if (!skipping_) ++stats_.resyncs;
    skipping_ = true;
    stats_.skippedBytes += n;
  }
  /// A valid frame ends a run of skipped bytes.
  void noteFrame() {
    ++stats_.frames;
    skipping_ = false;
  }
  DecoderStats stats_;

 private:
  SampleHandler sampleHandler_;
  MessageHandler messageHandler_;
  std::vector<Sample> samples_;
  std::vector<Message> messages_;
  bool skipping_ = false;
  bool haveCounter_ = false;
  std::uint64_t lastCounter_ = 0;
};

/// Names accepted by makeDecoder, in a stable order.
[[nodiscard]] const std::vector<std::string>& decoderProtocols();
/// Throws magcal::InputError naming the protocol when it is unknown.
[[nodiscard]] std::unique_ptr<Decoder> makeDecoder(std::string_view protocol);

}  // namespace magcal::codec
