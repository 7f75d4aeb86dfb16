#pragma once
// Helpers shared by the codec tests: hex strings to bytes, feeding in chunks.
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

#include "core/common/input_error.h"
#include "device/codecs/decoder.h"

namespace magcal::codec::test {

inline std::vector<std::uint8_t> hex(const std::string& text) {
  std::vector<std::uint8_t> out;
  std::istringstream in(text);
  std::string byte;
  while (in >> byte) out.push_back(static_cast<std::uint8_t>(std::stoul(byte, nullptr, 16)));
  return out;
}

inline std::vector<std::uint8_t> bytesOf(const std::string& s) { return {s.begin(), s.end()}; }

inline void feedAll(Decoder& d, const std::vector<std::uint8_t>& bytes, double t = 0.0) {
  d.feed(bytes.data(), bytes.size(), t);
}

inline void feedBytewise(Decoder& d, const std::vector<std::uint8_t>& bytes, double t = 0.0) {
  for (std::uint8_t b : bytes) d.feed(&b, 1, t);
}

}  // namespace magcal::codec::test
