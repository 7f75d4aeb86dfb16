#include "device/codecs/xsens.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "core/common/input_error.h"
#include "device/codecs/bytes.h"

namespace magcal::codec::xsens {
namespace {

constexpr std::uint8_t kPreamble = 0xFA;
constexpr std::uint8_t kMasterBid = 0xFF;
constexpr std::uint8_t kExtLen = 0xFF;

std::size_t elementSize(Precision p) {
  switch (p) {
    case Precision::Float32:
    case Precision::Fp1220:
      return 4;
    case Precision::Fp1632:
      return 6;
    case Precision::Float64:
      return 8;
  }
  return 4;
}

double readElement(const std::uint8_t* p, Precision precision) {
  switch (precision) {
    case Precision::Float32:
      return bytes::bitsToFloat(bytes::be32(p));
    case Precision::Fp1220:
      return static_cast<std::int32_t>(bytes::be32(p)) / 1048576.0;
    case Precision::Fp1632: {
      // Fractional u32 first, then the signed 16-bit integer part.
      const std::uint32_t frac = bytes::be32(p);
      const auto whole = static_cast<std::int16_t>(bytes::be16(p + 4));
      const std::int64_t raw = static_cast<std::int64_t>(whole) * 4294967296LL + frac;
      return static_cast<double>(raw) / 4294967296.0;
    }
    case Precision::Float64:
      return bytes::bitsToDouble(bytes::be64(p));
  }
  return 0.0;
}

void writeElement(std::vector<std::uint8_t>& out, double v, Precision precision) {
  switch (precision) {
    case Precision::Float32:
      bytes::putBe32(out, bytes::floatBits(static_cast<float>(v)));
      return;
    case Precision::Fp1220: {
      const double scaled = std::clamp(std::round(v * 1048576.0), -2147483648.0, 2147483647.0);
      bytes::putBe32(out, static_cast<std::uint32_t>(static_cast<std::int32_t>(scaled)));
      return;
    }
    case Precision::Fp1632: {
      const double scaled =
          std::clamp(std::round(v * 4294967296.0), -140737488355328.0, 140737488355327.0);
      const auto raw = static_cast<std::int64_t>(scaled);
      bytes::putBe32(out, static_cast<std::uint32_t>(raw & 0xFFFFFFFF));
      bytes::putBe16(out, static_cast<std::uint16_t>(static_cast<std::int16_t>(raw >> 32)));
      return;
    }
    case Precision::Float64:
      bytes::putBe64(out, bytes::doubleBits(v));
      return;
  }
}

template <int N>
Eigen::Matrix<double, N, 1> readVector(const std::uint8_t* p, std::size_t size, std::uint16_t id) {
  const auto precision = static_cast<Precision>(id & xdi::PrecisionMask);
  const std::size_t es = elementSize(precision);
  if (size != es * N) {
    char what[96];
    std::snprintf(what, sizeof what, "MTData2 item 0x%04X has size %zu, expected %zu", id, size,
                  es * N);
    throw InputError("xsens", 0, what);
  }
  Eigen::Matrix<double, N, 1> v;
  for (int i = 0; i < N; ++i) v[i] = readElement(p + i * es, precision);
  return v;
}

void expectSize(std::uint16_t id, std::size_t size, std::size_t expected) {
  if (size != expected) {
    char what[96];
    std::snprintf(what, sizeof what, "MTData2 item 0x%04X has size %zu, expected %zu", id, size,
                  expected);
    throw InputError("xsens", 0, what);
  }
}

CoordSystem coordOf(std::uint16_t id) {
  switch (id & xdi::CoordMask) {
    case 0x4:
      return CoordSystem::NED;
    case 0x8:
      return CoordSystem::NWU;
    case 0x0:
      return CoordSystem::ENU;
  }
  char what[64];
  std::snprintf(what, sizeof what, "MTData2 item 0x%04X has an invalid coordinate system", id);
  throw InputError("xsens", 0, what);
}

std::vector<OutputConfig> parseOutputConfig(const std::vector<std::uint8_t>& payload) {
  std::vector<OutputConfig> entries;
  for (std::size_t i = 0; i + 4 <= payload.size(); i += 4)
    entries.push_back({bytes::be16(&payload[i]), bytes::be16(&payload[i + 2])});
  return entries;
}

// Counter, time and status items have no rate of their own; devices report them as 0xFFFF.
bool rateless(std::uint16_t id) {
  const std::uint16_t group = id & 0xF800;
  return group == 0x1000 || group == 0xE000;
}

std::string hex4(std::uint16_t v) {
  char s[8];
  std::snprintf(s, sizeof s, "0x%04X", v);
  return s;
}

// Total size of a complete, checksum-valid frame at p, or 0.
std::size_t validFrameAt(const std::uint8_t* p, std::size_t n, std::size_t& header,
                         std::size_t& length) {
  if (n < 5 || p[0] != kPreamble || p[1] != kMasterBid) return 0;
  header = 4;
  length = p[3];
  if (p[3] == kExtLen) {
    if (n < 7) return 0;
    header = 6;
    length = bytes::be16(p + 4);
    if (length > kMaxPayload) return 0;
  }
  const std::size_t total = header + length + 1;
  if (n < total) return 0;
  std::uint8_t sum = 0;
  for (std::size_t i = 1; i < total; ++i) sum = static_cast<std::uint8_t>(sum + p[i]);
  return sum == 0 ? total : 0;
}

// Whether a control message has the payload size real devices send; unknown MIDs are not.
bool plausibleControl(std::uint8_t id, std::size_t length) {
  switch (id) {
    case mid::ReqDID:
    case mid::GoToMeasurement:
    case mid::GoToMeasurementAck:
    case mid::ReqProductCode:
    case mid::GoToConfig:
    case mid::GoToConfigAck:
    case mid::ReqData:
    case mid::WakeUp:
    case mid::WakeUpAck:
    case mid::Reset:
    case mid::ResetAck:
      return length == 0;
    case mid::DeviceID:
      return length == 4 || length == 8;
    case mid::SetBaudrate:
    case mid::SetBaudrateAck:
      return length <= 1;
    case mid::ProductCode:
      return length <= 64;
    case mid::Error:
    case mid::Warning:
      return length >= 1;
    case mid::SetOutputConfiguration:
    case mid::OutputConfiguration:
      return length % 4 == 0 && length <= 128;
    case mid::ReqConfiguration:
    case mid::RestoreFactoryDef:
    case mid::RestoreFactoryDefAck:
    case mid::ReqFWRev:
    case mid::ReqHardwareVersion:
    case mid::ReqAvailableFilterProfiles:
      return length == 0;
    case mid::Configuration:
      return length == 118;
    case mid::FirmwareRev:
      return length == 3 || length == 11;
    case mid::HardwareVersion:
      return length == 2;
    case mid::SetSyncSettings:
    case mid::SetSyncSettingsAck:
      return length % 12 == 0 && length <= 12 * 8;
    case mid::SetOptionFlags:
      return length == 0 || length == 8;
    case mid::SetOptionFlagsAck:
      return length == 0 || length == 4;
    case mid::AvailableFilterProfiles:
      return length % 22 == 0 && length <= 22 * 8;
    case mid::SetFilterProfile:
    case mid::SetFilterProfileAck:
    case mid::SetLocationID:
    case mid::SetLocationIDAck:
    case mid::SetStringOutputType:
    case mid::SetStringOutputTypeAck:
    case mid::SetErrorMode:
    case mid::SetErrorModeAck:
      return length == 0 || length == 2;
    case mid::SetLatLonAlt:
    case mid::SetLatLonAltAck:
      return length == 0 || length == 12 || length == 24;
    case mid::SetAlignmentRotation:
      return length == 1 || length == 17;
    case mid::SetAlignmentRotationAck:
      return length == 0 || length == 16 || length == 17;
    default:
      return false;
  }
}

bool plausibleFrame(const std::uint8_t* p, std::size_t header, std::size_t length) {
  if (p[2] != mid::MTData2) return plausibleControl(p[2], length);
  try {
    (void)parseMtData2(p + header, length);
    return true;
  } catch (const InputError&) {
    return false;
  }
}

// An 8-bit sum passes for 1 in 256 false starts in garbage. A doubtful frame (unknown MID, odd
// size) that overlaps a plausible frame starting inside it is taken to be such a false start.
bool overlapsPlausibleFrame(const std::uint8_t* p, std::size_t n, std::size_t total) {
  int candidates = 0;  // bounded, so a crafted frame full of preambles cannot stall the decoder
  for (std::size_t j = 1; j + 1 < total && candidates < 32; ++j) {
    if (p[j] != kPreamble || p[j + 1] != kMasterBid) continue;
    ++candidates;
    std::size_t header = 0, length = 0;
    if (validFrameAt(p + j, n - j, header, length) && plausibleFrame(p + j, header, length))
      return true;
  }
  return false;
}

}  // namespace

void XsensDecoder::feed(const std::uint8_t* data, std::size_t size, double hostTime) {
  stats_.bytes += size;
  hostTime_ = hostTime;
  framer_.append(data, size);
  parse(false);
}

void XsensDecoder::finish() { parse(true); }

void XsensDecoder::parse(bool final) {
  for (;;) {
    const std::uint8_t* p = framer_.data();
    const std::size_t n = framer_.size();
    if (n == 0) return;
    if (p[0] != kPreamble) {
      const void* at = std::memchr(p, kPreamble, n);
      const std::size_t skip =
          at ? static_cast<std::size_t>(static_cast<const std::uint8_t*>(at) - p) : n;
      noteSkipped(skip);
      framer_.consume(skip);
      continue;
    }
    // A frame start that cannot be a frame costs exactly its preamble byte.
    auto dropPreamble = [&] {
      noteSkipped(1);
      framer_.consume(1);
    };
    if (n < 4) {
      if (n >= 2 && p[1] != kMasterBid) {
        dropPreamble();
        continue;
      }
      if (final) {
        dropPreamble();
        continue;
      }
      return;
    }
    if (p[1] != kMasterBid) {
      dropPreamble();
      continue;
    }
    std::size_t header = 4;
    std::size_t length = p[3];
    if (p[3] == kExtLen) {
      if (n < 6) {
        if (final) {
          dropPreamble();
          continue;
        }
        return;
      }
      header = 6;
      length = bytes::be16(p + 4);
      if (length > kMaxPayload) {
        dropPreamble();
        continue;
      }
    }
    const std::size_t total = header + length + 1;
    if (n < total) {
      if (final) {
        dropPreamble();
        continue;
      }
      return;
    }
    std::uint8_t sum = 0;
    for (std::size_t i = 1; i < total; ++i) sum = static_cast<std::uint8_t>(sum + p[i]);
    if (sum != 0) {
      ++stats_.checksumErrors;
      dropPreamble();
      continue;
    }
    if (p[2] != mid::MTData2 && !plausibleControl(p[2], length) &&
        overlapsPlausibleFrame(p, n, total)) {
      dropPreamble();
      continue;
    }
    if (!handle(p, header, length)) {
      // An 8-bit sum passes by chance for 1 in 256 false starts; an MTData2 that does not parse is
      // more likely one of those than a real frame, so only its preamble is given up.
      dropPreamble();
      continue;
    }
    framer_.consume(total);
  }
}

bool XsensDecoder::handle(const std::uint8_t* frame, std::size_t headerSize,
                          std::size_t payloadSize) {
  const std::uint8_t id = frame[2];
  const std::uint8_t* payload = frame + headerSize;
  if (id == mid::MTData2) {
    DataPacket packet;
    try {
      packet = parseMtData2(payload, payloadSize);
    } catch (const InputError&) {
      ++stats_.malformed;
      return false;
    }
    noteFrame();
    if (packet.packetCounter) noteCounter(*packet.packetCounter, 65536);
    Sample sample;
    sample.hostTime = hostTime_;
    toSample(packet, sample);
    emitSample(std::move(sample));
    if (emitData_) {
      Message m;
      m.hostTime = hostTime_;
      m.bid = frame[1];
      m.mid = id;
      m.data = std::move(packet);
      emitMessage(std::move(m));
    }
    return true;
  }
  noteFrame();
  Message m;
  m.hostTime = hostTime_;
  m.bid = frame[1];
  m.mid = id;
  m.payload.assign(payload, payload + payloadSize);
  switch (id) {
    case mid::DeviceID:
      if (payloadSize >= 4) m.deviceId = bytes::be32(payload);
      break;
    case mid::Error:
      if (payloadSize >= 1) {
        m.errorCode = payload[0];
        m.errorText = errorMeaning(payload[0]);
      }
      break;
    case mid::SetOutputConfiguration:
    case mid::OutputConfiguration:
      m.outputConfig = parseOutputConfig(m.payload);
      break;
    case mid::ProductCode:
      m.productCode.assign(reinterpret_cast<const char*>(payload), payloadSize);
      while (!m.productCode.empty() &&
             (m.productCode.back() == ' ' || m.productCode.back() == '\0'))
        m.productCode.pop_back();
      break;
    default:
      break;
  }
  emitMessage(std::move(m));
  return true;
}

std::size_t frameHeaderSize(const std::vector<std::uint8_t>& frame) {
  return frame.at(3) == 0xFF ? 6 : 4;
}

DataPacket parseMtData2(const std::uint8_t* payload, std::size_t size) {
  DataPacket packet;
  std::size_t pos = 0;
  while (pos < size) {
    if (size - pos < 3) throw InputError("xsens", 0, "MTData2 ends inside an item header");
    const std::uint16_t id = bytes::be16(payload + pos);
    const std::size_t itemSize = payload[pos + 2];
    const std::uint8_t* v = payload + pos + 3;
    if (size - pos - 3 < itemSize) {
      throw InputError("xsens", 0,
                       "MTData2 item " + hex4(id) + " overruns the payload by " +
                           std::to_string(itemSize - (size - pos - 3)) + " bytes");
    }
    switch (id & xdi::TypeMask) {
      case xdi::PacketCounter:
        expectSize(id, itemSize, 2);
        packet.packetCounter = bytes::be16(v);
        break;
      case xdi::SampleTimeFine:
        expectSize(id, itemSize, 4);
        packet.sampleTimeFine = bytes::be32(v);
        break;
      case xdi::Quaternion: {
        const auto q = readVector<4>(v, itemSize, id);
        packet.quaternion = Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
        packet.orientationFrame = coordOf(id);
        break;
      }
      case xdi::RotationMatrix: {
        const auto m = readVector<9>(v, itemSize, id);
        // Column-major on the wire.
        packet.rotationMatrix = Eigen::Map<const Eigen::Matrix3d>(m.data());
        packet.orientationFrame = coordOf(id);
        break;
      }
      case xdi::EulerAngles:
        packet.eulerDeg = readVector<3>(v, itemSize, id);
        packet.orientationFrame = coordOf(id);
        break;
      case xdi::Acceleration:
        packet.acc = readVector<3>(v, itemSize, id);
        break;
      case xdi::RateOfTurn:
        packet.gyr = readVector<3>(v, itemSize, id);
        break;
      case xdi::MagneticField:
        packet.mag = readVector<3>(v, itemSize, id);
        break;
      case xdi::StatusWord:
        expectSize(id, itemSize, 4);
        packet.statusWord = bytes::be32(v);
        break;
      case xdi::StatusByte:
        expectSize(id, itemSize, 1);
        if (!packet.statusWord) packet.statusWord = v[0];
        break;
      default:
        packet.unknownXdis.push_back(id);
        break;
    }
    pos += 3 + itemSize;
  }
  return packet;
}

Eigen::Quaterniond frameToEnu(CoordSystem frame) {
  Eigen::Matrix3d m;
  switch (frame) {
    case CoordSystem::NED:  // E = y, N = x, U = -z
      m << 0, 1, 0, 1, 0, 0, 0, 0, -1;
      break;
    case CoordSystem::NWU:  // E = -W, N = x, U = z
      m << 0, -1, 0, 1, 0, 0, 0, 0, 1;
      break;
    case CoordSystem::ENU:
    default:
      m.setIdentity();
      break;
  }
  return Eigen::Quaterniond(m);
}

void toSample(const DataPacket& packet, Sample& sample) {
  if (packet.packetCounter) sample.counter = *packet.packetCounter;
  if (packet.sampleTimeFine) sample.deviceTime = *packet.sampleTimeFine / 10000.0;
  sample.acc = packet.acc;
  sample.gyr = packet.gyr;
  sample.mag = packet.mag;
  sample.status = packet.statusWord;
  sample.eulerDeg = packet.eulerDeg;
  std::optional<Eigen::Quaterniond> q;
  if (packet.quaternion) {
    q = packet.quaternion->normalized();
  } else if (packet.rotationMatrix) {
    q = Eigen::Quaterniond(*packet.rotationMatrix).normalized();
  } else if (packet.eulerDeg) {
    const Eigen::Vector3d r = *packet.eulerDeg * (M_PI / 180.0);
    q = Eigen::AngleAxisd(r.z(), Eigen::Vector3d::UnitZ()) *
        Eigen::AngleAxisd(r.y(), Eigen::Vector3d::UnitY()) *
        Eigen::AngleAxisd(r.x(), Eigen::Vector3d::UnitX());
  }
  if (q) {
    const Eigen::Quaterniond enu = frameToEnu(packet.orientationFrame) * *q;
    sample.orientation = enu;
    // Heading of the sensor x axis, clockwise from north.
    const Eigen::Vector3d x = enu * Eigen::Vector3d::UnitX();
    if (std::hypot(x.x(), x.y()) > 1e-9) {
      double h = std::atan2(x.x(), x.y()) * 180.0 / M_PI;
      if (h < 0) h += 360.0;
      sample.headingDeg = h;
    }
  }
}

std::vector<std::uint8_t> encodeMessage(std::uint8_t id, const std::vector<std::uint8_t>& payload,
                                        std::uint8_t bid) {
  if (payload.size() > kMaxPayload)
    throw InputError("xsens", 0,
                     "payload of " + std::to_string(payload.size()) + " bytes exceeds 8185");
  std::vector<std::uint8_t> out;
  out.reserve(payload.size() + 7);
  out.push_back(kPreamble);
  out.push_back(bid);
  out.push_back(id);
  if (payload.size() < kExtLen) {
    out.push_back(static_cast<std::uint8_t>(payload.size()));
  } else {
    out.push_back(kExtLen);
    bytes::putBe16(out, static_cast<std::uint16_t>(payload.size()));
  }
  out.insert(out.end(), payload.begin(), payload.end());
  std::uint8_t sum = 0;
  for (std::size_t i = 1; i < out.size(); ++i) sum = static_cast<std::uint8_t>(sum + out[i]);
  out.push_back(static_cast<std::uint8_t>(0x100 - sum));
  return out;
}

std::vector<std::uint8_t> encodeMtData2(const DataPacket& packet, Precision precision) {
  std::vector<std::uint8_t> p;
  p.reserve(128);
  const auto fmt = static_cast<std::uint16_t>(precision);
  const auto coord = static_cast<std::uint16_t>(packet.orientationFrame);
  const std::size_t es = elementSize(precision);
  auto item = [&](std::uint16_t id, const double* v, int n) {
    bytes::putBe16(p, id);
    p.push_back(static_cast<std::uint8_t>(es * n));
    for (int i = 0; i < n; ++i) writeElement(p, v[i], precision);
  };
  if (packet.packetCounter) {
    bytes::putBe16(p, xdi::PacketCounter);
    p.push_back(2);
    bytes::putBe16(p, *packet.packetCounter);
  }
  if (packet.sampleTimeFine) {
    bytes::putBe16(p, xdi::SampleTimeFine);
    p.push_back(4);
    bytes::putBe32(p, *packet.sampleTimeFine);
  }
  if (packet.quaternion) {
    const Eigen::Quaterniond& q = *packet.quaternion;
    const double v[4] = {q.w(), q.x(), q.y(), q.z()};
    item(xdi::Quaternion | coord | fmt, v, 4);
  }
  if (packet.rotationMatrix)
    item(xdi::RotationMatrix | coord | fmt, packet.rotationMatrix->data(), 9);
  if (packet.eulerDeg) item(xdi::EulerAngles | coord | fmt, packet.eulerDeg->data(), 3);
  if (packet.acc) item(xdi::Acceleration | fmt, packet.acc->data(), 3);
  if (packet.gyr) item(xdi::RateOfTurn | fmt, packet.gyr->data(), 3);
  if (packet.mag) item(xdi::MagneticField | fmt, packet.mag->data(), 3);
  if (packet.statusWord) {
    bytes::putBe16(p, xdi::StatusWord);
    p.push_back(4);
    bytes::putBe32(p, *packet.statusWord);
  }
  return encodeMessage(mid::MTData2, p);
}

namespace {
std::vector<std::uint8_t> configPayload(const std::vector<OutputConfig>& entries) {
  if (entries.size() > 32)
    throw InputError("xsens", 0,
                     "SetOutputConfiguration has " + std::to_string(entries.size()) +
                         " entries, at most 32 allowed");
  std::vector<std::uint8_t> p;
  for (const auto& e : entries) {
    bytes::putBe16(p, e.xdi);
    bytes::putBe16(p, e.frequency);
  }
  return p;
}
}  // namespace

std::vector<std::uint8_t> encodeSetOutputConfiguration(const std::vector<OutputConfig>& entries) {
  return encodeMessage(mid::SetOutputConfiguration, configPayload(entries));
}
std::vector<std::uint8_t> encodeOutputConfigurationAck(const std::vector<OutputConfig>& applied) {
  return encodeMessage(mid::OutputConfiguration, configPayload(applied));
}
std::vector<std::uint8_t> encodeDeviceId(std::uint32_t deviceId) {
  std::vector<std::uint8_t> p;
  bytes::putBe32(p, deviceId);
  return encodeMessage(mid::DeviceID, p);
}
std::vector<std::uint8_t> encodeError(std::uint8_t code) {
  return encodeMessage(mid::Error, {code});
}
std::vector<std::uint8_t> encodeGoToConfig() { return encodeMessage(mid::GoToConfig); }
std::vector<std::uint8_t> encodeGoToMeasurement() { return encodeMessage(mid::GoToMeasurement); }
std::vector<std::uint8_t> encodeReqDID() { return encodeMessage(mid::ReqDID); }
std::vector<std::uint8_t> encodeWakeUp() { return encodeMessage(mid::WakeUp); }
std::vector<std::uint8_t> encodeWakeUpAck() { return encodeMessage(mid::WakeUpAck); }

std::string errorMeaning(std::uint8_t code) {
  switch (code) {
    case 0:
      return "no error";
    case 3:
      return "period sent is not within the valid range";
    case 4:
      return "message sent is invalid or not implemented";
    case 30:
      return "timer overflow";
    case 32:
      return "requested baud rate out of range";
    case 33:
      return "invalid parameter";
    case 35:
      return "TX PC buffer full";
    case 36:
      return "TX buffer overflow";
    case 40:
      return "device error, update firmware";
    case 41:
      return "output data exceeds the bus bandwidth (baud rate too low)";
    case 42:
      return "sample buffer full";
    case 45:
      return "power dip";
    case 47:
      return "temperature out of limits";
    case 49:
      return "filter profile not available";
    case 50:
      return "settings in non-volatile memory invalid";
    default:
      return "unknown error code " + std::to_string(code);
  }
}

ConfigCheck compareOutputConfiguration(const std::vector<OutputConfig>& requested,
                                       const std::vector<OutputConfig>& acked) {
  ConfigCheck check;
  std::vector<bool> used(acked.size(), false);
  for (const auto& want : requested) {
    std::size_t found = acked.size();
    for (std::size_t i = 0; i < acked.size(); ++i) {
      if (!used[i] && acked[i].xdi == want.xdi) {
        found = i;
        break;
      }
    }
    if (found == acked.size()) {
      check.problems.push_back("XDI " + hex4(want.xdi) + " requested at " +
                               std::to_string(want.frequency) + " Hz is missing from the ack");
      continue;
    }
    used[found] = true;
    const std::uint16_t got = acked[found].frequency;
    const bool same = got == want.frequency;
    const bool maxRate = want.frequency == 0xFFFF && got != 0;
    const bool ratelessOk = rateless(want.xdi) && want.frequency != 0 && got == 0xFFFF;
    if (!same && !maxRate && !ratelessOk) {
      check.problems.push_back("XDI " + hex4(want.xdi) + " requested at " +
                               std::to_string(want.frequency) + " Hz, device applied " +
                               std::to_string(got) + " Hz");
    }
  }
  for (std::size_t i = 0; i < acked.size(); ++i) {
    if (!used[i])
      check.problems.push_back("XDI " + hex4(acked[i].xdi) + " at " +
                               std::to_string(acked[i].frequency) +
                               " Hz is in the ack but was not requested");
  }
  check.ok = check.problems.empty();
  return check;
}

}  // namespace magcal::codec::xsens
