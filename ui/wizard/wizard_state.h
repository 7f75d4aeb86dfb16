#pragma once
// What the calibration wizard's pages hand to each other: the collected samples, the fit, the
// heading data, the trained models, the validation verdict and the write-back outcome. Owned by
// CalibrationWizard; pages read what earlier pages produced.
#include <QImage>
#include <QString>
#include <optional>
#include <vector>

#include "core/calibration/fit.h"
#include "core/evaluation/heading_comparison.h"
#include "core/evaluation/heading_data.h"
#include "core/evaluation/method_choice.h"
#include "core/neural/time_split.h"
#include "core/neural/trainer.h"
#include "device/simulator/motion.h"
#include "device/writeback/write_result.h"
#include "ui/live_dashboard.h"
#include "ui/wizard/magnetometer_validation.h"
#include "ui/wizard/stored_calibration_check.h"

namespace magcal::ui {

class DeviceSession;

struct WizardSettings {
  std::size_t collectTarget = 300;  ///< accepted samples for a full sphere
  double gapsLimitPercent = 15.0;   ///< MotionCal's "send cal" gate
  double headingSeconds = 90.0;     ///< length of the heading recording
  /// Simulated rig while recording headings: the turntable's 30 deg steps (5 s each) visit every
  /// bin of Table 1 in 60 s; the walk's 90 deg turns only four.
  sim::Scenario headingMotion = sim::Scenario::Turntable;
  int headingBinsRequired = 12;  ///< 30 deg bins of reference heading with data
  /// Time-block split: 1 s blocks, 2 train / 1 validation / 2 test in every 5 s, so almost every
  /// turntable step (and every walking leg) has validation and test blocks of its own.
  double splitBlockS = 1.0;
  int splitTrainBlocks = 2, splitValidationBlocks = 1, splitTestBlocks = 2;
  int maxEpochs = 200;
  double validateRmsLimitDeg = 1.5;  ///< held-out block RMS of the chosen correction
  double validateMaxLimitDeg = 4.0;  ///< held-out block max |error|
  double choiceMarginDeg = 0.05;     ///< a correction must beat none by this on validation
};

/// What the wizard does, chosen on the connect page from what the connected devices allow.
enum class WizardPath {
  WithReference,     ///< fit, then heading correction trained and judged against a reference IMU
  MagnetometerOnly,  ///< fit, held-out magnetometer validation, write; no heading pages
  VerifyOnly,        ///< record, compare with the calibration the device holds; nothing written
};

struct WizardState {
  DeviceSession* session = nullptr;
  WizardPath path = WizardPath::WithReference;
  // Set when a session decided the path (restoreWizard): the Connect page then stops following
  // the devices, so a session made without a reference stays magnetometer-only while a
  // reference happens to stream.
  bool pathFromSession = false;
  WizardSettings settings;
  ExpectedField expected;
  // Collect
  std::vector<Eigen::Vector3d> raw, acc;  ///< accepted samples (acc may be empty)
  /// The whole stream behind them when the AHRS sends gyroscope, accelerometer and its own
  /// time: the fit's gyroscope heading check (core/calibration/gyro_heading.h) needs it.
  std::optional<FitOptions::MotionStream> stream;
  bool collectionForced = false;
  // Fit
  std::optional<FitResult> fit;
  bool fitVerdictOverridden = false;
  // Magnetometer-only path: the fit checked on held-out samples
  std::optional<MagnetometerValidation> magValidation;
  // Verify-only path: the device's calibration against a fresh fit of the new samples
  std::optional<StoredCalibrationCheck> verification;
  QString verificationError;  ///< why the device's calibration could not be read, if so
  // Heading data
  evaluation::HeadingRecording recording;
  std::optional<evaluation::HeadingData> headingData;
  // Train
  std::optional<evaluation::HeadingModels> models;
  /// The network's loss after each epoch (relative MSE: 1 = no better than its first stage alone),
  /// for the report's training chart.
  std::vector<neural::TrainProgress> trainingLoss;
  /// What the training blocks did not cover (HeadingModels::warnings), for the report.
  std::vector<std::string> trainingWarnings;
  neural::TimeSplit split;
  std::optional<evaluation::HeadingComparison>
      selection;  ///< on the validation blocks: picks the method
  std::optional<evaluation::HeadingComparison> comparison;  ///< on the held-out test blocks
  // Validate
  std::optional<evaluation::MethodChoice> choice;  ///< chosen on selection, judged on comparison
  QString chosenMethod = QStringLiteral("network");
  bool validationPassed = false;
  bool validationOverridden = false;  ///< the operator confirmed writing despite a fail
  // Write
  std::optional<device::WriteResult> writeResult;
  std::optional<Calibration> previousCalibration, readBack;
  QString previousCalibrationFile;
  QString deviceIdentity;
  // Pictures for the report, taken while their page was on screen.
  QImage cloudImage, lossImage, errorImage;
};

}  // namespace magcal::ui
