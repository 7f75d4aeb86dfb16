#include "device/codecs/framer.h"

namespace magcal::codec {

void Framer::append(const std::uint8_t* data, std::size_t size) {
  // Drop consumed bytes only when they dominate, so compaction costs O(1) amortised per byte.
  if (head_ > 0 && (head_ >= buffer_.size() || head_ > 4096 || head_ * 2 > buffer_.size())) {
    buffer_.erase(buffer_.begin(), buffer_.begin() + static_cast<std::ptrdiff_t>(head_));
    head_ = 0;
  }
  buffer_.insert(buffer_.end(), data, data + size);
}

}  // namespace magcal::codec
