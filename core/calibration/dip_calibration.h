#pragma once
// The narrow-tilt hook of fitCalibration(): when accelerometer data are given, the joint dip fit
// (dip_fit.h) replaces the magnetometer-only fit held at the 10-element anchor. Its covariance
// comes from real information (the constant dip), so the reported uncertainties are honest.
#include <optional>
#include <string>
#include <vector>

#include "core/calibration/fit.h"
#include "core/calibration/fit_quality.h"
#include "core/calibration/geometric_fit.h"

namespace magcal {

/// `fullOptions` / `fullFit`: the magnetometer-only full-model trial (its start and its priors
/// without the data-derived anchor). nullopt, with `why` set, when the accelerometer is not
/// consistent with a constant dip (then the caller keeps the magnetometer-only result).
std::optional<FitResult> fitNarrowWithDip(const std::vector<Eigen::Vector3d>& samples,
                                          const FitOptions& options,
                                          const fit::RefineOptions& fullOptions,
                                          const fit::Refined& fullFit,
                                          const Observability& observability, std::string& why);

}  // namespace magcal
