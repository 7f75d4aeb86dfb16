#include "ui/simulated_rig.h"

#include "device/simulator/simulator.h"

namespace magcal::ui {

SimulatedRig::SimulatedRig(const SimulatedRigConfig& config) : config_(config) {
  sim::SimulatorConfig c =
      sim::defaultRig(config.ahrsProtocol, true, config.scenario, config.rateHz, config.seed);
  c.link = sim::Link::Memory;
  if (config.referenceRateHz > 0 && c.reference) c.reference->rateHz = config.referenceRateHz;
  c.ahrs->flashPath = config.flashPath;
  simulator_ = std::make_unique<sim::Simulator>(std::move(c));
  simulator_->start();
}

SimulatedRig::~SimulatedRig() { simulator_->stop(); }

std::unique_ptr<device::Transport> SimulatedRig::takeAhrs() {
  return simulator_->takeAhrsHostEnd();
}

std::unique_ptr<device::Transport> SimulatedRig::takeReference() {
  return simulator_->takeReferenceHostEnd();
}

}  // namespace magcal::ui
