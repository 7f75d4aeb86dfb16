#pragma once
// One open device as the GUI sees it: a device::StreamReader thread fills a queue; take() empties
// it without waiting. Writing a calibration goes through device/writeback on the same stream and
// is meant to run on a worker thread (it waits for the device's answers).
#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/calibration/calibration.h"
#include "core/common/sample.h"
#include "device/writeback/write_result.h"
#include "ui/device_panel.h"

namespace magcal::device {
class Recorder;
class StreamReader;
class Transport;
}  // namespace magcal::device

namespace magcal::ui {

class RecordingTap;
class SimulatedRig;

class DeviceLink {
 public:
  /// Takes over a started reader; `rig` keeps a simulated device alive while the link is open.
  DeviceLink(DeviceChoice choice, std::unique_ptr<device::StreamReader> reader,
             std::shared_ptr<SimulatedRig> rig, RecordingTap* tap = nullptr);
  ~DeviceLink();
  /// Everything decoded since the last call; never blocks.
  std::vector<Sample> take();
  /// Counters and state, from the reader's statistics.
  LinkStatus status();
  /// Writes (stage, read back, compare, commit) after validation; says exactly what failed.
  /// `neuralModel` (mahrs only) travels in the image as the device's heading-model blob.
  device::WriteResult writeCalibration(const Calibration& calibration, bool validationPassed,
                                       const std::vector<std::uint8_t>& neuralModel = {});
  /// What the device holds now (read back), if its protocol can tell; `why` says why not.
  /// `holdsNone` (optional) is set when the device answered that it holds no calibration.
  std::optional<Calibration> readCalibration(std::string& why, bool* holdsNone = nullptr);
  [[nodiscard]] const DeviceChoice& choice() const { return choice_; }
  [[nodiscard]] std::string identity() const;
  [[nodiscard]] bool simulated() const { return rig_ != nullptr; }
  /// Raw bytes from now on also go to `recorder` as its port `port` (nullptr: stop recording).
  void setRecorder(std::shared_ptr<device::Recorder> recorder, std::uint8_t port);

 private:
  DeviceChoice choice_;
  std::unique_ptr<device::StreamReader> reader_;
  std::shared_ptr<SimulatedRig> rig_;
  RecordingTap* tap_;  ///< owned by the reader's transport chain
  std::uint64_t lastChecksumErrors_ = 0;
  double lastErrorCheck_ = 0;
  bool recentErrors_ = false;
};

/// Opens a real port (tty path or tcp://host:port) with the choice's decoder; throws
/// std::runtime_error naming the port and the reason.
std::unique_ptr<DeviceLink> openPortLink(const DeviceChoice& choice);
/// A link on one end of a simulated rig (`transport` taken from it).
std::unique_ptr<DeviceLink> openSimulatedLink(const DeviceChoice& choice,
                                              std::unique_ptr<device::Transport> transport,
                                              std::shared_ptr<SimulatedRig> rig);
/// Plays port `port` of a raw recording at `speed` (1 real time, k faster, 0 as fast as read);
/// throws magcal::InputError naming the file when it is not a recording.
/// Ports opened with one `start` keep their relative timing.
std::unique_ptr<DeviceLink> openReplayLink(const DeviceChoice& choice, const std::string& path,
                                           std::size_t port, double speed,
                                           std::chrono::steady_clock::time_point start);

}  // namespace magcal::ui
