#include "device/simulator/device_runner.h"

#include "device/stream/thread_priority.h"

#include <chrono>

namespace magcal::sim {
using Clock = std::chrono::steady_clock;

DeviceRunner::DeviceRunner(std::unique_ptr<SimulatedDevice> device, std::unique_ptr<Wire> wire,
                           FaultConfig faults, unsigned seed,
                           std::function<void(const std::string&)> event)
    : device_(std::move(device)),
      wire_(std::move(wire)),
      faults_(faults, seed * 31u + 7u),
      event_(std::move(event)),
      address_(wire_->address()) {}

DeviceRunner::~DeviceRunner() { stop(); }

void DeviceRunner::start() {
  if (running_) return;
  running_ = true;
  stop_ = false;
  thread_ = std::thread([this] { run(); });
}

void DeviceRunner::stop() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
  running_ = false;
}

void DeviceRunner::send(std::vector<std::uint8_t>& bytes) {
  // Like a UART FIFO: bytes wait in the outbox until the link takes them, so a host that is late
  // never sees half a frame; only whole frames are dropped once the outbox is full.
  device::FdTransport* c = wire_->connection();
  if (!c) {
    dropped_ += bytes.size() + outbox_.size();  // nobody attached: a UART sends into the void
    outbox_.clear();
    return;
  }
  if (outbox_.size() + bytes.size() <= kOutboxLimit) {
    outbox_.insert(outbox_.end(), bytes.begin(), bytes.end());
  } else {
    dropped_ += bytes.size();
    ++framesDropped_;  // the host did not read for longer than the outbox holds
  }
  try {
    while (!outbox_.empty()) {
      std::size_t n = c->writeSome(outbox_.data(), outbox_.size());
      if (n == 0) break;
      outbox_.erase(outbox_.begin(), outbox_.begin() + static_cast<long>(n));
    }
  } catch (const device::TransportError&) {
    wire_->dropConnection();
    dropped_ += outbox_.size();
    outbox_.clear();
  }
}

void DeviceRunner::serviceUntil(Clock::time_point due, double t) {
  std::uint8_t buffer[4096];
  while (!stop_) {
    auto now = Clock::now();
    if (now >= due) return;
    auto left = std::chrono::duration_cast<std::chrono::milliseconds>(due - now);
    device::FdTransport* c = wire_->connection();
    if (left.count() < 1 || !c) {
      // Sub-millisecond rest (or no host): sleep instead of spinning on a shared machine.
      std::this_thread::sleep_until(c ? due : std::min(due, now + std::chrono::milliseconds(20)));
      continue;
    }
    try {
      std::size_t n = c->read(buffer, sizeof buffer, static_cast<int>(left.count()));
      if (n > 0) {
        auto answer = device_->receive(buffer, n, t);
        send(answer);
        if (device_->poweredOff()) return;
      }
    } catch (const device::DisconnectedError&) {
      wire_->dropConnection();
      if (event_) event_("host detached");
    } catch (const device::TransportError&) {
      std::this_thread::sleep_until(due);
    }
  }
}

void DeviceRunner::run() {
  // A simulated device stands in for a microcontroller with a CPU of its own: it must not be the
  // side that starves under a parallel build, or the soak would measure the simulator.
  priority_ = device::raiseThreadPriority();
  const double period = 1.0 / device_->rateHz();
  const auto start = Clock::now();
  const auto& fc = faults_.config();
  double stalledUntil = -1.0;
  for (std::uint64_t k = 0; !stop_; ++k) {
    const double t = static_cast<double>(k) * period;
    serviceUntil(
        start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(t)), t);
    if (stop_) break;
    if (device_->poweredOff()) {
      wire_->unplug();
      if (event_) event_("power loss");
      break;
    }
    if (fc.disconnectAfter > 0 && t >= fc.disconnectAfter) {
      wire_->unplug();
      if (event_) event_("disconnect");
      break;
    }
    auto bytes = device_->tick(t);  // the device keeps sampling; only the link stalls
    if (bytes.empty()) continue;
    if (t < stalledUntil) continue;
    if (faults_.stallNow(period)) {
      stalledUntil = t + fc.stallSeconds;
      continue;
    }
    faults_.apply(bytes, period);
    send(bytes);
    ++sent_;
  }
  running_ = false;
}

}  // namespace magcal::sim
