#pragma once
// The field engineers' dashboard (and the main window's centre): both streams with the current
// calibration applied, the 3-D cloud, heading and heading error live, running statistics over a
// window, error binned by heading, |B| and dip against the world magnetic model.
#include <QWidget>
#include <array>
#include <optional>
#include <vector>

#include "core/calibration/calibration.h"
#include "core/common/sample.h"
#include "core/evaluation/live_heading.h"
#include "ui/device_panel.h"
#include "ui/expected_field.h"
#include "ui/heading_pairing.h"
#include "ui/live_statistics.h"

class QComboBox;
class QLabel;
class QPushButton;
class QTableWidget;
class QTabWidget;
class QDoubleSpinBox;

namespace magcal::ui {

class DeviceSession;
class PointCloudView;
class TimeChart;

class LiveDashboard : public QWidget {
  Q_OBJECT
 public:
  explicit LiveDashboard(QWidget* parent = nullptr);

  void setCalibration(const Calibration& calibration, const QString& source);
  [[nodiscard]] const Calibration& calibration() const { return calibration_; }
  /// The trained heading correction (the wizard's network); nullopt shows the magnetic heading.
  /// setCalibration removes it (it was trained on the calibration before).
  void setHeadingCorrection(std::optional<neural::HeadingModel> model);
  void setExpectedField(const ExpectedField& field);
  [[nodiscard]] const ExpectedField& expectedField() const { return expected_; }
  void clear();

  [[nodiscard]] PointCloudView* view() const { return view_; }
  [[nodiscard]] const LiveStatistics& statistics() const { return stats_; }
  [[nodiscard]] std::size_t ahrsSamples() const { return ahrsCount_; }
  [[nodiscard]] std::size_t pairedSamples() const { return pairedCount_; }
  [[nodiscard]] std::size_t referenceSamples() const { return refCount_; }

  /// The session whose links the Record / Replay buttons drive.
  void attachSession(DeviceSession* session);
  /// Record: clears the dashboard and records both streams raw into `path` (a new file).
  /// Throws with the path named when the file cannot be created.
  void startRecording(const QString& path);
  /// Stops recording and shows what the file holds (decoded sample counts per stream).
  void stopRecording();
  /// Replay: clears the dashboard and plays `path` back at `speed` (1 real time, 0 fastest).
  /// Throws magcal::InputError naming the file when it is not a recording.
  void startReplay(const QString& path, double speed);
  /// The record / replay line as shown (file name and sample counts).
  [[nodiscard]] QString recordStatusText() const;

 public slots:
  void addSamples(magcal::ui::DeviceRole role, const std::vector<magcal::Sample>& samples);

 private:
  void refreshStatistics();
  void refreshRecordStatus();
  /// A recording write failed: stop, keep everything shown, say why, offer another file.
  void recordingFailed(const QString& message);
  void recordClicked();
  void replayClicked();
  PointCloudView* view_;
  DeviceSession* session_ = nullptr;
  QPushButton* record_;
  QPushButton* replay_;
  QComboBox* speed_;
  QLabel* recordStatus_;
  QString recordedSummary_;  ///< after Stop: what the file holds
  TimeChart* field_;
  TimeChart* dip_;
  TimeChart* heading_;
  TimeChart* error_;
  TimeChart* errorVsHeading_;
  /// The five charts in tab order: what the frame clock refreshes and Clear empties.
  [[nodiscard]] std::array<TimeChart*, 5> allCharts() const {
    return {field_, dip_, heading_, error_, errorVsHeading_};
  }
  QTabWidget* tabs_;
  QLabel* summary_;
  QLabel* calibrationLabel_;
  QTableWidget* bins_;
  QDoubleSpinBox* window_;
  int fieldSeries_, fieldExpected_, dipSeries_, dipExpected_, headAhrs_, headRef_, errSeries_,
      errVsHead_;
  Calibration calibration_;
  ExpectedField expected_;
  LiveStatistics stats_;
  HeadingPairing pairing_;
  /// The AHRS heading: the same steps as `magcal evaluate` and the wizard (core LiveHeading).
  evaluation::LiveHeading liveHeading_;
  double t0_ = -1.0;
  std::size_t ahrsCount_ = 0, pairedCount_ = 0, refCount_ = 0, decimate_ = 0;
};

}  // namespace magcal::ui
