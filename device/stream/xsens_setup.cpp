#include "device/stream/xsens_setup.h"

#include <cstdio>
#include <functional>

#include "device/codecs/xsens.h"

namespace magcal::device {
namespace xsens = codec::xsens;

std::vector<xsens::OutputConfig> referenceOutputs(std::uint16_t rateHz) {
  using namespace xsens::xdi;
  return {{PacketCounter, 0xFFFF}, {SampleTimeFine, 0xFFFF}, {Quaternion, rateHz},
          {Acceleration, rateHz},  {RateOfTurn, rateHz},     {MagneticField, rateHz},
          {StatusWord, 0xFFFF}};
}

namespace {

using Exchange = std::function<std::optional<xsens::Message>(const std::vector<std::uint8_t>&,
                                                             std::uint8_t, const char*, bool)>;

std::string versionText(const std::vector<std::uint8_t>& p) {
  std::string text;
  for (std::size_t i = 0; i < 3 && i < p.size(); ++i) text += (i ? "." : "") + std::to_string(p[i]);
  if (p.size() >= 11) {
    const auto be32 = [&](std::size_t at) {
      return (std::uint32_t{p[at]} << 24) | (std::uint32_t{p[at + 1]} << 16) |
             (std::uint32_t{p[at + 2]} << 8) | p[at + 3];
    };
    text += " build " + std::to_string(be32(3)) + " rev " + std::to_string(be32(7));
  }
  return text;
}

/// Product code, firmware and hardware version: nice to show, not needed to stream.
void readIdentity(const Exchange& exchange, XsensSetupResult& result) {
  namespace mid = xsens::mid;
  if (auto m = exchange(xsens::encodeMessage(mid::ReqProductCode), mid::ProductCode,
                        "ReqProductCode", true)) {
    result.productCode = m->productCode;
    while (!result.productCode.empty() &&
           (result.productCode.back() == ' ' || result.productCode.back() == '\0'))
      result.productCode.pop_back();
  }
  if (auto m = exchange(xsens::encodeMessage(mid::ReqFWRev), mid::FirmwareRev, "ReqFWRev", true))
    result.firmwareRevision = versionText(m->payload);
  if (auto m = exchange(xsens::encodeMessage(mid::ReqHardwareVersion), mid::HardwareVersion,
                        "ReqHardwareVersion", true);
      m && m->payload.size() >= 2)
    result.hardwareVersion = std::to_string(m->payload[0]) + "." + std::to_string(m->payload[1]);
}

/// After a failed step: back to measurement, so the device streams as it did before.
XsensSetupResult& leaveConfig(const Exchange& exchange, XsensSetupResult& result) {
  (void)exchange(xsens::encodeGoToMeasurement(), xsens::mid::GoToMeasurementAck,
                 "GoToMeasurement (after the failure)", false);
  return result;
}

}  // namespace

XsensSetupResult configureXsens(StreamReader& stream,
                                const std::vector<xsens::OutputConfig>& outputs, int timeoutMs) {
  XsensSetupResult result;
  // Sends a request and waits for its ack MID, or for an Error message.
  // Optional steps report to `notes`, required ones to `problems`.
  auto exchange = [&](const std::vector<std::uint8_t>& frame, std::uint8_t ackMid, const char* step,
                      bool optional = false) -> std::optional<xsens::Message> {
    auto& report = optional ? result.notes : result.problems;
    try {
      stream.send(frame, timeoutMs);
    } catch (const TransportError& e) {
      result.problems.push_back(std::string(step) + ": " + e.what());
      return std::nullopt;
    }
    auto m = stream.waitForMessage(
        [&](const codec::Message& msg) {
          auto* x = std::get_if<xsens::Message>(&msg);
          return x && (x->mid == ackMid || x->mid == xsens::mid::Error);
        },
        timeoutMs);
    if (!m) {
      report.push_back(std::string(step) + ": no answer within " + std::to_string(timeoutMs) +
                       " ms" +
                       (stream.stats().state == StreamState::Vanished
                            ? " (device vanished: " + stream.stats().disconnectReason + ")"
                            : ""));
      return std::nullopt;
    }
    auto x = std::get<xsens::Message>(*m);
    if (x.mid == xsens::mid::Error) {
      char text[64];
      std::snprintf(text, sizeof text, "device Error %u: ", x.errorCode.value_or(0));
      report.push_back(std::string(step) + ": " + text +
                       xsens::errorMeaning(x.errorCode.value_or(0)));
      return std::nullopt;
    }
    return x;
  };
  (void)stream.takeMessages();
  if (!exchange(xsens::encodeGoToConfig(), xsens::mid::GoToConfigAck, "GoToConfig")) return result;
  if (auto id = exchange(xsens::encodeReqDID(), xsens::mid::DeviceID, "ReqDID"))
    result.deviceId = id->deviceId.value_or(0);
  else
    return leaveConfig(exchange, result);
  readIdentity(exchange, result);
  auto ack = exchange(xsens::encodeSetOutputConfiguration(outputs), xsens::mid::OutputConfiguration,
                      "SetOutputConfiguration");
  if (!ack) return leaveConfig(exchange, result);
  result.applied = ack->outputConfig;
  auto check = xsens::compareOutputConfiguration(outputs, ack->outputConfig);
  for (const auto& p : check.problems) result.problems.push_back("SetOutputConfiguration: " + p);
  if (!exchange(xsens::encodeGoToMeasurement(), xsens::mid::GoToMeasurementAck, "GoToMeasurement"))
    return result;
  result.ok = check.ok;
  return result;
}

}  // namespace magcal::device
