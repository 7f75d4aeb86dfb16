#pragma once
// A byte queue for the binary codecs: append a chunk, scan from the front, drop what is consumed.
// Compacts lazily so that feeding one byte at a time stays cheap.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace magcal::codec {

class Framer {
 public:
  void append(const std::uint8_t* data, std::size_t size);
  [[nodiscard]] const std::uint8_t* data() const { return buffer_.data() + head_; }
  [[nodiscard]] std::size_t size() const { return buffer_.size() - head_; }
  void consume(std::size_t n) { head_ += n; }
  void clear() {
    buffer_.clear();
    head_ = 0;
  }

 private:
  std::vector<std::uint8_t> buffer_;
  std::size_t head_ = 0;
};

}  // namespace magcal::codec
