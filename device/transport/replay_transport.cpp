#include "device/transport/replay_transport.h"

#include <algorithm>
#include <cstring>
#include <thread>

#include "core/common/input_error.h"

namespace magcal::device {

ReplayTransport::ReplayTransport(const std::string& path, std::size_t port, double speed,
                                 std::optional<std::chrono::steady_clock::time_point> start)
    : reader_(path), port_(port), speed_(speed) {
  if (start) {
    start_ = *start;
    started_ = true;
  }
  if (port >= reader_.ports().size())
    throw InputError(path, 0,
                     "recording has " + std::to_string(reader_.ports().size()) +
                         " port(s), no port " + std::to_string(port));
  name_ = "replay:" + path + "#" + std::to_string(port) + " (" + reader_.ports()[port].name + ")";
}

bool ReplayTransport::loadNext() {
  while (auto r = reader_.next()) {
    if (r->port != port_) continue;
    pending_ = std::move(r);
    pendingOffset_ = 0;
    return true;
  }
  return false;
}

std::size_t ReplayTransport::read(std::uint8_t* buffer, std::size_t capacity, int timeoutMs) {
  using namespace std::chrono;
  if (closed_) throw DisconnectedError(name_ + ": port was closed");
  if (!pending_ && !loadNext()) throw DisconnectedError(name_ + ": end of recording");
  if (pending_->kind == Record::Kind::Event) {
    std::string text(pending_->bytes.begin(), pending_->bytes.end());
    pending_.reset();
    throw DisconnectedError(name_ + ": recorded event: " + text);
  }
  if (!started_) {
    start_ = steady_clock::now() - duration_cast<steady_clock::duration>(duration<double>(
                                       speed_ > 0 ? pending_->hostTime / speed_ : 0));
    started_ = true;
  }
  if (speed_ > 0) {
    auto due = start_ +
               duration_cast<steady_clock::duration>(duration<double>(pending_->hostTime / speed_));
    auto now = steady_clock::now();
    if (due > now) {
      if (due - now > milliseconds(timeoutMs)) {
        std::this_thread::sleep_for(milliseconds(timeoutMs));
        return 0;
      }
      std::this_thread::sleep_until(due);
    }
  }
  std::size_t n = std::min(capacity, pending_->bytes.size() - pendingOffset_);
  std::memcpy(buffer, pending_->bytes.data() + pendingOffset_, n);
  pendingOffset_ += n;
  if (pendingOffset_ >= pending_->bytes.size()) pending_.reset();
  return n;
}

}  // namespace magcal::device
