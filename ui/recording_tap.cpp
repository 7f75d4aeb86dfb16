#include "ui/recording_tap.h"

#include "device/recording/recorder.h"
#include "device/stream/host_clock.h"

namespace magcal::ui {

void RecordingTap::setRecorder(std::shared_ptr<device::Recorder> recorder, std::uint8_t port) {
  std::lock_guard<std::mutex> lock(mutex_);
  recorder_ = std::move(recorder);
  port_ = port;
}

std::shared_ptr<device::Recorder> RecordingTap::recorder(std::uint8_t& port) const {
  std::lock_guard<std::mutex> lock(mutex_);
  port = port_;
  return recorder_;
}

std::size_t RecordingTap::read(std::uint8_t* buffer, std::size_t capacity, int timeoutMs) {
  std::size_t n = 0;
  std::uint8_t port = 0;
  try {
    n = inner_->read(buffer, capacity, timeoutMs);
  } catch (const device::TransportError& e) {
    // Recorded as an event so a replay ends where the device went away.
    if (auto r = recorder(port)) r->event(port, device::hostNow(), e.what());
    throw;
  }
  if (n > 0)
    if (auto r = recorder(port)) r->chunk(port, device::hostNow(), buffer, n);
  return n;
}

}  // namespace magcal::ui
