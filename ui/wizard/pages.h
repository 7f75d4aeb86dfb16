#pragma once
// The eight pages of the calibration wizard (one .cpp each).
#include <QFutureWatcher>
#include <QWizardPage>
#include <atomic>
#include <memory>

#include "core/calibration/sample_acceptance.h"
#include "core/evaluation/live_heading.h"
#include "ui/wizard/wizard_state.h"

class QCheckBox;
class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;
class QTableWidget;
class QTextEdit;
class QComboBox;
class QDoubleSpinBox;
class QButtonGroup;

namespace magcal::ui {

class DevicePanel;
class PointCloudView;
class TimeChart;

class ConnectPage : public QWizardPage {
  Q_OBJECT
 public:
  explicit ConnectPage(WizardState& state);
  [[nodiscard]] bool isComplete() const override;
  void initializePage() override;
  /// Whether the devices connected now allow the path (streaming, protocol can read back).
  [[nodiscard]] bool allows(WizardPath path) const;
  void setPath(WizardPath path);  ///< as if the operator clicked its radio button
  [[nodiscard]] static QString pathTitle(WizardPath path);

 signals:
  void pathChanged();  ///< state().path changed (by the operator or following the devices)

 private:
  void refresh();
  [[nodiscard]] bool canReadCalibration() const;
  [[nodiscard]] QString deviceLine(DeviceRole role, const QString& name) const;
  WizardState& s_;
  DevicePanel* ahrs_;
  DevicePanel* reference_;
  QButtonGroup* paths_;
  QLabel* allowedText_;
  QLabel* why_;
  bool userChosePath_ = false;
};

class CollectPage : public QWizardPage {
  Q_OBJECT
 public:
  explicit CollectPage(WizardState& state);
  void initializePage() override;
  void cleanupPage() override;
  [[nodiscard]] bool isComplete() const override;
  [[nodiscard]] bool validatePage() override;
  [[nodiscard]] std::size_t accepted() const { return acceptance_.accepted().size(); }
  void force() { forceRequested(); }
  /// The device line: empty while streaming, "AHRS disconnected at ..., N samples kept" when lost.
  [[nodiscard]] QString deviceStateText() const;

 private:
  void onSamples(const std::vector<Sample>& samples);
  void showDeviceState(const LinkStatus& status);
  void refreshFigures();
  void forceRequested();
  WizardState& s_;
  SampleAcceptance acceptance_;
  std::vector<Eigen::Vector3d> acc_;
  FitOptions::MotionStream stream_;  ///< every sample with gyroscope, accelerometer, device time
  PointCloudView* view_;
  QLabel* figures_;
  QLabel* hint_;
  QLabel* deviceState_;
  QProgressBar* progress_;
  QPushButton* forceButton_;
  QPushButton* reconnect_;
  bool targetReached_ = false;
  bool forced_ = false;
  double gaps_ = 100.0;
  QString lostAt_;  ///< time the AHRS was lost, empty while connected
  std::size_t keptAtLoss_ = 0;
  QMetaObject::Connection samplesConn_, statusConn_;
};

class FitPage : public QWizardPage {
  Q_OBJECT
 public:
  explicit FitPage(WizardState& state);
  void initializePage() override;
  void cleanupPage() override;
  [[nodiscard]] bool isComplete() const override;
  [[nodiscard]] bool running() const { return watcher_.isRunning(); }
  void start();  ///< (re)runs the fit in the worker

 signals:
  void workerFinished();  ///< the worker is done; emitted before the result is drawn

 private:
  void finished();
  WizardState& s_;
  PointCloudView* view_;
  TimeChart* residuals_;
  QTextEdit* report_;
  QTableWidget* models_;
  QLabel* verdict_;
  QProgressBar* busy_;
  QPushButton* cancel_;
  QPushButton* retry_;
  QCheckBox* override_;
  QCheckBox* showCalibrated_;
  std::shared_ptr<std::atomic<bool>> cancelFlag_;
  QFutureWatcher<void> watcher_;
  std::shared_ptr<FitResult> pending_;
  std::shared_ptr<QString> error_;
};

class HeadingDataPage : public QWizardPage {
  Q_OBJECT
 public:
  explicit HeadingDataPage(WizardState& state);
  void initializePage() override;
  void cleanupPage() override;
  [[nodiscard]] bool isComplete() const override;
  void stopRecording();

 private:
  void onSamples(DeviceRole role, const std::vector<Sample>& samples);
  void tick();
  void prepare();
  WizardState& s_;
  QComboBox* motion_;
  QProgressBar* progress_;
  QTableWidget* bins_;
  QLabel* status_;
  QPushButton* startStop_;
  TimeChart* headings_;
  std::array<int, 12> binCounts_{};
  bool recording_ = false;
  double startTime_ = -1, lastTime_ = 0;
  QMetaObject::Connection samplesConn_;
  QTimer* timer_;
  QFutureWatcher<void> watcher_;
  std::shared_ptr<evaluation::HeadingData> pending_;
  evaluation::LiveHeading preview_;  ///< the heading chart while recording
  std::shared_ptr<QString> error_;
};

class TrainPage : public QWizardPage {
  Q_OBJECT
 public:
  explicit TrainPage(WizardState& state);
  void initializePage() override;
  void cleanupPage() override;
  [[nodiscard]] bool isComplete() const override;
  [[nodiscard]] bool running() const { return watcher_.isRunning(); }
  void cancel();
  void start();  ///< (re)trains in the worker

 signals:
  void workerFinished();  ///< the worker is done; emitted before the result is drawn

 private:
  void finished();
  WizardState& s_;
  TimeChart* loss_;
  std::shared_ptr<std::vector<neural::TrainProgress>> lossHistory_;
  QTableWidget* table_;
  QLabel* status_;
  QProgressBar* progress_;
  QPushButton* cancel_;
  QPushButton* retry_;
  std::shared_ptr<std::atomic<bool>> cancelFlag_;
  QFutureWatcher<void> watcher_;
  std::shared_ptr<evaluation::HeadingModels> pending_;
  std::shared_ptr<evaluation::HeadingComparison> pendingComparison_, pendingSelection_;
  std::shared_ptr<QString> error_;
  int trainSeries_ = 0, validationSeries_ = 0;
  std::size_t trainSamples_ = 0, earlyStopSamples_ = 0;  ///< of the fit split (from train blocks)
};

class ValidatePage : public QWizardPage {
  Q_OBJECT
 public:
  explicit ValidatePage(WizardState& state);
  void initializePage() override;
  [[nodiscard]] bool isComplete() const override;
  /// Table 1 by heading bin: a row per 30 deg bin, N and mean / RMS / max per method.
  [[nodiscard]] const QTableWidget* binTable() const { return bins_; }

 private:
  void evaluate();
  void fillBins();
  WizardState& s_;
  QTableWidget* bins_;
  QTableWidget* summary_;
  TimeChart* errorPlot_;
  QDoubleSpinBox* rmsLimit_;
  QDoubleSpinBox* maxLimit_;
  QDoubleSpinBox* margin_;
  QLabel* verdict_;
  QCheckBox* override_;
};

/// Magnetometer only: the fit repeated on 80 % of the samples and judged on the held-out 20 %.
class MagValidatePage : public QWizardPage {
  Q_OBJECT
 public:
  explicit MagValidatePage(WizardState& state);
  void initializePage() override;
  void cleanupPage() override;
  [[nodiscard]] bool isComplete() const override;
  [[nodiscard]] bool running() const { return watcher_.isRunning(); }

 private:
  void finished();
  WizardState& s_;
  QLabel* verdict_;
  QTableWidget* figures_;
  QProgressBar* busy_;
  QCheckBox* override_;
  QFutureWatcher<void> watcher_;
  std::shared_ptr<MagnetometerValidation> pending_;
  std::shared_ptr<QString> error_;
};

/// Verify only: reads the device's calibration, fits the new samples, says keep or recalibrate.
class VerifyPage : public QWizardPage {
  Q_OBJECT
 public:
  explicit VerifyPage(WizardState& state);
  void initializePage() override;
  void cleanupPage() override;
  [[nodiscard]] bool isComplete() const override;
  [[nodiscard]] bool running() const { return watcher_.isRunning(); }
  [[nodiscard]] QString verdictText() const;

 private:
  void start();
  void finished();
  WizardState& s_;
  QLabel* verdict_;
  QTableWidget* figures_;
  QProgressBar* busy_;
  QPushButton* retry_;
  QFutureWatcher<void> watcher_;
  struct Outcome;
  std::shared_ptr<Outcome> pending_;
};

class WritePage : public QWizardPage {
  Q_OBJECT
 public:
  explicit WritePage(WizardState& state);
  void initializePage() override;
  [[nodiscard]] bool isComplete() const override;
  void write();
  [[nodiscard]] bool running() const { return watcher_.isRunning(); }

 private:
  void finished();
  WizardState& s_;
  QPushButton* writeButton_;
  QProgressBar* busy_;
  QTableWidget* compare_;
  QTextEdit* log_;
  QLabel* result_;
  QFutureWatcher<void> watcher_;
  struct Outcome;
  std::shared_ptr<Outcome> pending_;
};

class FinishPage : public QWizardPage {
  Q_OBJECT
 public:
  explicit FinishPage(WizardState& state);
  void initializePage() override;
  /// Writes calibration JSON, session JSON and the report (HTML, PDF, JSON) into `folder`, all
  /// or none (a failure throws naming the file and the reason; nothing of this save is left).
  QStringList saveAll(const QString& folder);
  /// What the page shows under the buttons: the files saved, or why nothing was.
  [[nodiscard]] QString savedText() const;

 private:
  /// The save button: asks for a folder and saves; after a failure offers another folder.
  void saveWithDialogs();
  WizardState& s_;
  QLineEdit* operator_;
  QLineEdit* location_;
  QLabel* summary_;
  QLabel* saved_;
  QPushButton* save_;
  QPushButton* export_;  ///< the calibration for an autopilot, a firmware or MATLAB
};

}  // namespace magcal::ui
