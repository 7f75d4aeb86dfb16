#pragma once
// The in-process simulated AHRS and reference IMU ("Simulated devices" in the device panels):
// one device/simulator rig on in-memory links, whose AHRS keeps its calibration in a flash file.
// Both device links of a session share one rig, as both units sit on one motion track.
#include <memory>
#include <string>

#include "device/simulator/motion.h"
#include "device/transport/transport.h"

namespace magcal::sim {
class Simulator;
}

namespace magcal::ui {

struct SimulatedRigConfig {
  std::string ahrsProtocol = "mahrs";  ///< "mahrs" or "motioncal"
  sim::Scenario scenario = sim::Scenario::Tumble;
  double rateHz = 100.0;
  double referenceRateHz = 0.0;  ///< the reference IMU's output rate; 0: the same as rateHz
  unsigned seed = 1;
  std::string flashPath;  ///< the AHRS's non-volatile memory (empty: in memory only)
};

class SimulatedRig {
 public:
  explicit SimulatedRig(const SimulatedRigConfig& config);  ///< starts streaming
  ~SimulatedRig();
  [[nodiscard]] const SimulatedRigConfig& config() const { return config_; }
  /// The host end of a device's link; each can be taken once (nullptr afterwards).
  std::unique_ptr<device::Transport> takeAhrs();
  std::unique_ptr<device::Transport> takeReference();
  [[nodiscard]] sim::Simulator& simulator() { return *simulator_; }

 private:
  SimulatedRigConfig config_;
  std::unique_ptr<sim::Simulator> simulator_;
};

}  // namespace magcal::ui
