#include "device/codecs/motioncal.h"

#include <cmath>
#include <cstdio>
#include <cstring>

#include "core/common/input_error.h"
#include "device/codecs/bytes.h"
#include "device/codecs/crc.h"
#include "device/codecs/text_fields.h"

namespace magcal::codec::motioncal {
namespace {

constexpr std::uint8_t kMagic0 = 0x75, kMagic1 = 0x54;
constexpr double kAccPerCount = 9.8 / 8192.0;         // board: int(a * 8192 / 9.8)
constexpr double kGyrPerCount = M_PI / 180.0 / 16.0;  // board: int(w * deg/rad * 16)
constexpr double kMagPerCount = 0.1;                  // board: int(B * 10)
// A long run of text without a terminator is garbage; keep enough tail for one real line.
constexpr std::size_t kKeepTail = 160;

bool printable(const char* b, const char* e) {
  for (const char* p = b; p != e; ++p)
    if (static_cast<unsigned char>(*p) < 0x20 || static_cast<unsigned char>(*p) > 0x7E)
      return false;
  return true;
}

void appendValues(std::string& s, const double* v, int n, int decimals) {
  char buf[48];
  for (int i = 0; i < n; ++i) {
    std::snprintf(buf, sizeof buf, "%s%.*f", i ? "," : "", decimals, v[i]);
    s += buf;
  }
  s += "\r\n";
}

}  // namespace

void MotionCalDecoder::feed(const std::uint8_t* data, std::size_t size, double hostTime) {
  stats_.bytes += size;
  hostTime_ = hostTime;
  if (head_ > 0 && (head_ > 4096 || head_ * 2 > buffer_.size())) {
    buffer_.erase(buffer_.begin(), buffer_.begin() + static_cast<std::ptrdiff_t>(head_));
    head_ = 0;
  }
  buffer_.insert(buffer_.end(), data, data + size);
  parse(false);
}

void MotionCalDecoder::finish() { parse(true); }

void MotionCalDecoder::reset() {
  buffer_.clear();
  head_ = 0;
}

// buffer_[head_..) is the current, unterminated line, which may also hold a packet start.
void MotionCalDecoder::parse(bool final) {
  const std::uint8_t* base = buffer_.data();
  const std::size_t end = buffer_.size();
  std::size_t line = head_;
  std::size_t pos = head_;
  while (pos < end) {
    const std::uint8_t c = base[pos];
    if (c == '\r' || c == '\n') {
      if (pos > line)
        handleLine(reinterpret_cast<const char*>(base + line),
                   reinterpret_cast<const char*>(base + pos));
      line = pos + 1;
      ++pos;
      continue;
    }
    if (c == kMagic0) {
      if (end - pos < kPacketSize && !final && (end - pos < 2 || base[pos + 1] == kMagic1)) {
        break;  // a packet may be arriving: wait for its 68 bytes
      }
      if (end - pos >= kPacketSize && base[pos + 1] == kMagic1 &&
          crc16Modbus(base + pos, kPacketSize) == 0) {
        noteSkipped(pos - line);  // an unterminated line before a packet is lost
        noteFrame();
        Message m;
        m.hostTime = hostTime_;
        m.body = CalPacket{decodeCalPacket(base + pos, kPacketSize)};
        emitMessage(std::move(m));
        pos += kPacketSize;
        line = pos;
        continue;
      }
    }
    if (pos - line > kMaxLine) {
      const std::size_t newLine = pos - kKeepTail;
      noteSkipped(newLine - line);
      line = newLine;
    }
    ++pos;
  }
  if (final && pos >= end && line < end) {
    handleLine(reinterpret_cast<const char*>(base + line),
               reinterpret_cast<const char*>(base + end));
    line = end;
  }
  head_ = line;
}

void MotionCalDecoder::handleLine(const char* begin, const char* end) {
  // The tag's colon is the last ':' of the line (values never contain one); text before is skipped.
  const char* colon = nullptr;
  for (const char* p = end; p != begin; --p) {
    if (p[-1] == ':') {
      colon = p - 1;
      break;
    }
  }
  auto tagIs = [&](const char* tag, std::size_t n) {
    return colon && static_cast<std::size_t>(colon - begin) >= n &&
           std::memcmp(colon - n, tag, n) == 0;
  };
  const std::string_view values(colon ? colon + 1 : end,
                                static_cast<std::size_t>(end - (colon ? colon + 1 : end)));
  const char* tagStart = nullptr;
  if (tagIs("Raw", 3)) {
    int v[9];
    if (text::parseInts(values, v, 9)) {
      tagStart = colon - 3;
      Sample s;
      s.hostTime = hostTime_;
      s.acc = Eigen::Vector3d(v[0], v[1], v[2]) * kAccPerCount;
      s.gyr = Eigen::Vector3d(v[3], v[4], v[5]) * kGyrPerCount;
      s.mag = Eigen::Vector3d(v[6], v[7], v[8]) * kMagPerCount;
      noteSkipped(static_cast<std::size_t>(tagStart - begin));
      noteFrame();
      emitSample(std::move(s));
      return;
    }
  } else if (tagIs("Uni", 3)) {
    double v[9];
    if (text::parseDecimals(values, v, 9)) {
      tagStart = colon - 3;
      Sample s;
      s.hostTime = hostTime_;
      s.acc = Eigen::Vector3d(v[0], v[1], v[2]);
      s.gyr = Eigen::Vector3d(v[3], v[4], v[5]);
      s.mag = Eigen::Vector3d(v[6], v[7], v[8]);
      noteSkipped(static_cast<std::size_t>(tagStart - begin));
      noteFrame();
      emitSample(std::move(s));
      return;
    }
  } else if (tagIs("Cal1", 4)) {
    Cal1Echo echo;
    if (text::parseDecimals(values, echo.values.data(), 10)) {
      noteSkipped(static_cast<std::size_t>(colon - 4 - begin));
      noteFrame();
      emitMessage(Message{hostTime_, echo});
      return;
    }
  } else if (tagIs("Cal2", 4)) {
    Cal2Echo echo;
    if (text::parseDecimals(values, echo.values.data(), 9)) {
      noteSkipped(static_cast<std::size_t>(colon - 4 - begin));
      noteFrame();
      emitMessage(Message{hostTime_, echo});
      return;
    }
  }
  if (colon && (tagIs("Raw", 3) || tagIs("Uni", 3) || tagIs("Cal1", 4) || tagIs("Cal2", 4))) {
    ++stats_.malformed;  // a known tag with values that do not parse
    noteSkipped(static_cast<std::size_t>(end - begin));
    return;
  }
  if (printable(begin, end)) {
    noteFrame();
    emitMessage(Message{hostTime_, TextLine{std::string(begin, end)}});
  } else {
    noteSkipped(static_cast<std::size_t>(end - begin));
  }
}

std::array<std::uint8_t, kPacketSize> encodeCalPacket(const Calibration& c) {
  const Eigen::Matrix3d& w = c.softIron;
  const double offsets[16] = {c.accelZeroG.x(),
                              c.accelZeroG.y(),
                              c.accelZeroG.z(),
                              c.gyroZeroRate.x(),
                              c.gyroZeroRate.y(),
                              c.gyroZeroRate.z(),
                              c.hardIron.x(),
                              c.hardIron.y(),
                              c.hardIron.z(),
                              c.fieldUt,
                              w(0, 0),
                              w(1, 1),
                              w(2, 2),
                              w(0, 1),
                              w(0, 2),
                              w(1, 2)};
  std::vector<std::uint8_t> out{kMagic0, kMagic1};
  out.reserve(kPacketSize);
  for (double v : offsets) bytes::putLeFloat(out, static_cast<float>(v));
  const std::uint16_t crc = crc16Modbus(out.data(), out.size());
  bytes::putLe16(out, crc);
  std::array<std::uint8_t, kPacketSize> packet{};
  std::memcpy(packet.data(), out.data(), kPacketSize);
  return packet;
}

Calibration decodeCalPacket(const std::uint8_t* p, std::size_t size) {
  const std::string source = "motioncal calibration packet";
  if (size != kPacketSize)
    throw InputError(source, 0, "size " + std::to_string(size) + " bytes, expected 68");
  if (p[0] != kMagic0 || p[1] != kMagic1) throw InputError(source, 0, "magic is not 0x75 0x54");
  if (crc16Modbus(p, kPacketSize) != 0) {
    char what[80];
    std::snprintf(what, sizeof what, "CRC-16 mismatch: packet says 0x%04X, bytes give 0x%04X",
                  bytes::le16(p + 66), crc16Modbus(p, 66));
    throw InputError(source, 0, what);
  }
  float f[16];
  for (int i = 0; i < 16; ++i) f[i] = bytes::bitsToFloat(bytes::le32(p + 2 + 4 * i));
  Calibration c;
  c.accelZeroG = Eigen::Vector3d(f[0], f[1], f[2]);
  c.gyroZeroRate = Eigen::Vector3d(f[3], f[4], f[5]);
  c.hardIron = Eigen::Vector3d(f[6], f[7], f[8]);
  c.fieldUt = f[9];
  c.softIron << f[10], f[13], f[14], f[13], f[11], f[15], f[14], f[15], f[12];
  return c;
}

std::string encodeRaw(const std::array<int, 9>& v) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "Raw:%d,%d,%d,%d,%d,%d,%d,%d,%d\r\n", v[0], v[1], v[2], v[3], v[4],
                v[5], v[6], v[7], v[8]);
  return buf;
}

std::array<int, 9> rawCounts(const Eigen::Vector3d& acc, const Eigen::Vector3d& gyr,
                             const Eigen::Vector3d& magUt) {
  std::array<int, 9> c{};
  for (int i = 0; i < 3; ++i) {
    c[i] = static_cast<int>(acc[i] * 8192 / 9.8);
    c[3 + i] = static_cast<int>(gyr[i] * (180.0 / M_PI) * 16);
    c[6 + i] = static_cast<int>(magUt[i] * 10);
  }
  return c;
}

std::string encodeUni(const Eigen::Vector3d& acc, const Eigen::Vector3d& gyr,
                      const Eigen::Vector3d& magUt) {
  char buf[256];
  std::snprintf(buf, sizeof buf, "Uni:%.2f,%.2f,%.2f,%.4f,%.4f,%.4f,%.2f,%.2f,%.2f\r\n", acc.x(),
                acc.y(), acc.z(), gyr.x(), gyr.y(), gyr.z(), magUt.x(), magUt.y(), magUt.z());
  return buf;
}

namespace {
std::array<double, 10> cal1Values(const Calibration& c) {
  return {c.accelZeroG.x(),   c.accelZeroG.y(),   c.accelZeroG.z(), c.gyroZeroRate.x(),
          c.gyroZeroRate.y(), c.gyroZeroRate.z(), c.hardIron.x(),   c.hardIron.y(),
          c.hardIron.z(),     c.fieldUt};
}
std::array<double, 9> cal2Values(const Calibration& c) {
  std::array<double, 9> v{};
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k < 3; ++k) v[3 * r + k] = c.softIron(r, k);
  return v;
}
}  // namespace

std::string encodeCal1(const Calibration& c) {
  std::string s = "Cal1:";
  const auto v = cal1Values(c);
  appendValues(s, v.data(), 10, 3);
  return s;
}

std::string encodeCal2(const Calibration& c) {
  std::string s = "Cal2:";
  const auto v = cal2Values(c);
  appendValues(s, v.data(), 9, 4);
  return s;
}

EchoCheck compareEcho(const Calibration& sent, const Cal1Echo& cal1, const Cal2Echo& cal2) {
  // The board stores float32 and the packet carries only the upper triangle of the soft iron.
  const Calibration board = decodeCalPacket(encodeCalPacket(sent).data(), kPacketSize);
  const auto want1 = cal1Values(board);
  const auto want2 = cal2Values(board);
  EchoCheck check;
  check.motionCalStrict = true;
  auto compare = [&](const char* tag, int index, double want, double got, int decimals) {
    const double diff = std::fabs(got - want);
    // Half a unit of the printed last digit, plus float32 rounding of large values.
    const double resolution = 0.5 * std::pow(10.0, -decimals) + 1e-7 * std::fabs(want) + 1e-9;
    if (!(diff <= 0.0001 + 0.00003 * std::fabs(want))) check.motionCalStrict = false;
    if (!(diff <= resolution)) {
      char what[128];
      std::snprintf(what, sizeof what, "%s value %d: board echoes %.*f, sent %.6f", tag, index + 1,
                    decimals, got, want);
      check.problems.push_back(what);
    }
  };
  for (int i = 0; i < 10; ++i) compare("Cal1", i, want1[i], cal1.values[i], 3);
  for (int i = 0; i < 9; ++i) compare("Cal2", i, want2[i], cal2.values[i], 4);
  check.matches = check.problems.empty();
  if (!check.matches) check.motionCalStrict = false;
  return check;
}

}  // namespace magcal::codec::motioncal
