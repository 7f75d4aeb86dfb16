#pragma once
// The whole simulated rig: the micro-AHRS and the Xsens reference on one motion track, each on its
// own link (pseudo-terminals, TCP ports or in-memory pipes), each in its own thread. magcal-sim
// wraps it for the command line; the GUI demo and tests use it in-process.
#include <memory>
#include <optional>
#include <string>

#include "device/simulator/device_runner.h"
#include "device/simulator/simulated_ahrs.h"
#include "device/simulator/simulated_xsens.h"

namespace magcal::sim {

enum class Link { Pty, Tcp, Memory };

struct SimulatorConfig {
  std::optional<AhrsConfig> ahrs;
  std::optional<XsensConfig> reference;
  FaultConfig faults;  ///< applied to what both devices send; power loss hits the AHRS
  Link link = Link::Pty;
  int tcpPort = 0;  ///< AHRS on tcpPort, reference on tcpPort + 1 (0: any free ports)
  SimulatedDevice::TruthSink ahrsTruth, referenceTruth;
  std::function<void(const std::string& device, const std::string& event)> onEvent;
};

/// Defaults for a rig: same scenario and seed for both, the reference 12.5 s ahead and 40 ppm fast.
[[nodiscard]] SimulatorConfig defaultRig(const std::string& ahrsProtocol, bool withReference,
                                         Scenario scenario, double rateHz, unsigned seed);

class Simulator {
 public:
  /// Opens the links (throws TransportError); streaming starts with start().
  explicit Simulator(SimulatorConfig config);
  ~Simulator();
  void start();
  void stop();
  [[nodiscard]] bool running() const;  ///< any device still running

  [[nodiscard]] std::string ahrsAddress() const;       ///< "" without an AHRS
  [[nodiscard]] std::string referenceAddress() const;  ///< "" without a reference
  /// One machine-readable line: {"ahrs":"/dev/pts/5","reference":"/dev/pts/6",...}.
  [[nodiscard]] std::string describeJson() const;
  /// Link::Memory only: the host ends, to hand to device::StreamReader (once each).
  std::unique_ptr<device::Transport> takeAhrsHostEnd() { return std::move(ahrsHost_); }
  std::unique_ptr<device::Transport> takeReferenceHostEnd() { return std::move(referenceHost_); }
  [[nodiscard]] DeviceRunner* ahrsRunner() { return ahrs_.get(); }
  [[nodiscard]] DeviceRunner* referenceRunner() { return reference_.get(); }
  [[nodiscard]] SimulatedAhrs* ahrsDevice();

 private:
  std::unique_ptr<Wire> makeWire(int port, const std::string& name,
                                 std::unique_ptr<device::Transport>& hostEnd);
  SimulatorConfig config_;
  std::unique_ptr<DeviceRunner> ahrs_, reference_;
  std::unique_ptr<device::Transport> ahrsHost_, referenceHost_;
  std::uint32_t activeGeneration_ = 0;
};

}  // namespace magcal::sim
