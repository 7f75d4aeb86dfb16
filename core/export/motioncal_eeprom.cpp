#include "core/export/motioncal_eeprom.h"

#include <cstring>

namespace magcal::exporting {
namespace {

constexpr std::uint8_t kMagic0 = 0x75, kMagic1 = 0x54;

void putLittleEndianFloat(std::uint8_t* out, double value) {
  const float f = static_cast<float>(value);
  std::uint32_t bits = 0;
  std::memcpy(&bits, &f, sizeof bits);
  for (int i = 0; i < 4; ++i) out[i] = static_cast<std::uint8_t>(bits >> (8 * i));
}

}  // namespace

std::uint16_t crc16Modbus(const std::uint8_t* data, std::size_t size) {
  std::uint16_t crc = 0xFFFF;
  for (std::size_t i = 0; i < size; ++i) {
    crc ^= data[i];
    for (int bit = 0; bit < 8; ++bit) crc = (crc & 1) ? (crc >> 1) ^ 0xA001 : crc >> 1;
  }
  return crc;
}

std::array<std::uint8_t, kMotionCalImageSize> motionCalEepromImage(
    const Eigen::Matrix3d& w, const MicroteslaCorrection& correction) {
  const Eigen::Vector3d& b = correction.offset;
  const double values[16] = {0,       0,       0,       0,       0,
                             0,       b.x(),   b.y(),   b.z(),   correction.fieldStrength,
                             w(0, 0), w(1, 1), w(2, 2), w(0, 1), w(0, 2),
                             w(1, 2)};
  std::array<std::uint8_t, kMotionCalImageSize> image{};
  image[0] = kMagic0;
  image[1] = kMagic1;
  for (int i = 0; i < 16; ++i) putLittleEndianFloat(image.data() + 2 + 4 * i, values[i]);
  const std::uint16_t crc = crc16Modbus(image.data(), kMotionCalImageSize - 2);
  image[66] = static_cast<std::uint8_t>(crc & 0xFF);
  image[67] = static_cast<std::uint8_t>(crc >> 8);
  return image;
}

}  // namespace magcal::exporting
