#pragma once
// What every candidate of fitCalibration() shares, prepared once: validated input, algebraic
// starts, de-clustering weights, priors (shape, centre, WMM field strength, the narrow-tilt
// anchor), the gyroscope centre prior, observability, and the direction-region folds with the
// fold-ordered sample columns used by every LM pass and the cross-validation.
#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <vector>

#include "core/calibration/algebraic_fit.h"
#include "core/calibration/fit.h"
#include "core/calibration/fit_quality.h"
#include "core/calibration/geometric_fit.h"
#include "core/calibration/gyro_centre.h"

namespace magcal {

/// Cross-validation folds (direction regions are dealt to this many folds).
constexpr int kFitFolds = 5;

struct FitContext {
  EllipsoidEstimate sphere, diagonal, full;  ///< algebraic starts (de-clustered)
  std::vector<int> regions;                  ///< coverage region of every sample
  std::vector<double> weights;               ///< de-clustering; empty: all 1
  Observability observability;
  double noiseSigma = 1.0;  ///< from the algebraic full fit: weighs data against the priors
  fit::RefineOptions base;  ///< priors without the gyroscope (robust flag set by the caller)
  std::optional<fit::Priors> gyroPriors;  ///< base priors with the gyroscope's centre
  GyroCentre gyro;
  double gapsPercent = 0.0;  ///< MotionCal's gaps figure of the regions
  std::vector<std::uint8_t> folds;
  fit::SampleColumns columns;
  std::vector<bool> rejected;  ///< set after the choice when the fit is robust
};

/// Throws InputError for unusable input (see fit.h).
void validateFitInput(const std::vector<Eigen::Vector3d>& samples, const FitOptions& options);

/// base.robust is left false: the caller sets it (robust_screen.h). Throws InputError when no
/// sphere fits the samples.
/// `excluded` (one per sample, or nullptr): samples a first robust pass rejected; they get
/// weight 0 in every fit.
FitContext prepareFit(const std::vector<Eigen::Vector3d>& samples, const FitOptions& options,
                      const std::vector<bool>* excluded = nullptr);

const EllipsoidEstimate& startOf(const FitContext& context, FitModel model);

}  // namespace magcal
