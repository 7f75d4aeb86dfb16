#pragma once
// The simulated device's non-volatile memory, kept in a file so written calibrations survive
// restarts. Two slots: staging (being written) and active (in use). Every change is written to a
// temporary file and renamed, so the file always holds a whole state; a commit flips the active
// slot in one rename. A power loss before that rename leaves the previous calibration active.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace magcal::sim {

struct FlashSlot {
  std::uint32_t generation = 0;  ///< 0 = factory default (no image)
  std::vector<std::uint8_t> image;
};

struct FlashState {
  FlashSlot active;
  FlashSlot staging;
  std::vector<std::uint8_t> motionCalPacket;  ///< 68-byte EEPROM image of a MotionCal board
};

class FlashStore {
 public:
  /// An empty path keeps the state in memory only. An existing file is loaded; a corrupt one
  /// throws magcal::InputError naming it (a real device would refuse to boot silently otherwise).
  explicit FlashStore(std::string path);
  [[nodiscard]] const FlashState& state() const { return state_; }
  [[nodiscard]] const std::string& path() const { return path_; }

  void writeStaging(FlashSlot staging);
  /// Makes staging active (generation + 1). With powerLoss, the new state is half-written to the
  /// temporary file and never renamed: exactly what a power cut in the middle of the flip leaves.
  void commit(bool powerLoss = false);
  void writeMotionCal(const std::vector<std::uint8_t>& packet);

 private:
  void save(const FlashState& state, bool tornWrite = false);
  std::string path_;
  FlashState state_;
};

}  // namespace magcal::sim
