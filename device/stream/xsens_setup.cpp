#include "device/stream/xsens_setup.h"

#include <cstdio>

#include "device/codecs/xsens.h"

namespace magcal::device {
namespace xsens = codec::xsens;

std::vector<xsens::OutputConfig> referenceOutputs(std::uint16_t rateHz) {
  using namespace xsens::xdi;
  return {{PacketCounter, 0xFFFF}, {SampleTimeFine, 0xFFFF}, {Quaternion, rateHz},
          {Acceleration, rateHz},  {RateOfTurn, rateHz},     {MagneticField, rateHz},
          {StatusWord, 0xFFFF}};
}

XsensSetupResult configureXsens(StreamReader& stream,
                                const std::vector<xsens::OutputConfig>& outputs, int timeoutMs) {
  XsensSetupResult result;
  // Sends a request and waits for its ack MID, or for an Error message.
  auto exchange = [&](const std::vector<std::uint8_t>& frame, std::uint8_t ackMid,
                      const char* step) -> std::optional<xsens::Message> {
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
      result.problems.push_back(std::string(step) + ": no answer within " +
                                std::to_string(timeoutMs) + " ms" +
                                (stream.stats().state == StreamState::Vanished
                                     ? " (device vanished: " + stream.stats().disconnectReason + ")"
                                     : ""));
      return std::nullopt;
    }
    auto x = std::get<xsens::Message>(*m);
    if (x.mid == xsens::mid::Error) {
      char text[64];
      std::snprintf(text, sizeof text, "device Error %u: ", x.errorCode.value_or(0));
      result.problems.push_back(std::string(step) + ": " + text +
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
    return result;
  auto ack = exchange(xsens::encodeSetOutputConfiguration(outputs), xsens::mid::OutputConfiguration,
                      "SetOutputConfiguration");
  if (!ack) return result;
  result.applied = ack->outputConfig;
  auto check = xsens::compareOutputConfiguration(outputs, ack->outputConfig);
  for (const auto& p : check.problems) result.problems.push_back("SetOutputConfiguration: " + p);
  if (!exchange(xsens::encodeGoToMeasurement(), xsens::mid::GoToMeasurementAck, "GoToMeasurement"))
    return result;
  result.ok = check.ok;
  return result;
}

}  // namespace magcal::device
