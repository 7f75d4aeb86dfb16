#pragma once
// Runs one simulated device in its own thread: a sample every 1/rate seconds on an absolute
// schedule (so the rate does not drift with load), host commands answered between samples,
// faults applied to what is sent. Used by magcal-sim, the GUI demo and the soak benchmark alike.
#include <atomic>
#include <functional>
#include <memory>
#include <string>
#include <thread>

#include "device/simulator/faults.h"
#include "device/simulator/simulated_device.h"
#include "device/simulator/wire.h"

namespace magcal::sim {

class DeviceRunner {
 public:
  /// event(text) reports "disconnect" / "power loss" / "host attached" etc. from the thread.
  DeviceRunner(std::unique_ptr<SimulatedDevice> device, std::unique_ptr<Wire> wire,
               FaultConfig faults, unsigned seed,
               std::function<void(const std::string&)> event = {});
  ~DeviceRunner();
  DeviceRunner(const DeviceRunner&) = delete;
  DeviceRunner& operator=(const DeviceRunner&) = delete;

  void start();
  void stop();
  /// False once the device unplugged itself (disconnect fault, power loss) or was stopped.
  [[nodiscard]] bool running() const { return running_; }
  [[nodiscard]] std::string address() const { return address_; }
  [[nodiscard]] SimulatedDevice& device() { return *device_; }
  [[nodiscard]] std::uint64_t samplesSent() const { return sent_; }
  [[nodiscard]] std::uint64_t bytesDropped() const { return dropped_; }
  /// Whole frames dropped because the outbox was full while a host was attached: frames the
  /// simulator lost, as opposed to frames the host lost after they were sent.
  [[nodiscard]] std::uint64_t framesDroppedInOutbox() const { return framesDropped_; }
  /// The runner thread's scheduling, e.g. "SCHED_RR 10" (thread_priority.h); read after stop().
  [[nodiscard]] std::string priority() const { return priority_; }

 private:
  void run();
  void serviceUntil(std::chrono::steady_clock::time_point due, double t);
  void send(std::vector<std::uint8_t>& bytes);
  std::unique_ptr<SimulatedDevice> device_;
  std::unique_ptr<Wire> wire_;
  FaultInjector faults_;
  std::function<void(const std::string&)> event_;
  std::string address_;
  std::thread thread_;
  std::atomic<bool> running_{false}, stop_{false};
  std::atomic<std::uint64_t> sent_{0}, dropped_{0}, framesDropped_{0};
  std::string priority_;  // written once by the thread before it sends anything
  static constexpr std::size_t kOutboxLimit = 1 << 16;  // ~1 s of 1 kHz mahrs frames
  std::vector<std::uint8_t> outbox_;
};

}  // namespace magcal::sim
