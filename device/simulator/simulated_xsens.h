#pragma once
// The simulated reference IMU, an Xsens MTi-G-700: MTData2 in measurement state (packet counter,
// SampleTimeFine, quaternion, acceleration, rate of turn, field, status word by default) and the
// configuration exchange: GoToConfig, SetOutputConfiguration (acked with what was applied),
// GoToMeasurement, ReqDID, ReqProductCode; anything else in the wrong state gets an Error message.
#include <memory>

#include "device/codecs/xsens.h"
#include "device/simulator/motion.h"
#include "device/simulator/physics.h"
#include "device/simulator/simulated_device.h"

namespace magcal::sim {

struct XsensConfig {
  double rateHz = 100.0;
  Scenario scenario = Scenario::Tumble;
  unsigned seed = 1;  ///< the same seed as the AHRS: both are mounted on one rig
  ClockModel clock;
  std::uint32_t deviceId = 0x03700123;
};

class SimulatedXsens : public SimulatedDevice {
 public:
  explicit SimulatedXsens(const XsensConfig& config);
  [[nodiscard]] std::string protocol() const override { return "xsens"; }
  [[nodiscard]] double rateHz() const override { return config_.rateHz; }
  std::vector<std::uint8_t> tick(double t) override;
  std::vector<std::uint8_t> receive(const std::uint8_t* data, std::size_t size, double t) override;
  [[nodiscard]] bool measuring() const { return measuring_; }
  [[nodiscard]] const std::vector<codec::xsens::OutputConfig>& outputConfiguration() const {
    return output_;
  }

 private:
  std::vector<std::uint8_t> handle(const codec::xsens::Message& m);
  XsensConfig config_;
  Motion motion_;
  Physics physics_;
  std::unique_ptr<codec::Decoder> decoder_;
  std::vector<std::uint8_t> pending_;
  std::vector<codec::xsens::OutputConfig> output_;
  bool measuring_ = true;
  std::uint16_t counter_ = 0;
};

}  // namespace magcal::sim
