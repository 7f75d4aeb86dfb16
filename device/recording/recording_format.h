#pragma once
// The raw recording file: a text header that says what was recorded, then binary records appended
// as bytes arrive. Every record is written with one write() call, so a killed recorder leaves a
// file whose only damage is a truncated last record, which the reader reports and skips.
//
//   "MAGCALREC 1\n"  then one JSON line  {"ports":[{"name":..,"protocol":..},..],"started_utc":..}
//   record: tag u8 ('C' chunk | 'E' event), port u8, reserved u16, length u32 LE,
//           host time f64 LE (s since the recording started, monotonic clock), then length bytes
#include <cstdint>
#include <string>
#include <vector>

namespace magcal::device {

constexpr char kRecordingMagic[] = "MAGCALREC 1\n";
constexpr std::size_t kRecordHeaderSize = 16;
constexpr std::uint32_t kMaxRecordLength = 1u << 24;
/// Latest host time a record may carry (one year of recording, in seconds).
constexpr double kMaxRecordHostTime = 365.0 * 24 * 3600;
// How far before the origin a record of an older recorder may be stamped and still play (at the
// origin): two ports' readers stamp independently, and the earliest seen was 1.2 ms early
// (cli_full_disk_test); 0.1 s leaves room for a loaded machine and still refuses real damage.
constexpr double kMaxEarlyRecordS = 0.1;

struct RecordedPort {
  std::string name;      ///< port as given, e.g. /dev/pts/5
  std::string protocol;  ///< codec name, may be empty
};

struct Record {
  enum class Kind : char { Chunk = 'C', Event = 'E' };
  Kind kind = Kind::Chunk;
  std::uint8_t port = 0;
  double hostTime = 0.0;            ///< s since the recording started
  std::vector<std::uint8_t> bytes;  ///< raw bytes, or the event text (e.g. a disconnect)
};

}  // namespace magcal::device
