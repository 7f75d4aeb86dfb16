#pragma once
// Shared driver of the codec fuzzers: the first bytes choose chunk sizes, the rest is the stream.
// Every decoder must survive any input and keep its statistics consistent; the encoders' output,
// appended after the garbage, must then decode.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <vector>

#include "core/common/input_error.h"
#include "device/codecs/decoder.h"

namespace magcal::codec::fuzz {

inline void check(bool ok) {
  if (!ok) std::abort();
}

/// Feeds `data` in chunks whose sizes come from the input itself, then `tail`, then finishes.
/// Returns the number of samples + messages decoded from `tail` alone.
inline std::size_t feedChunked(Decoder& decoder, const std::uint8_t* data, std::size_t size,
                               const std::vector<std::uint8_t>& tail) {
  std::size_t pos = 0;
  unsigned seed = size > 0 ? data[0] : 1;
  while (pos < size) {
    seed = seed * 1103515245u + 12345u;
    const std::size_t chunk = 1 + (seed >> 16) % 64;
    const std::size_t n = chunk < size - pos ? chunk : size - pos;
    decoder.feed(data + pos, n, 0.0);
    pos += n;
  }
  (void)decoder.takeSamples();
  (void)decoder.takeMessages();
  const auto before = decoder.stats();
  check(before.bytes == size);
  decoder.finish();
  (void)decoder.takeSamples();
  (void)decoder.takeMessages();
  // A separator that is never part of any of our frames resets text decoders' line state.
  const std::uint8_t newline = '\n';
  decoder.feed(&newline, 1, 0.0);
  decoder.feed(tail, 1.0);
  decoder.finish();
  return decoder.takeSamples().size() + decoder.takeMessages().size();
}

}  // namespace magcal::codec::fuzz
