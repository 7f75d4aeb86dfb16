#include "device/codecs/crc.h"

#include <array>

namespace magcal::codec {
namespace {

template <typename T, T Poly>
constexpr std::array<T, 256> reflectedTable() {
  std::array<T, 256> table{};
  for (unsigned i = 0; i < 256; ++i) {
    T c = T(i);
    for (int k = 0; k < 8; ++k) c = (c & 1) ? T((c >> 1) ^ Poly) : T(c >> 1);
    table[i] = c;
  }
  return table;
}

constexpr auto kCrc16Table = reflectedTable<std::uint16_t, 0xA001>();
constexpr auto kCrc32Table = reflectedTable<std::uint32_t, 0xEDB88320u>();

constexpr std::array<std::uint8_t, 256> crc8Table() {
  std::array<std::uint8_t, 256> table{};
  for (unsigned i = 0; i < 256; ++i) {
    std::uint8_t c = std::uint8_t(i);
    for (int k = 0; k < 8; ++k)
      c = (c & 0x80) ? std::uint8_t((c << 1) ^ 0x07) : std::uint8_t(c << 1);
    table[i] = c;
  }
  return table;
}
constexpr auto kCrc8Table = crc8Table();

}  // namespace

std::uint16_t crc16Modbus(const std::uint8_t* data, std::size_t size, std::uint16_t crc) {
  for (std::size_t i = 0; i < size; ++i)
    crc = std::uint16_t((crc >> 8) ^ kCrc16Table[(crc ^ data[i]) & 0xFF]);
  return crc;
}

std::uint32_t crc32Update(std::uint32_t crc, const std::uint8_t* data, std::size_t size) {
  std::uint32_t c = ~crc;
  for (std::size_t i = 0; i < size; ++i) c = (c >> 8) ^ kCrc32Table[(c ^ data[i]) & 0xFF];
  return ~c;
}

std::uint32_t crc32(const std::uint8_t* data, std::size_t size) {
  return crc32Update(0, data, size);
}

std::uint8_t crc8(const std::uint8_t* data, std::size_t size) {
  std::uint8_t c = 0;
  for (std::size_t i = 0; i < size; ++i) c = kCrc8Table[c ^ data[i]];
  return c;
}

}  // namespace magcal::codec
