#pragma once
// A transport that passes bytes through and, while a recorder is attached, appends every chunk
// (and a disconnect) to it with the host time, as device::StreamReader's own recorder option
// does. Recording can then start and stop while a device streams, without reopening its port.
#include <memory>
#include <mutex>

#include "device/transport/transport.h"

namespace magcal::device {
class Recorder;
}

namespace magcal::ui {

class RecordingTap : public device::Transport {
 public:
  explicit RecordingTap(std::unique_ptr<device::Transport> inner) : inner_(std::move(inner)) {}
  /// Attaches (or with nullptr detaches) the recorder; `port` is this stream's index in it.
  void setRecorder(std::shared_ptr<device::Recorder> recorder, std::uint8_t port);

  [[nodiscard]] std::string name() const override { return inner_->name(); }
  std::size_t read(std::uint8_t* buffer, std::size_t capacity, int timeoutMs) override;
  void write(const std::uint8_t* data, std::size_t size, int timeoutMs) override {
    inner_->write(data, size, timeoutMs);
  }
  void close() override { inner_->close(); }
  [[nodiscard]] bool live() const override { return inner_->live(); }

 private:
  std::shared_ptr<device::Recorder> recorder(std::uint8_t& port) const;
  std::unique_ptr<device::Transport> inner_;
  mutable std::mutex mutex_;  // guards recorder_ and port_ (reader thread vs GUI thread)
  std::shared_ptr<device::Recorder> recorder_;
  std::uint8_t port_ = 0;
};

}  // namespace magcal::ui
