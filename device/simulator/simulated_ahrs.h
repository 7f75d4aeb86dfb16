#pragma once
// The simulated micro-AHRS: streams the raw (distorted) field, specific force and rate either as
// mahrs sensor frames or as MotionCal `Raw:` lines, and accepts calibration writes (mahrs
// stage / read back / commit transactions into a FlashStore, or the MotionCal 68-byte packet with
// Cal1:/Cal2: echoes).
#include <memory>

#include "device/codecs/mahrs.h"
#include "device/codecs/motioncal.h"
#include "device/simulator/flash_store.h"
#include "device/simulator/motion.h"
#include "device/simulator/physics.h"
#include "device/simulator/simulated_device.h"

namespace magcal::sim {

enum class AhrsProtocol { Mahrs, MotionCal };
/// "mahrs" or "motioncal"; throws magcal::InputError otherwise.
[[nodiscard]] AhrsProtocol parseAhrsProtocol(const std::string& name);

struct AhrsConfig {
  AhrsProtocol protocol = AhrsProtocol::Mahrs;
  double rateHz = 100.0;
  Scenario scenario = Scenario::Tumble;
  unsigned seed = 1;
  ClockModel clock;
  std::string flashPath;           ///< empty: calibration is kept in memory only
  bool powerLossAtCommit = false;  ///< fault: power cut in the middle of the next commit
};

class SimulatedAhrs : public SimulatedDevice {
 public:
  explicit SimulatedAhrs(const AhrsConfig& config);
  [[nodiscard]] std::string protocol() const override;
  [[nodiscard]] double rateHz() const override { return config_.rateHz; }
  std::vector<std::uint8_t> tick(double t) override;
  std::vector<std::uint8_t> receive(const std::uint8_t* data, std::size_t size, double t) override;

  [[nodiscard]] const FlashStore& flash() const { return flash_; }
  [[nodiscard]] const Physics& physics() const { return physics_; }

 private:
  std::vector<std::uint8_t> mahrsTick(double t, const AhrsReading& r);
  std::vector<std::uint8_t> motionCalTick(double t, const AhrsReading& r);
  std::vector<std::uint8_t> handleMahrs(const codec::mahrs::Message& m);
  std::vector<std::uint8_t> motionCalEchoes() const;

  AhrsConfig config_;
  Motion motion_;
  Physics physics_;
  FlashStore flash_;
  std::unique_ptr<codec::Decoder> decoder_;  ///< decodes what the host sends
  codec::mahrs::Encoder encoder_;
  std::vector<std::uint8_t> pendingAnswers_;
  std::uint32_t counter_ = 0;
  int linesSinceEcho_ = 0;
  // Open mahrs transaction (staging is in RAM until committed, as on a real board's flash page).
  std::uint32_t transaction_ = 0;
  std::uint32_t stagingSize_ = 0, stagingCrc_ = 0, stagingWritten_ = 0;
  std::vector<std::uint8_t> staging_;
};

}  // namespace magcal::sim
