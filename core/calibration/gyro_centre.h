#pragma once
// fitCalibration's use of the gyroscope (gyro_hard_iron.h): when gyroscope and time stamps come
// with the samples and the rotation determines the hard iron, the centre prior of every model is
// the gyroscope's estimate with its own 1-sigma (independent of coverage and shape), instead of
// the weak two-radii prior about the algebraic sphere.
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "core/calibration/algebraic_fit.h"
#include "core/calibration/fit.h"
#include "core/calibration/fit_quality.h"
#include "core/calibration/geometric_fit.h"
#include "core/calibration/gyro_hard_iron.h"

namespace magcal {

struct GyroCentre {
  std::optional<GyroHardIron> estimate;
  std::string note;  ///< for the report: what was used, or why the gyroscope was not
};

/// Sets priors.mean/sigma of the centre when options carry a usable gyroscope; else leaves them.
/// The kinematic equation holds for W (m - b): 1 % soft iron ignored biases b by about 0.25 uT
/// on 50 uT. It is taken in the frame of the algebraic full ellipsoid `full` where the
/// directions support that shape (not narrow, axis ratio < 1.5), else in the raw frame.
GyroCentre applyGyroCentrePrior(const std::vector<Eigen::Vector3d>& samples,
                                const FitOptions& options, fit::Priors& priors,
                                const EllipsoidEstimate& full, const Observability& obs);

}  // namespace magcal
