#include "device/simulator/simulated_xsens.h"

#include <algorithm>
#include <cmath>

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
  ReferenceReading r = physics_.reference(motion_.at(t));
  xsens::DataPacket p;
  xsens::Precision precision = xsens::Precision::Float32;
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
        p.quaternion = r.fluToEnu;
        break;
      case xsens::xdi::EulerAngles:
        p.eulerDeg = r.eulerDeg;
        break;
      case xsens::xdi::RotationMatrix:
        p.rotationMatrix = r.fluToEnu.toRotationMatrix();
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
  ++counter_;
  auto frame = xsens::encodeMtData2(p, precision);
  // The truth is what the frame says, so decode our own packet back rather than guess rounding.
  const std::size_t header = frame[3] == 0xFF ? 6 : 4;
  xsens::DataPacket sent = xsens::parseMtData2(frame.data() + header, frame.size() - header - 1);
  Sample s;
  s.hostTime = t;
  xsens::toSample(sent, s);
  emitTruth(s);
  return frame;
}

std::vector<std::uint8_t> SimulatedXsens::receive(const std::uint8_t* data, std::size_t size,
                                                  double t) {
  decoder_->feed(data, size, t);
  return std::exchange(pending_, {});
}

std::vector<std::uint8_t> SimulatedXsens::handle(const xsens::Message& m) {
  namespace mid = xsens::mid;
  switch (m.mid) {
    case mid::GoToConfig:
      measuring_ = false;
      return xsens::encodeMessage(mid::GoToConfigAck);
    case mid::GoToMeasurement:
      measuring_ = true;
      return xsens::encodeMessage(mid::GoToMeasurementAck);
    case mid::ReqDID:
      return xsens::encodeDeviceId(config_.deviceId);
    case mid::ReqProductCode: {
      std::string code = "MTi-G-700-2A8G4";
      return xsens::encodeMessage(mid::ProductCode,
                                  std::vector<std::uint8_t>(code.begin(), code.end()));
    }
    case mid::WakeUpAck:
      return {};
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
    case mid::Reset:
      measuring_ = false;
      return xsens::encodeMessage(mid::ResetAck);
    default:
      if (m.mid == mid::MTData2 || m.mid == mid::Error) return {};
      return xsens::encodeError(4);
  }
}

}  // namespace magcal::sim
