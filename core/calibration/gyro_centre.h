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
#include "core/calibration/geometric_fit.h"
#include "core/calibration/gyro_hard_iron.h"

namespace magcal {

struct GyroCentre {
  std::optional<GyroHardIron> estimate;
  std::string note;  ///< for the report: what was used, or why the gyroscope was not
};

/// Above this axis ratio of the algebraic ellipsoid the gyroscope is not used (soft iron).
constexpr double kGyroCentreMaxAxisRatio = 1.06;

/// Sets priors.mean/sigma of the centre when options carry a usable gyroscope and the
/// algebraic full ellipsoid `full` is near a sphere; else leaves them and says why in the note.
GyroCentre applyGyroCentrePrior(const std::vector<Eigen::Vector3d>& samples,
                                const FitOptions& options, fit::Priors& priors,
                                const EllipsoidEstimate& full);

}  // namespace magcal
