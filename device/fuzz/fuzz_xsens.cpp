// libFuzzer target: Xsens decoder on arbitrary bytes, then a known frame must still decode.
#include "device/codecs/xsens.h"
#include "device/fuzz/fuzz_common.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace magcal::codec;
  xsens::XsensDecoder decoder;
  decoder.setEmitDataMessages(true);
  xsens::DataPacket packet;
  packet.packetCounter = 7;
  packet.mag = Eigen::Vector3d(0.5, -0.25, 0.75);
  const auto frame = xsens::encodeMtData2(packet);
  fuzz::check(fuzz::feedChunked(decoder, data, size, frame) >= 1);
  // Direct MTData2 parsing must throw InputError or succeed, never crash.
  try {
    (void)xsens::parseMtData2(data, size);
  } catch (const magcal::InputError&) {
  }
  return 0;
}
