#pragma once
// Plays one port of a raw recording back as a byte stream, at the original timing (speed 1),
// faster or slower (speed k), or as fast as the reader takes it (speed 0). The end of the
// recording, or a disconnect that was recorded, is reported as a DisconnectedError.
#include <chrono>
#include <memory>
#include <optional>
#include <string>

#include "device/recording/recording_reader.h"
#include "device/transport/transport.h"

namespace magcal::device {

class ReplayTransport : public Transport {
 public:
  /// Throws magcal::InputError if the file is not a recording or has no such port. `start`: the
  /// host moment recording time 0 is played at; ports replayed with one start keep their relative
  /// timing (without it each port starts at its own first read).
  ReplayTransport(const std::string& path, std::size_t port, double speed,
                  std::optional<std::chrono::steady_clock::time_point> start = std::nullopt);

  [[nodiscard]] std::string name() const override { return name_; }
  std::size_t read(std::uint8_t* buffer, std::size_t capacity, int timeoutMs) override;
  /// Replays are read-only; writes are accepted and dropped (a codec may try to configure).
  void write(const std::uint8_t*, std::size_t, int) override {}
  void close() override { closed_ = true; }
  [[nodiscard]] bool live() const override { return false; }
  [[nodiscard]] const RecordingReader& reader() const { return reader_; }

 private:
  bool loadNext();
  RecordingReader reader_;
  std::size_t port_;
  double speed_;
  std::string name_;
  std::optional<Record> pending_;
  std::size_t pendingOffset_ = 0;
  std::chrono::steady_clock::time_point start_;
  bool started_ = false, closed_ = false;
};

}  // namespace magcal::device
