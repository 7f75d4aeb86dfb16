#pragma once
// A simulated device as a pure state machine driven by time: tick() gives the bytes it sends at a
// sample instant, receive() consumes host bytes and gives the answer. Runners (device_runner.h)
// connect it to a pty, a TCP client or an in-memory pipe; tests may drive it directly.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "core/common/sample.h"

namespace magcal::sim {

/// Device clock relative to the simulation clock: t_device = offset + (1 + drift) * t.
struct ClockModel {
  double offsetSeconds = 0.0;
  double driftPpm = 0.0;
  [[nodiscard]] double deviceTime(double t) const {
    return offsetSeconds + (1 + driftPpm * 1e-6) * t;
  }
};

class SimulatedDevice {
 public:
  /// Receives every sample exactly as it went on the wire (before fault injection).
  using TruthSink = std::function<void(const Sample&)>;

  virtual ~SimulatedDevice() = default;
  [[nodiscard]] virtual std::string protocol() const = 0;
  [[nodiscard]] virtual double rateHz() const = 0;
  /// Bytes sent at simulation time t (s since start); empty while the device is not streaming.
  virtual std::vector<std::uint8_t> tick(double t) = 0;
  /// Host bytes arrived at time t; returns what the device answers (possibly nothing).
  virtual std::vector<std::uint8_t> receive(const std::uint8_t* data, std::size_t size,
                                            double t) = 0;
  /// True after a simulated power loss: the runner drops the line and stops.
  [[nodiscard]] bool poweredOff() const { return poweredOff_; }
  void setTruthSink(TruthSink sink) { truth_ = std::move(sink); }

 protected:
  void emitTruth(const Sample& s) {
    if (truth_) truth_(s);
  }
  bool poweredOff_ = false;

 private:
  TruthSink truth_;
};

}  // namespace magcal::sim
