#pragma once
// The GUI's side of the device layer: one link per role (AHRS, reference), each a device reader
// thread with a sample queue. A 30 Hz timer on the GUI thread takes what is new and emits it, so
// the GUI never blocks on a port. A link that dies keeps what it delivered and reports Lost.
// "Simulated devices" share one in-process rig (simulated_rig.h) whose AHRS has a flash file.
#include <QElapsedTimer>
#include <QObject>
#include <QString>
#include <QTimer>
#include <array>
#include <memory>
#include <optional>
#include <vector>

#include "core/common/sample.h"
#include "device/simulator/motion.h"
#include "ui/device_panel.h"

namespace magcal::device {
class Recorder;
}

namespace magcal::ui {

class DeviceLink;
class SimulatedRig;

class DeviceSession : public QObject {
  Q_OBJECT
 public:
  explicit DeviceSession(QObject* parent = nullptr);
  ~DeviceSession() override;

  /// Opens the port or the simulated device; on failure the status says why (detail).
  void connectDevice(DeviceRole role, const DeviceChoice& choice);
  void disconnectDevice(DeviceRole role);
  [[nodiscard]] LinkStatus status(DeviceRole role) const;
  [[nodiscard]] bool isStreaming(DeviceRole role) const;
  [[nodiscard]] DeviceLink* link(DeviceRole role) const;
  /// Emits what the links have decoded so far now, instead of at the next 30 Hz tick.
  void flush() { poll(); }
  /// What connectDevice() was last given for the role (also after a disconnect or loss), so
  /// "Reconnect" reopens the same device.
  [[nodiscard]] std::optional<DeviceChoice> lastChoice(DeviceRole role) const;

  /// Records the raw bytes of both links (port 0 AHRS, port 1 reference) into a new file with
  /// device::Recorder (crash-safe); links connected later are recorded too. Throws
  /// device::TransportError naming the path (e.g. the file exists).
  void startRecording(const QString& path);
  void stopRecording();
  [[nodiscard]] bool recording() const { return recorder_ != nullptr; }
  [[nodiscard]] QString recordingPath() const { return recordingPath_; }
  /// Set once a recording write failed (full disk, I/O error): the message names the file and
  /// the reason; the file keeps every complete record before it. Empty while all is well.
  [[nodiscard]] QString recordingFailure() const;
  /// Closes the live links and plays a recording into them instead (speed 1 real time, k faster,
  /// 0 as fast as possible); throws magcal::InputError naming the file when it is not one.
  void startReplay(const QString& path, double speed);
  [[nodiscard]] bool replaying() const { return !replayPath_.isEmpty(); }
  /// True once every replayed port reached its end (or a recorded disconnect).
  [[nodiscard]] bool replayFinished() const;
  [[nodiscard]] QString replayPath() const { return replayPath_; }

  /// Motion of the simulated rig (tumble for collection, walk/turntable for heading data); the
  /// simulated links are reopened on a new rig with the same flash file.
  void setSimulatedScenario(sim::Scenario scenario);
  [[nodiscard]] sim::Scenario simulatedScenario() const { return scenario_; }
  void setSimulatorFlashPath(const QString& path) { flashPath_ = path; }
  /// Output rate of the simulated reference IMU for rigs opened from now on (0: the AHRS's rate,
  /// 100 Hz); an MTi streams up to 1 kHz, which the live soak test uses.
  void setSimulatedReferenceRate(double hz) { referenceRateHz_ = hz; }
  [[nodiscard]] QString simulatorFlashPath() const { return flashPath_; }

 signals:
  void samplesArrived(magcal::ui::DeviceRole role, const std::vector<magcal::Sample>& samples);
  void statusChanged(magcal::ui::DeviceRole role, const magcal::ui::LinkStatus& status);

 private:
  void poll();
  std::shared_ptr<SimulatedRig> rigFor(DeviceRole role, const DeviceChoice& choice);
  std::array<std::unique_ptr<DeviceLink>, 2> links_;
  void attachRecorder(DeviceRole role);
  std::array<LinkStatus, 2> status_;
  std::array<std::optional<DeviceChoice>, 2> lastChoice_;
  std::shared_ptr<device::Recorder> recorder_;
  QString recordingPath_, replayPath_;
  std::shared_ptr<SimulatedRig> rig_;
  double referenceRateHz_ = 0.0;
  std::array<bool, 2> rigEndTaken_{false, false};
  sim::Scenario scenario_ = sim::Scenario::Tumble;
  QString flashPath_;
  QTimer timer_;
  std::array<QElapsedTimer, 2> countReported_;  // since statusChanged last carried a new count
};

}  // namespace magcal::ui

Q_DECLARE_METATYPE(magcal::ui::DeviceRole)
Q_DECLARE_METATYPE(magcal::ui::LinkStatus)
Q_DECLARE_METATYPE(std::vector<magcal::Sample>)
