// libFuzzer target: NMEA decoder on arbitrary bytes, then an HDT sentence must still decode.
#include "device/codecs/nmea.h"
#include "device/fuzz/fuzz_common.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace magcal::codec;
  nmea::NmeaDecoder decoder;
  const std::string s = nmea::encodeHdt(12.5);
  const std::vector<std::uint8_t> tail(s.begin(), s.end());
  fuzz::check(fuzz::feedChunked(decoder, data, size, tail) >= 1);
  (void)nmea::parseSentence(std::string_view(reinterpret_cast<const char*>(data), size));
  return 0;
}
