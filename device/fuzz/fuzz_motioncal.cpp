// libFuzzer target: MotionCal decoder on arbitrary bytes, then a Raw: line must still decode.
#include "device/codecs/motioncal.h"
#include "device/fuzz/fuzz_common.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace magcal::codec;
  motioncal::MotionCalDecoder decoder;
  const std::string line = motioncal::encodeRaw({1, 2, 3, 4, 5, 6, 7, 8, 9});
  const std::vector<std::uint8_t> tail(line.begin(), line.end());
  fuzz::check(fuzz::feedChunked(decoder, data, size, tail) >= 1);
  try {
    (void)motioncal::decodeCalPacket(data, size);
  } catch (const magcal::InputError&) {
  }
  return 0;
}
