#pragma once
// NMEA 0183 heading sentences (HDT, HDM, HDG from any talker; PASHR attitude): decoder and
// encoders.
#include <optional>
#include <string>

#include "device/codecs/decoder.h"
#include "device/codecs/nmea_messages.h"

namespace magcal::codec::nmea {

constexpr std::size_t kMaxSentence = 130;  ///< gpsd's tolerance; the standard says 82

/// A sentence starts at '$' and ends at CR or LF; its checksum is required and checked. Each
/// heading sentence gives a Message and a Sample (headingDeg = true heading if known, else
/// magnetic).
class NmeaDecoder : public Decoder {
 public:
  [[nodiscard]] std::string_view protocol() const override { return "nmea"; }
  using Decoder::feed;
  void feed(const std::uint8_t* data, std::size_t size, double hostTime) override;
  void finish() override;
  void reset() override;

 private:
  void handleSentence(const char* begin, const char* end, double hostTime);
  std::string line_;
  bool inSentence_ = false;
};

/// Parses one sentence without its line terminator; nullopt if it is not one of ours or is broken.
[[nodiscard]] std::optional<Message> parseSentence(std::string_view sentence);

/// "$" + body + "*HH\r\n".
[[nodiscard]] std::string withChecksum(std::string_view body);
[[nodiscard]] std::string encodeHdt(double trueHeadingDeg, std::string_view talker = "HE");
[[nodiscard]] std::string encodeHdm(double magneticHeadingDeg, std::string_view talker = "HC");
/// Deviation and variation east positive; nullopt leaves the field empty.
[[nodiscard]] std::string encodeHdg(double sensorHeadingDeg, std::optional<double> deviationDeg,
                                    std::optional<double> variationDeg,
                                    std::string_view talker = "HC");
[[nodiscard]] std::string encodePashr(const Message& attitude);

}  // namespace magcal::codec::nmea
