#pragma once
// mahrs, the project's own micro-AHRS protocol (docs/protocol.md): decoder, encoder, calibration
// image.
#include <cstdint>
#include <string>
#include <vector>

#include "device/codecs/decoder.h"
#include "device/codecs/framer.h"
#include "device/codecs/mahrs_messages.h"

namespace magcal::codec::mahrs {

constexpr std::uint8_t kSync0 = 0xA5, kSync1 = 0x5A;
constexpr std::size_t kHeaderSize = 7;   ///< sync(2) length(2) type seq header-CRC-8
constexpr std::size_t kTrailerSize = 4;  ///< CRC-32

/// Decodes frames of both directions. Sensor frames become Samples (deviceTime in s, counter) and,
/// if asked, Messages; everything else becomes a Message.
class MahrsDecoder : public Decoder {
 public:
  [[nodiscard]] std::string_view protocol() const override { return "mahrs"; }
  using Decoder::feed;
  void feed(const std::uint8_t* data, std::size_t size, double hostTime) override;
  void finish() override;
  void reset() override { framer_.clear(); }
  void setEmitSensorMessages(bool on) { emitSensor_ = on; }

 private:
  void parse(bool final);
  Framer framer_;
  double hostTime_ = 0.0;
  bool emitSensor_ = false;
};

/// One complete frame. Throws magcal::InputError if a field exceeds its protocol limit.
[[nodiscard]] std::vector<std::uint8_t> encode(const Body& body, std::uint8_t sequence);
/// Decodes one payload of the given type; throws magcal::InputError when it is malformed.
[[nodiscard]] Body decodeBody(Type type, const std::uint8_t* payload, std::size_t size);
[[nodiscard]] Type typeOf(const Body& body);

/// Numbers frames for one sender.
class Encoder {
 public:
  [[nodiscard]] std::vector<std::uint8_t> operator()(const Body& body) {
    return encode(body, seq_++);
  }
  [[nodiscard]] std::uint8_t nextSequence() const { return seq_; }

 private:
  std::uint8_t seq_ = 0;
};

/// Serialises the model (little-endian float64, trailing CRC-32 of the image itself).
[[nodiscard]] std::vector<std::uint8_t> encodeImage(const CalibrationImage& image);
/// Throws magcal::InputError (source "mahrs calibration image", line 0) naming what is wrong.
[[nodiscard]] CalibrationImage decodeImage(const std::uint8_t* data, std::size_t size);
/// The CalWrite frames' bodies that transfer `image` in chunks of at most `chunk` bytes.
[[nodiscard]] std::vector<CalWrite> chunkImage(std::uint32_t transaction,
                                               const std::vector<std::uint8_t>& image,
                                               std::size_t chunk = kMaxChunk);

}  // namespace magcal::codec::mahrs
