#include "device/simulator/simulated_xsens.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>

namespace magcal::sim {
namespace xsens = codec::xsens;

SimulatedXsens::SimulatedXsens(const XsensConfig& config)
    : config_(config),
      motion_(config.scenario, config.seed),
      physics_(ErrorModel{}, EarthField{}, config.seed + 202),
      decoder_(codec::makeDecoder("xsens")) {
  using namespace xsens::xdi;
  output_ = {{PacketCounter, 0xFFFF}, {SampleTimeFine, 0xFFFF}, {Quaternion, 0xFFFF},
             {Acceleration, 0xFFFF},  {RateOfTurn, 0xFFFF},     {MagneticField, 0xFFFF},
             {StatusWord, 0xFFFF}};
  decoder_->setMessageHandler([this](const codec::Message& m) {
    if (auto* x = std::get_if<xsens::Message>(&m)) {
      auto answer = handle(*x);
      pending_.insert(pending_.end(), answer.begin(), answer.end());
    }
  });
}

std::vector<std::uint8_t> SimulatedXsens::tick(double t) {
  if (!measuring_) return {};
  xsens::Precision precision = xsens::Precision::Float32;
  const xsens::DataPacket p = packetAt(physics_.reference(motion_.at(t)), t, precision);
  ++counter_;
  auto frame = xsens::encodeMtData2(p, precision);
  // The truth is what the frame says, so decode our own packet back rather than guess rounding.
  const std::size_t header = xsens::frameHeaderSize(frame);
  xsens::DataPacket sent = xsens::parseMtData2(frame.data() + header, frame.size() - header - 1);
  Sample s;
  s.hostTime = t;
  xsens::toSample(sent, s);
  emitTruth(s);
  return frame;
}

xsens::DataPacket SimulatedXsens::packetAt(const ReferenceReading& r, double t,
                                           xsens::Precision& precision) {
  xsens::DataPacket p;
  // Orientation in the frame the host asked for (coordinate bits of the orientation items).
  for (const auto& item : output_)
    if ((item.xdi & 0xF800) == 0x2000 && item.frequency != 0)
      p.orientationFrame = static_cast<xsens::CoordSystem>(item.xdi & xsens::xdi::CoordMask);
  const Eigen::Quaterniond q =
      (xsens::frameToEnu(p.orientationFrame).conjugate() * r.fluToEnu).normalized();
  const Eigen::Matrix3d m = q.toRotationMatrix();
  const Eigen::Vector3d euler =
      Eigen::Vector3d(std::atan2(m(2, 1), m(2, 2)), -std::asin(std::clamp(m(2, 0), -1.0, 1.0)),
                      std::atan2(m(1, 0), m(0, 0))) *
      (180.0 / M_PI);
  for (const auto& item : output_) {
    if (item.frequency == 0) continue;
    switch (item.xdi & xsens::xdi::TypeMask) {
      case xsens::xdi::PacketCounter:
        p.packetCounter = counter_;
        break;
      case xsens::xdi::SampleTimeFine:
        p.sampleTimeFine = static_cast<std::uint32_t>(
            std::llround(config_.clock.deviceTime(t) * 10000.0) & 0xFFFFFFFFll);
        break;
      case xsens::xdi::Quaternion:
        p.quaternion = q;
        break;
      case xsens::xdi::EulerAngles:
        p.eulerDeg = euler;
        break;
      case xsens::xdi::RotationMatrix:
        p.rotationMatrix = m;
        break;
      case xsens::xdi::Acceleration:
        p.acc = r.acc;
        break;
      case xsens::xdi::RateOfTurn:
        p.gyr = r.gyr;
        break;
      case xsens::xdi::MagneticField:
        p.mag = r.mag;
        break;
      case xsens::xdi::StatusWord:
        p.statusWord = 0x00000003;
        break;  // self test ok, orientation valid
      default:
        continue;
    }
    if ((item.xdi & 0xF000) != 0x1000 && (item.xdi & 0xFFF0) != xsens::xdi::StatusWord)
      precision = static_cast<xsens::Precision>(item.xdi & xsens::xdi::PrecisionMask);
  }
  return p;
}

std::vector<std::uint8_t> SimulatedXsens::receive(const std::uint8_t* data, std::size_t size,
                                                  double t) {
  decoder_->feed(data, size, t);
  return std::exchange(pending_, {});
}

namespace {

void putBe(std::vector<std::uint8_t>& out, std::uint64_t value, int bytes) {
  for (int i = bytes - 1; i >= 0; --i) out.push_back(static_cast<std::uint8_t>(value >> (8 * i)));
}

std::uint64_t getBe(const std::vector<std::uint8_t>& in, std::size_t at, int bytes) {
  std::uint64_t v = 0;
  for (int i = 0; i < bytes; ++i) v = (v << 8) | in.at(at + i);
  return v;
}

std::vector<std::uint8_t> identityQuaternion() {
  std::vector<std::uint8_t> q;
  for (float v : {1.0f, 0.0f, 0.0f, 0.0f}) {
    std::uint32_t bits;
    std::memcpy(&bits, &v, sizeof bits);
    putBe(q, bits, 4);
  }
  return q;
}

// Simulated identity of the unit; any plausible values do, hosts only display them.
constexpr std::uint8_t kFirmware[3] = {1, 8, 2};  // major, minor, revision
constexpr std::uint32_t kFirmwareBuild = 58, kFirmwareSvn = 62870;
constexpr std::uint16_t kHardwareVersion = 0x0200;  // 2.0: major in the high byte (xspublic)
constexpr char kProductCode[] = "MTi-G-700-2A8G4";
constexpr double kPeriodTicksPerSecond = 115200.0;  // ReqConfiguration's period unit

}  // namespace

std::vector<std::uint8_t> SimulatedXsens::configurationPayload() {
  // 118 bytes, field order of mtdevice.py GetConfiguration ('!IHHHHI8s8s32x32xHIHHI8x').
  std::vector<std::uint8_t> c;
  putBe(c, config_.deviceId, 4);
  putBe(c, static_cast<std::uint16_t>(std::lround(kPeriodTicksPerSecond / config_.rateHz)), 2);
  putBe(c, 0, 2);  // output skip factor
  putBe(c, 0, 2);  // SyncIn mode
  putBe(c, 0, 2);  // SyncIn skip factor
  putBe(c, 0, 4);  // SyncIn offset
  for (char ch : std::string("20250101")) c.push_back(static_cast<std::uint8_t>(ch));  // date
  for (char ch : std::string("00000000")) c.push_back(static_cast<std::uint8_t>(ch));  // time
  c.insert(c.end(), 64, 0);                                                            // reserved
  putBe(c, 1, 2);  // number of devices
  putBe(c, config_.deviceId, 4);
  xsens::Precision precision = xsens::Precision::Float32;
  // A level, still reading: only the size matters, and the noise generator stays untouched.
  ReferenceReading still;
  still.fluToEnu.setIdentity();
  still.eulerDeg.setZero();
  still.mag = Eigen::Vector3d::UnitX();
  still.acc = Eigen::Vector3d::UnitZ() * 9.81;
  still.gyr.setZero();
  const auto frame = xsens::encodeMtData2(packetAt(still, 0.0, precision), precision);
  const std::size_t header = xsens::frameHeaderSize(frame);
  putBe(c, frame.size() - header - 1, 2);  // data length of one MTData2
  putBe(c, 0, 2);                          // legacy output mode
  putBe(c, 0, 4);                          // legacy output settings
  c.insert(c.end(), 8, 0);                 // reserved
  return c;
}

std::vector<std::uint8_t> SimulatedXsens::informational(std::uint8_t id) {
  namespace mid = xsens::mid;
  switch (id) {
    case mid::ReqDID:
      return xsens::encodeDeviceId(config_.deviceId);
    case mid::ReqProductCode:
      return xsens::encodeMessage(mid::ProductCode,
                                  std::vector<std::uint8_t>(kProductCode, kProductCode + 15));
    case mid::ReqFWRev: {
      // The 11-byte form (major, minor, revision, build u32, svn u32) of mk4 firmware.
      std::vector<std::uint8_t> p(kFirmware, kFirmware + 3);
      putBe(p, kFirmwareBuild, 4);
      putBe(p, kFirmwareSvn, 4);
      return xsens::encodeMessage(mid::FirmwareRev, p);
    }
    case mid::ReqHardwareVersion: {
      std::vector<std::uint8_t> p;
      putBe(p, kHardwareVersion, 2);
      return xsens::encodeMessage(mid::HardwareVersion, p);
    }
    default:
      return {};
  }
}

std::vector<std::uint8_t> SimulatedXsens::setting(const xsens::Message& m) {
  namespace mid = xsens::mid;
  const auto& p = m.payload;
  const bool request = p.empty();
  auto answer = [&](std::vector<std::uint8_t> value) {
    return xsens::encodeMessage(static_cast<std::uint8_t>(m.mid + 1), value);
  };
  auto u16 = [](std::uint64_t v) {
    std::vector<std::uint8_t> out;
    putBe(out, v, 2);
    return out;
  };
  switch (m.mid) {
    case mid::ReqConfiguration:
      return answer(configurationPayload());
    case mid::SetBaudrate:
      if (request) return answer({settings_.baudCode});
      if (p.size() != 1) return xsens::encodeError(33);
      settings_.baudCode = p[0];  // takes effect after a reset on a real unit; ptys ignore it
      return answer({});
    case mid::SetErrorMode:
      if (request) return answer(u16(settings_.errorMode));
      if (p.size() != 2 || getBe(p, 0, 2) > 3) return xsens::encodeError(33);
      settings_.errorMode = static_cast<std::uint16_t>(getBe(p, 0, 2));
      return answer({});
    case mid::SetOptionFlags: {
      if (request) {
        std::vector<std::uint8_t> out;
        putBe(out, settings_.optionFlags, 4);
        return answer(out);
      }
      if (p.size() != 8) return xsens::encodeError(33);
      settings_.optionFlags |= static_cast<std::uint32_t>(getBe(p, 0, 4));   // set flags
      settings_.optionFlags &= ~static_cast<std::uint32_t>(getBe(p, 4, 4));  // clear flags
      return answer({});
    }
    case mid::SetLocationID:
      if (request) return answer(u16(settings_.locationId));
      if (p.size() != 2) return xsens::encodeError(33);
      settings_.locationId = static_cast<std::uint16_t>(getBe(p, 0, 2));
      return answer({});
    case mid::SetStringOutputType:
      if (request) return answer(u16(settings_.stringOutputType));
      if (p.size() != 2) return xsens::encodeError(33);
      settings_.stringOutputType = static_cast<std::uint16_t>(getBe(p, 0, 2));
      return answer({});
    case mid::SetSyncSettings:
      if (request) return answer(settings_.syncSettings);
      if (p.size() % 12 != 0) return xsens::encodeError(33);
      settings_.syncSettings = p;
      return answer({});
    case mid::SetLatLonAlt:
      if (request) return answer(settings_.latLonAlt);
      if (p.size() != 24) return xsens::encodeError(33);
      settings_.latLonAlt = p;
      return answer({});
    case mid::SetAlignmentRotation: {
      // The request carries the parameter (0 sensor, 1 local); the answer repeats it.
      if (p.empty() || p[0] > 1) return xsens::encodeError(33);
      auto& q = settings_.alignment[p[0]];
      if (q.empty()) q = identityQuaternion();
      if (p.size() == 1) {
        std::vector<std::uint8_t> out{p[0]};
        out.insert(out.end(), q.begin(), q.end());
        return answer(out);
      }
      if (p.size() != 17) return xsens::encodeError(33);
      q.assign(p.begin() + 1, p.end());
      return answer({});
    }
    case mid::RestoreFactoryDef:
      settings_ = Settings{};
      return xsens::encodeMessage(mid::RestoreFactoryDefAck);
    default:
      return {};
  }
}

std::vector<std::uint8_t> SimulatedXsens::handle(const xsens::Message& m) {
  namespace mid = xsens::mid;
  if (m.mid == mid::MTData2 || m.mid == mid::Error) return {};
  if (std::find(config_.refusedMids.begin(), config_.refusedMids.end(), m.mid) !=
      config_.refusedMids.end())
    return xsens::encodeError(4);
  if (auto answer = informational(m.mid); !answer.empty()) return answer;
  switch (m.mid) {
    case mid::GoToConfig:
      measuring_ = false;
      return xsens::encodeMessage(mid::GoToConfigAck);
    case mid::GoToMeasurement:
      measuring_ = true;
      return xsens::encodeMessage(mid::GoToMeasurementAck);
    case mid::WakeUpAck:
      return {};
    case mid::Reset:
      measuring_ = false;
      return xsens::encodeMessage(mid::ResetAck);
    case mid::SetOutputConfiguration: {
      if (measuring_) return xsens::encodeError(4);  // only valid in config state
      if (m.outputConfig.empty()) return xsens::encodeOutputConfigurationAck(output_);  // request
      if (m.outputConfig.size() > 32) return xsens::encodeError(33);
      std::vector<xsens::OutputConfig> applied;
      for (auto item : m.outputConfig) {
        bool noRate =
            (item.xdi & 0xF000) == 0x1000 || (item.xdi & 0xFFF0) == xsens::xdi::StatusWord;
        if (noRate && item.frequency != 0) item.frequency = 0xFFFF;
        applied.push_back(item);
      }
      output_ = applied;
      return xsens::encodeOutputConfigurationAck(applied);
    }
    default:
      if (measuring_) return xsens::encodeError(4);  // settings only in config state
      if (auto answer = setting(m); !answer.empty()) return answer;
      return xsens::encodeError(4);
  }
}

}  // namespace magcal::sim
