#include "device/simulator/simulator.h"

#include <nlohmann/json.hpp>

#include "device/codecs/crc.h"
#include "device/transport/tcp_transport.h"

namespace magcal::sim {

SimulatorConfig defaultRig(const std::string& ahrsProtocol, bool withReference, Scenario scenario,
                           double rateHz, unsigned seed) {
  SimulatorConfig c;
  if (!ahrsProtocol.empty() && ahrsProtocol != "none") {
    AhrsConfig a;
    a.protocol = parseAhrsProtocol(ahrsProtocol);
    a.rateHz = rateHz;
    a.scenario = scenario;
    a.seed = seed;
    c.ahrs = a;
  }
  if (withReference) {
    XsensConfig x;
    x.rateHz = rateHz;
    x.scenario = scenario;
    x.seed = seed;
    x.clock = ClockModel{12.5, 40.0};  // a separate crystal: offset and drift to be aligned
    c.reference = x;
  }
  return c;
}

std::unique_ptr<Wire> Simulator::makeWire(int port, const std::string& name,
                                          std::unique_ptr<device::Transport>& hostEnd) {
  switch (config_.link) {
    case Link::Pty:
      return makePtyWire();
    case Link::Tcp:
      return makeTcpWire(port);
    case Link::Memory: {
      auto pipe = device::makeMemoryPipe(name);
      hostEnd = std::move(pipe.host);
      return makeMemoryWire(std::move(pipe.device), name);
    }
  }
  return nullptr;
}

Simulator::Simulator(SimulatorConfig config) : config_(std::move(config)) {
  auto eventFor = [this](const std::string& device) {
    return [this, device](const std::string& text) {
      if (config_.onEvent) config_.onEvent(device, text);
    };
  };
  if (config_.ahrs) {
    AhrsConfig a = *config_.ahrs;
    a.powerLossAtCommit = a.powerLossAtCommit || config_.faults.powerLossAtCommit;
    auto device = std::make_unique<SimulatedAhrs>(a);
    activeGeneration_ = device->flash().state().active.generation;
    device->setTruthSink(config_.ahrsTruth);
    ahrs_ = std::make_unique<DeviceRunner>(std::move(device),
                                           makeWire(config_.tcpPort, "sim-ahrs", ahrsHost_),
                                           config_.faults, a.seed, eventFor("ahrs"));
  }
  if (config_.reference) {
    XsensConfig x = *config_.reference;
    x.refusedMids.insert(x.refusedMids.end(), config_.faults.refusedXsensMids.begin(),
                         config_.faults.refusedXsensMids.end());
    auto device = std::make_unique<SimulatedXsens>(x);
    device->setTruthSink(config_.referenceTruth);
    int port = config_.tcpPort ? config_.tcpPort + 1 : 0;
    reference_ = std::make_unique<DeviceRunner>(
        std::move(device), makeWire(port, "sim-reference", referenceHost_), config_.faults,
        config_.reference->seed + 1, eventFor("reference"));
  }
}

Simulator::~Simulator() { stop(); }

void Simulator::start() {
  if (ahrs_) ahrs_->start();
  if (reference_) reference_->start();
}

void Simulator::stop() {
  if (ahrs_) ahrs_->stop();
  if (reference_) reference_->stop();
}

bool Simulator::running() const {
  return (ahrs_ && ahrs_->running()) || (reference_ && reference_->running());
}

std::string Simulator::ahrsAddress() const { return ahrs_ ? ahrs_->address() : ""; }
std::string Simulator::referenceAddress() const { return reference_ ? reference_->address() : ""; }

SimulatedAhrs* Simulator::ahrsDevice() {
  return ahrs_ ? static_cast<SimulatedAhrs*>(&ahrs_->device()) : nullptr;
}

std::string Simulator::describeJson() const {
  nlohmann::json j;
  if (ahrs_) {
    j["ahrs"] = ahrs_->address();
    j["ahrs_protocol"] = ahrs_->device().protocol();
    j["active_generation"] = activeGeneration_;
    // What the flash held at boot, so a restart after a write (or a power loss) is checkable.
    const FlashState& flash = static_cast<SimulatedAhrs&>(ahrs_->device()).flash().state();
    if (!flash.active.image.empty()) {
      try {
        auto image =
            codec::mahrs::decodeImage(flash.active.image.data(), flash.active.image.size());
        j["active_calibration"] = {
            {"hard_iron", {image.hardIron.x(), image.hardIron.y(), image.hardIron.z()}},
            {"field_ut", image.fieldStrengthUt},
            {"crc32", codec::crc32(flash.active.image.data(), flash.active.image.size())}};
      } catch (const std::exception& e) {
        j["active_calibration"] = {{"error", e.what()}};
      }
    }
    if (flash.motionCalPacket.size() == codec::motioncal::kPacketSize) {
      auto cal = codec::motioncal::decodeCalPacket(flash.motionCalPacket.data(),
                                                   flash.motionCalPacket.size());
      j["motioncal_calibration"] = {
          {"hard_iron", {cal.hardIron.x(), cal.hardIron.y(), cal.hardIron.z()}},
          {"field_ut", cal.fieldUt}};
    }
  }
  if (reference_) {
    j["reference"] = reference_->address();
    j["reference_protocol"] = "xsens";
  }
  return j.dump();
}

}  // namespace magcal::sim
