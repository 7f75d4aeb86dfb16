#pragma once
// Fault injection on what a simulated device sends: flipped bits, dropped and duplicated bytes,
// bursts of garbage, stalls, a disconnect after some time, and a power loss in the middle of a
// calibration commit. Parsed from `--faults flip=1e-4,drop=1e-4,dup=1e-4,garbage=0.5,stall=0.1,
// disconnect=30,powerloss-commit,refuse=0x12+0x1E` (rates per byte, events per second, times in
// seconds; refuse lists Xsens MIDs the reference answers with Error 4, joined by '+').
#include <cstdint>
#include <random>
#include <string>
#include <vector>

namespace magcal::sim {

struct FaultConfig {
  double flipPerByte = 0;       ///< probability a byte gets one bit flipped
  double dropPerByte = 0;       ///< probability a byte is lost
  double duplicatePerByte = 0;  ///< probability a byte is sent twice
  double garbagePerSecond = 0;  ///< bursts of 1..64 random bytes
  double stallPerSecond = 0;    ///< the device stops sending for stallSeconds
  double stallSeconds = 0.5;
  double disconnectAfter = 0;  ///< s after start the port goes away (0 = never)
  bool powerLossAtCommit = false;
  std::vector<std::uint8_t> refusedXsensMids;  ///< requests the reference does not implement
  [[nodiscard]] bool any() const;  ///< any fault on the bytes sent (refusals are behaviour)
};

/// Throws magcal::InputError naming the bad item.
[[nodiscard]] FaultConfig parseFaults(const std::string& spec);

class FaultInjector {
 public:
  FaultInjector(FaultConfig config, unsigned seed) : config_(config), rng_(seed) {}
  /// Damages `bytes` in place for a send `dt` seconds after the previous one.
  void apply(std::vector<std::uint8_t>& bytes, double dt);
  /// True when a stall should start now (the caller pauses for stallSeconds).
  bool stallNow(double dt);
  [[nodiscard]] const FaultConfig& config() const { return config_; }
  [[nodiscard]] std::uint64_t damagedBytes() const { return damaged_; }

 private:
  bool chance(double p) { return p > 0 && uniform_(rng_) < p; }
  FaultConfig config_;
  std::mt19937 rng_;
  std::uniform_real_distribution<double> uniform_{0.0, 1.0};
  std::uint64_t damaged_ = 0;
};

}  // namespace magcal::sim
