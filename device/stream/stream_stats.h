#pragma once
// What a stream view and `magcal stream` print about one port.
#include <cstdint>
#include <string>

namespace magcal::device {

enum class StreamState { Starting, Running, Vanished, Stopped };
[[nodiscard]] const char* stateName(StreamState state);

struct StreamStats {
  StreamState state = StreamState::Starting;
  std::string port;
  std::string protocol;
  std::uint64_t bytes = 0;
  std::uint64_t chunks = 0;
  std::uint64_t frames = 0;   ///< valid frames (samples and other messages)
  std::uint64_t samples = 0;  ///< decoded samples
  std::uint64_t checksumErrors = 0;
  std::uint64_t resyncs = 0;
  std::uint64_t skippedBytes = 0;
  std::uint64_t malformed = 0;
  std::uint64_t counterGaps = 0;
  std::uint64_t lostFrames = 0;  ///< missing device counter values over all gaps
  /// Counter values skipped between the backlog a device had buffered before the port was opened
  /// and its first fresh frame: sent before anybody listened, so not in lostFrames.
  std::uint64_t preConnectFrames = 0;
  std::uint64_t queueOverflow = 0;  ///< samples dropped because no consumer drained the queue
  double rateHz = 0.0;              ///< samples per second over the last ~second
  double firstDataTime = 0.0;       ///< host time (s) of the first chunk, 0 if none yet
  double lastDataTime = 0.0;        ///< host time (s) of the latest chunk
  double vanishedAt = 0.0;          ///< host time the disconnect was seen
  std::string disconnectReason;     ///< why the device vanished (names the port)
  std::uint64_t ringHighWater = 0;  ///< most bytes ever waiting between reading and decoding
  std::uint64_t ringFullWaits = 0;  ///< times the reader found the ring full and waited
  std::string readerPriority;       ///< e.g. "SCHED_RR 10", "nice -10", "normal (EPERM)"
  std::string recordingFailure;     ///< set when the attached recorder stopped on a write error
};

/// One line for logs and the CLI, e.g. "/dev/pts/5 mahrs: 1000 samples, 100.0 Hz, 0 checksum ...".
[[nodiscard]] std::string summary(const StreamStats& stats);

}  // namespace magcal::device
