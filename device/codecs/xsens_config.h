#pragma once
// The Xsens configuration exchange as a pure state machine (no I/O, no clock): GoToConfig, ReqDID,
// SetOutputConfiguration with the ack compared against the request, GoToMeasurement. The caller
// sends what it returns, feeds it every decoded Message, and calls onTimeout() when an answer is
// late.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "device/codecs/xsens.h"

namespace magcal::codec::xsens {

class ConfigExchange {
 public:
  enum class Step { GoToConfig, ReqDID, SetOutput, GoToMeasurement, Done, Failed };

  explicit ConfigExchange(std::vector<OutputConfig> wanted, int retries = 3)
      : wanted_(std::move(wanted)), retriesLeft_(retries), retries_(retries) {}

  /// Bytes to send first (GoToConfig).
  [[nodiscard]] std::vector<std::uint8_t> start();
  /// Handles one message from the device; returns the bytes to send next (often empty).
  [[nodiscard]] std::vector<std::uint8_t> onMessage(const Message& message);
  /// The awaited answer did not come: resend, or fail when the retries are used up.
  [[nodiscard]] std::vector<std::uint8_t> onTimeout();

  [[nodiscard]] Step step() const { return step_; }
  [[nodiscard]] bool done() const { return step_ == Step::Done; }
  [[nodiscard]] bool failed() const { return step_ == Step::Failed; }
  /// Why it failed, naming the step ("SetOutputConfiguration: device error 33 (invalid
  /// parameter)").
  [[nodiscard]] const std::string& error() const { return error_; }
  [[nodiscard]] std::optional<std::uint32_t> deviceId() const { return deviceId_; }
  /// What the device applied, once the SetOutputConfiguration ack arrived.
  [[nodiscard]] const std::vector<OutputConfig>& applied() const { return applied_; }

 private:
  std::vector<std::uint8_t> request() const;
  std::vector<std::uint8_t> advance(Step next);
  std::vector<std::uint8_t> fail(const std::string& why);
  static const char* stepName(Step s);

  std::vector<OutputConfig> wanted_;
  std::vector<OutputConfig> applied_;
  std::optional<std::uint32_t> deviceId_;
  Step step_ = Step::GoToConfig;
  std::string error_;
  int retriesLeft_;
  int retries_;
};

}  // namespace magcal::codec::xsens
