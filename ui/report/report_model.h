#pragma once
// The facts a calibration report states, independent of how it is drawn: who calibrated which
// device where and when, the fit and its verdict, the samples (when the input carries them), the
// heading comparison (when a reference was used), the method choice and the write-back trace.
// Built from a calibration file, a session file or the wizard (ui/report.cpp). Qt-free.
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "core/io/calibration_file.h"
#include "core/io/session_file.h"

namespace magcal::report {

struct ReportIdentity {
  std::string deviceModel, serial, firmware, protocol, port;  ///< empty: not reported
  std::string station, operatorName, site;
  std::string dateUtc;   ///< when the calibration was made (ISO 8601)
  std::string software;  ///< program that made the calibration
  std::string inputFile, inputSha256;
};

/// One method's figures on the held-out heading blocks (degrees).
struct HeadingMethodFigures {
  std::string name;  ///< "none", "deviation_table", "fourier", "network"
  double rmsDeg = 0, maxAbsDeg = 0, p95Deg = 0, meanDeg = 0;
  std::size_t blocks = 0;
  /// Table 1: [reference, corrected] for reference 0, 30, ..., 360 (NaN where no blocks).
  std::vector<std::array<double, 2>> table;
  /// Mean error of the blocks per 30 deg bin of reference heading: [centre, mean] (bins with
  /// blocks only).
  std::vector<std::array<double, 2>> errorByHeading;
};

struct HeadingSection {
  std::vector<HeadingMethodFigures> methods;
  std::size_t samples = 0;
  double timeOffsetS = 0;
};

/// The heading-correction network's loss after one training epoch (relative MSE: its mean squared
/// error over the one its first stage leaves, so 1 means no better than the first stage alone).
/// One epoch of the network's training (the session file stores the same points).
using TrainingLossPoint = io::TrainingLossPoint;

struct WriteBackTrace {
  bool attempted = false;
  bool ok = false;
  std::string reason;  ///< why it failed
  std::vector<std::string> steps;
  std::string previousCalibrationFile;
};

/// A section only one wizard path has (held-out validation without a reference, verification of
/// the stored calibration): its facts, already worded by the path's own code.
struct PathSection {
  std::string title;
  std::vector<std::string> paragraphs;
  std::vector<std::vector<std::string>> table;  ///< first row is the header; empty: no table
};

struct ReportModel {
  std::string source;  ///< the file the report was made from ("" for the wizard)
  std::string kind;    ///< "calibration", "session" or "wizard"
  ReportIdentity identity;
  std::optional<io::CalibrationFile> calibration;  ///< absent: nothing was fitted
  bool fitVerdictOverridden = false;
  bool collectionForced = false;
  /// Accepted raw samples (input units); empty when the input does not store them.
  std::vector<Eigen::Vector3d> raw;
  std::optional<HeadingSection>
      heading;  ///< held-out heading comparison, when a reference was used
  /// Why there is no heading comparison (no reference connected, verify-only run, ...); filled by
  /// whoever knows, shown instead of the heading section.
  std::string headingSkippedReason;
  /// The network's training curve; empty when no network was trained, and then
  /// trainingMissingReason says why in one sentence (English; translated by the renderer).
  std::vector<TrainingLossPoint> trainingLoss;
  /// The training's coverage warnings (English, from core; translated when rendered).
  std::vector<std::string> trainingWarnings;
  std::string trainingMissingReason;
  std::string pathDescription;            ///< the wizard path taken; empty outside the wizard
  std::vector<PathSection> pathSections;  ///< shown after the verdict
  /// Verify-only runs: "keep", "recalibrate", "undetermined" or "none" (the device's
  /// calibration could not be read); the overall verdict of such a run. Empty otherwise.
  std::string verificationVerdict;
  std::string chosenMethod;  ///< heading correction chosen on validation blocks
  std::string choiceWhy;
  std::vector<std::string> choiceFailures;
  bool validationKnown = false, validationPassed = false, validationOverridden = false;
  std::optional<double> validateRmsLimitDeg, validateMaxLimitDeg;
  WriteBackTrace writeBack;
  bool writeBackKnown = false;  ///< false: the input does not record write-backs
};

/// What the caller knows beyond the input file (command-line options, the finish page).
struct ReportMeta {
  std::string operatorName, station, site;
  std::string dateUtc;  ///< overrides the input's date when not empty
};

/// Reads a calibration file or a session file (told apart by the "format" key) and builds the
/// model; throws magcal::InputError naming the file and what is wrong.
[[nodiscard]] ReportModel loadReportModel(const std::string& path, const ReportMeta& meta);
[[nodiscard]] ReportModel reportModelFromCalibration(const io::CalibrationFile& file,
                                                     const std::string& source);
/// Applies non-empty meta fields over what the input says.
void applyMeta(ReportModel& model, const ReportMeta& meta);

/// Overall verdict: fit passed (or overridden), validation passed (or overridden, or not part of
/// the run) and, when a write-back was attempted, it succeeded.
[[nodiscard]] bool overallPass(const ReportModel& model);

}  // namespace magcal::report
