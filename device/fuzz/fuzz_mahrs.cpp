// libFuzzer target: mahrs decoder on arbitrary bytes, then a sensor frame must still decode; the
// image and body decoders must throw InputError or succeed on anything.
#include "device/codecs/mahrs.h"
#include "device/fuzz/fuzz_common.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace magcal::codec;
  mahrs::MahrsDecoder decoder;
  decoder.setEmitSensorMessages(true);
  mahrs::SensorFrame frame;
  frame.counter = 42;
  fuzz::check(fuzz::feedChunked(decoder, data, size, mahrs::encode(frame, 1)) >= 1);
  try {
    (void)mahrs::decodeImage(data, size);
  } catch (const magcal::InputError&) {
  }
  if (size > 0) {
    try {
      (void)mahrs::decodeBody(static_cast<mahrs::Type>(data[0]), data + 1, size - 1);
    } catch (const magcal::InputError&) {
    }
  }
  return 0;
}
