#include "device/codecs/decoder.h"

#include "core/common/input_error.h"
#include "device/codecs/mahrs.h"
#include "device/codecs/motioncal.h"
#include "device/codecs/nmea.h"
#include "device/codecs/xsens.h"

namespace magcal::codec {

void Decoder::emitSample(Sample&& sample) {
  ++stats_.samples;
  if (sampleHandler_) {
    sampleHandler_(sample);
  } else {
    samples_.push_back(std::move(sample));
  }
}

void Decoder::emitMessage(Message&& message) {
  if (messageHandler_) {
    messageHandler_(message);
  } else {
    messages_.push_back(std::move(message));
  }
}

void Decoder::noteCounter(std::uint64_t counter, std::uint64_t modulus) {
  if (haveCounter_) {
    const std::uint64_t step = (counter + modulus - lastCounter_ % modulus) % modulus;
    // A step of 0 is a repeat; a huge step (more than half the range) is a restart or a reorder,
    // neither of which says frames were lost.
    if (step > 1 && step <= modulus / 2) {
      ++stats_.counterGaps;
      stats_.lostFrames += step - 1;
    }
  }
  haveCounter_ = true;
  lastCounter_ = counter;
}

const std::vector<std::string>& decoderProtocols() {
  static const std::vector<std::string> names{"xsens", "motioncal", "nmea", "mahrs"};
  return names;
}

std::unique_ptr<Decoder> makeDecoder(std::string_view protocol) {
  if (protocol == "xsens") return std::make_unique<xsens::XsensDecoder>();
  if (protocol == "motioncal") return std::make_unique<motioncal::MotionCalDecoder>();
  if (protocol == "nmea") return std::make_unique<nmea::NmeaDecoder>();
  if (protocol == "mahrs") return std::make_unique<mahrs::MahrsDecoder>();
  throw InputError("protocol", 0,
                   "unknown protocol '" + std::string(protocol) +
                       "' (expected xsens, motioncal, nmea or mahrs)");
}

}  // namespace magcal::codec
