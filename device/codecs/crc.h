#pragma once
// Checksums the protocols use. Table-driven: the codecs must run far above line rate.
#include <cstddef>
#include <cstdint>

namespace magcal::codec {

/// CRC-16/MODBUS (reflected 0xA001, init 0xFFFF, no final xor); check("123456789") = 0x4B37.
[[nodiscard]] std::uint16_t crc16Modbus(const std::uint8_t* data, std::size_t size,
                                        std::uint16_t crc = 0xFFFF);
/// CRC-32/ISO-HDLC (zlib's; reflected 0xEDB88320); check("123456789") = 0xCBF43926.
[[nodiscard]] std::uint32_t crc32(const std::uint8_t* data, std::size_t size);
/// Continues a CRC-32 over more bytes: crc32Update(crc32(a), b) == crc32(a + b).
[[nodiscard]] std::uint32_t crc32Update(std::uint32_t crc, const std::uint8_t* data,
                                        std::size_t size);
/// CRC-8/SMBUS (poly 0x07, init 0); check("123456789") = 0xF4.
[[nodiscard]] std::uint8_t crc8(const std::uint8_t* data, std::size_t size);

}  // namespace magcal::codec
