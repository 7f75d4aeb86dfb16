#pragma once
// The narrow-tilt hook of fitCalibration(): when accelerometer data are given, the joint dip fit
// (dip_fit.h) replaces the magnetometer-only fit held at the 10-element anchor. Its covariance
// comes from real information (the constant dip), so the reported uncertainties are honest.
// With several models (`auto`) the dip-constrained models themselves are cross-validated by
// direction region (sphere+dip, diag+dip, full+dip), so the choice rests on a test of the fit
// that is actually used, not on the magnetometer-only one.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/calibration/fit.h"
#include "core/calibration/fit_quality.h"
#include "core/calibration/geometric_fit.h"

namespace magcal {

/// The magnetometer-only trials fitCalibration() ran, simplest first.
struct DipCandidates {
  std::vector<FitModel> models;
  std::vector<fit::Theta> starts;                ///< their refined theta
  std::vector<ModelCandidate> magnetometerOnly;  ///< their cross-validation, quoted in the notes
  const std::vector<std::uint8_t>* folds = nullptr;  ///< by direction region; needed for > 1
  int foldCount = 0;
};

/// `fullOptions` / `fullFit`: the richest magnetometer-only trial (its priors without the
/// data-derived anchor, its noise). nullopt, with `why` set, when the accelerometer is not
/// consistent with a constant dip (then the caller keeps the magnetometer-only result).
std::optional<FitResult> fitNarrowWithDip(const std::vector<Eigen::Vector3d>& samples,
                                          const FitOptions& options,
                                          const fit::RefineOptions& fullOptions,
                                          const fit::Refined& fullFit,
                                          const DipCandidates& candidates,
                                          const Observability& observability, std::string& why);

}  // namespace magcal
