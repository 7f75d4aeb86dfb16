#pragma once
// Validating a magnetometer calibration without a reference IMU: the fit is repeated on 80 % of
// the accepted samples and judged on the 20 % it never saw (residual about the sphere, |B|
// spread before and after, coverage, predicted heading error with its uncertainty). No Qt: the
// wizard runs it in a worker, tests call it directly.
#include <Eigen/Core>
#include <cstddef>
#include <string>
#include <vector>

#include "core/calibration/fit.h"

namespace magcal::ui {

struct MagnetometerValidationLimits {
  int holdOutEvery = 5;  ///< every 5th accepted sample is held out (20 %)
  /// Held-out residual RMS, % of R: the fit verdict's own residual limit (core fit_quality.cpp).
  double residualLimitPercent = 5.0;
  /// Held-out residual RMS over training residual RMS. Least squares with p = 10 parameters on
  /// n >= 100 samples expects sqrt((1 + p/n) / (1 - p/n)) <= 1.11; the RMS of 25 held-out
  /// samples scatters by 1/sqrt(2 * 25) = 14 %, so 1.5 is ~3 sigma above that in the smallest
  /// case. Above it the fit follows its training samples (outliers, a moving disturbance).
  double overfitRatio = 1.5;
  double gapsLimitPercent = 15.0;  ///< MotionCal's "send cal" coverage gate
  /// Predicted 1-sigma heading error (fit covariance): the same 1.5 deg the reference path
  /// allows for the held-out heading RMS (WizardSettings::validateRmsLimitDeg).
  double headingLimitDeg = 1.5;
};

struct MagnetometerValidation {
  std::size_t trainCount = 0, heldOutCount = 0;
  FitResult trainFit;             ///< the fit on the training samples only
  double trainResidualRms = 0.0;  ///< uT, of the training fit on its own samples
  double heldOutResidualRms = 0.0, heldOutResidualPercent = 0.0;  ///< uT, % of R
  double spreadBeforePercent = 0.0;  ///< held-out std(|m|) / mean(|m|), raw
  double spreadAfterPercent = 0.0;   ///< held-out std(|W(m-b)|) / R
  /// Level heading error (RMS over headings) of the uncorrected readings, as the training fit
  /// sees the sensor: what the calibration removes.
  double headingBeforeDeg = 0.0;
  /// Predicted 1-sigma heading error after calibration from the training fit's covariance, and
  /// its uncertainty: how far the all-samples fit moves heading from the training fit (RMS over
  /// level headings), an empirical check of that prediction.
  double headingAfterDeg = 0.0, headingAfterUncertaintyDeg = 0.0;
  /// One reading's heading noise after calibration: held-out residual / horizontal field, with
  /// the 1-sigma sampling uncertainty of an RMS of heldOutCount values.
  double readingHeadingDeg = 0.0, readingHeadingSigmaDeg = 0.0;
  CoverageReport coverage{};  ///< of all samples about the all-samples fit
  bool pass = false;
  std::vector<std::string> failures;  ///< each names the figure and its limit
};

/// The fit options the wizard uses (auto model, expected field and dip; accelerometer when every
/// sample has one; the collection's stream for the gyroscope heading check when it has one).
FitOptions wizardFitOptions(double expectedFieldUt, double expectedDipDeg,
                            const std::vector<Eigen::Vector3d>& acc,
                            const std::optional<FitOptions::MotionStream>& stream = std::nullopt);

/// `allFit` is the fit on all of `raw` (what would be written); throws what fitCalibration throws.
MagnetometerValidation validateOnHeldOutSamples(const std::vector<Eigen::Vector3d>& raw,
                                                const std::vector<Eigen::Vector3d>& acc,
                                                const FitResult& allFit, const FitOptions& options,
                                                const MagnetometerValidationLimits& limits = {});

}  // namespace magcal::ui
