#pragma once
// Verify only: is the calibration the device holds still right? The new samples are fitted afresh
// and the stored calibration is judged on them: its residual about its own sphere, and how far its
// heading departs from the fresh fit's (RMS over level headings). Keep or recalibrate, with
// reasons; nothing is written. No Qt.
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "core/calibration/fit.h"

namespace magcal::ui {

enum class StoredVerdict { Keep, Recalibrate, Undetermined };
[[nodiscard]] const char* verdictName(StoredVerdict verdict);  ///< "keep", "recalibrate", ...

struct StoredCalibrationLimits {
  /// Heading difference stored vs fresh (RMS over level headings): the 1.5 deg the reference
  /// path allows for the held-out heading RMS (WizardSettings::validateRmsLimitDeg).
  double headingLimitDeg = 1.5;
  /// The stored calibration's residual on the new samples, % of its R: the fit verdict's limit.
  double residualLimitPercent = 5.0;
};

struct StoredCalibrationCheck {
  std::optional<Calibration> stored;  ///< empty: the device holds none (factory state)
  FitResult fresh;                    ///< the fit of the new samples
  double storedResidualRms = 0.0, storedResidualPercent = 0.0;  ///< new samples, stored cal
  double storedMeanFieldUt = 0.0;     ///< mean |W (m - b)| of the new samples under the stored cal
  double headingDifferenceDeg = 0.0;  ///< stored against fresh, RMS over level headings
  double hardIronChangeUt = 0.0;      ///< |b stored - b fresh|
  StoredVerdict verdict = StoredVerdict::Undetermined;
  std::vector<std::string> reasons;  ///< why (each names the figure and its limit)
};

/// `stored` empty means the device holds no calibration; `fresh` is the fit of `raw`.
StoredCalibrationCheck checkStoredCalibration(const std::optional<Calibration>& stored,
                                              const std::vector<Eigen::Vector3d>& raw,
                                              const FitResult& fresh, double dipDeg,
                                              const StoredCalibrationLimits& limits = {});

}  // namespace magcal::ui
