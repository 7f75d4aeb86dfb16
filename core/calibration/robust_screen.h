#pragma once
// Robust by default: whether the residuals of a first, plain fit have heavy tails (transient
// disturbances, gross outliers), in which case fitCalibration() fits with the Cauchy
// M-estimator without being asked; and which samples the final fit rejects, grouped into time
// ranges so a technician can redo that part of the motion.
#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "core/calibration/algebraic_fit.h"
#include "core/calibration/calibration.h"
#include "core/calibration/fit.h"

namespace magcal {

/// A residual further than this many robust sigmas from the median is an outlier (Gaussian
/// noise: 5.7e-7 of the samples, so on clean data of 1e5 samples about none).
constexpr double kOutlierSigmas = 5.0;
/// Heavy tails: more than this fraction of the residuals of the algebraic full fit are outliers.
/// Measured: BROAD clean trials 01/03/04/06 0.00-0.11 %; simulated clean tumble: not triggered
/// (5 seeds); 5 % gross outliers: the rejected share averages 4.5 % over 20 seeds, all robust.
constexpr double kHeavyTailFraction = 0.01;

struct TailScreen {
  double outlierFraction = 0.0;  ///< beyond kOutlierSigmas of the algebraic full fit
  bool heavy = false;
};
TailScreen screenTails(const std::vector<Eigen::Vector3d>& samples, const EllipsoidEstimate& fit);

/// Samples the calibration leaves further than kOutlierSigmas robust sigmas off its sphere.
struct Rejection {
  std::vector<bool> rejected;  ///< per sample
  std::size_t count = 0;
  double fraction = 0.0;
  std::vector<RejectedRange> ranges;  ///< consecutive rejected samples, longest first
};
/// `time`: one per sample (s), or empty (ranges are then sample numbers, 1-based).
Rejection rejectedSamples(const std::vector<Eigen::Vector3d>& samples,
                          const Calibration& calibration, const std::vector<double>& time);

/// "12.3-15.0 s, 40.1-41.2 s" (or "samples 5-9, ..."), at most `count` ranges, longest first.
std::string describeRanges(const std::vector<RejectedRange>& ranges, bool seconds,
                           std::size_t count = 5);

}  // namespace magcal
