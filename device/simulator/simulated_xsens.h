#pragma once
// The simulated reference IMU, an Xsens MTi-G-700: MTData2 in measurement state (packet counter,
// SampleTimeFine, quaternion, acceleration, rate of turn, field, status word by default) and the
// configuration exchange: GoToConfig, SetOutputConfiguration (acked with what was applied),
// GoToMeasurement, and every request a host sends while connecting (device ID, product code,
// firmware and hardware version, baud rate, configuration, error mode, option flags, location ID,
// sync settings, string output type, position, alignment; docs/device-layer.md lists them with
// their sources). Informational requests are answered in both states, settings only in config
// state; anything else gets Error 4, as does any MID listed in `refusedMids` (a fault: a device
// that does not implement an optional request).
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
  std::vector<std::uint8_t> refusedMids;  ///< answered with Error 4 whatever the state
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
  std::vector<std::uint8_t> informational(std::uint8_t mid);
  std::vector<std::uint8_t> setting(const codec::xsens::Message& m);
  std::vector<std::uint8_t> configurationPayload();
  codec::xsens::DataPacket packetAt(const ReferenceReading& r, double t,
                                    codec::xsens::Precision& precision);
  /// Settings a host reads and writes back; values of a factory-fresh MTi-G-700.
  struct Settings {
    std::uint8_t baudCode = 0x02;            ///< 115200 (mtdef.py Baudrates)
    std::uint16_t errorMode = 0x0001;        ///< mtdevice.py SetErrorMode: "default 0001"
    std::uint32_t optionFlags = 0;           ///< none set
    std::uint16_t locationId = 0;            ///< mtdef.py: "default is 0"
    std::uint16_t stringOutputType = 0;      ///< no NMEA output
    std::vector<std::uint8_t> syncSettings;  ///< N x 12 bytes; none configured
    std::vector<std::uint8_t> latLonAlt = std::vector<std::uint8_t>(24, 0);  ///< 3 doubles
    std::vector<std::uint8_t> alignment[2];  ///< RotSensor, RotLocal: 16-byte quaternions
  };
  Settings settings_;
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
