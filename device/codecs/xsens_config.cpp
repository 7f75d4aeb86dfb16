#include "device/codecs/xsens_config.h"

namespace magcal::codec::xsens {

const char* ConfigExchange::stepName(Step s) {
  switch (s) {
    case Step::GoToConfig:
      return "GoToConfig";
    case Step::ReqDID:
      return "ReqDID";
    case Step::SetOutput:
      return "SetOutputConfiguration";
    case Step::GoToMeasurement:
      return "GoToMeasurement";
    case Step::Done:
      return "done";
    case Step::Failed:
      return "failed";
  }
  return "?";
}

std::vector<std::uint8_t> ConfigExchange::request() const {
  switch (step_) {
    case Step::GoToConfig:
      return encodeGoToConfig();
    case Step::ReqDID:
      return encodeReqDID();
    case Step::SetOutput:
      return encodeSetOutputConfiguration(wanted_);
    case Step::GoToMeasurement:
      return encodeGoToMeasurement();
    default:
      return {};
  }
}

std::vector<std::uint8_t> ConfigExchange::start() {
  step_ = Step::GoToConfig;
  retriesLeft_ = retries_;
  error_.clear();
  return request();
}

std::vector<std::uint8_t> ConfigExchange::advance(Step next) {
  step_ = next;
  retriesLeft_ = retries_;
  return request();
}

std::vector<std::uint8_t> ConfigExchange::fail(const std::string& why) {
  error_ = std::string(stepName(step_)) + ": " + why;
  step_ = Step::Failed;
  return {};
}

std::vector<std::uint8_t> ConfigExchange::onMessage(const Message& m) {
  if (done() || failed()) return {};
  if (m.mid == mid::Error) {
    const int code = m.errorCode.value_or(-1);
    return fail("device error " + std::to_string(code) + " (" + m.errorText + ")");
  }
  if (m.mid == mid::WakeUp) {
    // The device restarted: keep it in config mode and begin again.
    auto bytes = encodeWakeUpAck();
    const auto again = advance(Step::GoToConfig);
    bytes.insert(bytes.end(), again.begin(), again.end());
    return bytes;
  }
  switch (step_) {
    case Step::GoToConfig:
      if (m.mid == mid::GoToConfigAck) return advance(Step::ReqDID);
      break;
    case Step::ReqDID:
      if (m.mid == mid::DeviceID) {
        if (!m.deviceId)
          return fail("DeviceID answer has " + std::to_string(m.payload.size()) +
                      " bytes, expected 4");
        deviceId_ = m.deviceId;
        return advance(Step::SetOutput);
      }
      break;
    case Step::SetOutput:
      if (m.mid == mid::OutputConfiguration) {
        applied_ = m.outputConfig;
        const ConfigCheck check = compareOutputConfiguration(wanted_, applied_);
        if (!check.ok) {
          std::string why = "device applied a different configuration:";
          for (const auto& p : check.problems) why += " " + p + ";";
          why.pop_back();
          return fail(why);
        }
        return advance(Step::GoToMeasurement);
      }
      break;
    case Step::GoToMeasurement:
      if (m.mid == mid::GoToMeasurementAck) {
        step_ = Step::Done;
        return {};
      }
      break;
    default:
      break;
  }
  return {};  // MTData2 still in flight, or an unrelated message
}

std::vector<std::uint8_t> ConfigExchange::onTimeout() {
  if (done() || failed()) return {};
  if (retriesLeft_-- <= 0)
    return fail("no answer after " + std::to_string(retries_ + 1) + " tries");
  return request();
}

}  // namespace magcal::codec::xsens
