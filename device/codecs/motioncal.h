#pragma once
// MotionCal / Adafruit board protocol: Raw:/Uni:/Cal1:/Cal2: lines and the 68-byte calibration
// packet.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "device/codecs/decoder.h"
#include "device/codecs/motioncal_messages.h"

namespace magcal::codec::motioncal {

constexpr std::size_t kPacketSize = 68;
constexpr std::size_t kMaxLine = 256;

/// Decodes what either side sends: text lines (terminated by CR, LF or CRLF; text before the tag is
/// skipped, as MotionCal does) and 68-byte calibration packets (magic 0x75 0x54, CRC-16/MODBUS).
/// Raw: counts become SI (acc * 9.8/8192, gyro /16 deg/s, mag * 0.1 uT); Uni: is already SI.
class MotionCalDecoder : public Decoder {
 public:
  [[nodiscard]] std::string_view protocol() const override { return "motioncal"; }
  using Decoder::feed;
  void feed(const std::uint8_t* data, std::size_t size, double hostTime) override;
  void finish() override;
  void reset() override;

 private:
  void parse(bool final);
  void handleLine(const char* begin, const char* end);
  std::vector<std::uint8_t> buffer_;
  std::size_t head_ = 0;
  double hostTime_ = 0.0;
};

[[nodiscard]] std::array<std::uint8_t, kPacketSize> encodeCalPacket(const Calibration& calibration);
/// Throws magcal::InputError on wrong size, magic or CRC.
[[nodiscard]] Calibration decodeCalPacket(const std::uint8_t* packet, std::size_t size);

/// Board-side lines, CRLF-terminated, formatted as the Adafruit sketch prints them.
[[nodiscard]] std::string encodeRaw(const std::array<int, 9>& counts);
/// SI values to counts exactly as the sketch does (truncation towards zero).
[[nodiscard]] std::array<int, 9> rawCounts(const Eigen::Vector3d& acc, const Eigen::Vector3d& gyr,
                                           const Eigen::Vector3d& magUt);
[[nodiscard]] std::string encodeUni(const Eigen::Vector3d& acc, const Eigen::Vector3d& gyr,
                                    const Eigen::Vector3d& magUt);
[[nodiscard]] std::string encodeCal1(const Calibration& calibration);
[[nodiscard]] std::string encodeCal2(const Calibration& calibration);

/// Read-back confirmation of a sent calibration from the board's echoes.
struct EchoCheck {
  bool matches = false;               ///< every value within the echo's printing resolution
  bool motionCalStrict = false;       ///< also within MotionCal's is_float_ok tolerance
  std::vector<std::string> problems;  ///< one line per value that does not match
};
[[nodiscard]] EchoCheck compareEcho(const Calibration& sent, const Cal1Echo& cal1,
                                    const Cal2Echo& cal2);

}  // namespace magcal::codec::motioncal
