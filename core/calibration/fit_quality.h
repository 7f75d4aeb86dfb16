#pragma once
// Turning a refined parameter vector into a FitResult: the applied calibration, residual and
// magnitude statistics, coverage, 1-sigma of every parameter by propagating the fit covariance,
// the paper's physical parameters, the predicted heading error, and a verdict with reasons.
#include <Eigen/Core>
#include <vector>

#include "core/calibration/fit.h"
#include "core/calibration/geometric_fit.h"

namespace magcal {

/// The fit verdict's limits (fitQuality); the certificate (ui/report) states them from here.
namespace verdict_limits {
inline constexpr double kResidualFailPercent = 5.0;  ///< residual RMS above this % of R fails
inline constexpr double kResidualWarnPercent = 2.5;  ///< ... above this % of R warns
inline constexpr double kCoverageMinFraction = 0.2;  ///< of the 100 sphere regions hit
inline constexpr double kGapsWarnPercent = 15.0;     ///< MotionCal's "send cal" gate (warning)
inline constexpr double kHardIronSigmaFailFraction = 0.05;  ///< 1-sigma of b above this x R fails
inline constexpr double kHeadingFailDeg = 2.0;  ///< predicted 1-sigma heading error that fails
inline constexpr double kHeadingWarnDeg = 1.0;  ///< ... that warns
inline constexpr double kExpectedFieldTolerance = 0.2;  ///< |R - WMM| above this x WMM fails
}  // namespace verdict_limits

/// How well the sample directions span the sphere, from the spread of unit directions about a
/// centre: eigenvalues of their covariance (full sphere: 1/3 each; planar: smallest ~0).
struct Observability {
  Eigen::Vector3d directionSpread = Eigen::Vector3d::Constant(1.0 / 3.0);  ///< ascending
  Eigen::Vector3d meanDirection = Eigen::Vector3d::Zero();
  [[nodiscard]] bool planar() const { return directionSpread(0) < 0.004; }
  [[nodiscard]] bool narrow() const { return directionSpread(0) < 0.03; }
};
Observability assessObservability(const std::vector<Eigen::Vector3d>& samples,
                                  const Eigen::Vector3d& centre);

/// RMS heading difference (deg) over level headings between two calibrations, for the readings
/// that `reference` maps onto a field of this dip.
double headingDifferenceDeg(const Calibration& other, const Calibration& reference, double dipDeg);

/// RMS heading difference (deg) between two calibrations over the recorded attitudes: for at
/// most `maxSamples` samples (evenly strided, weighted), the angle between the two calibrated
/// field directions. With `accelerometer` (one per sample) it is the exact heading difference:
/// the angle between the fields' projections on the plane normal to gravity. Without, the
/// direction difference e (perpendicular to the field) is taken as isotropic about it: heading
/// = e . h / cos(dip) with h the horizontal normal, E[(e . h)^2] = |e|^2 / 2.
double recordedHeadingDifferenceDeg(const Calibration& a, const Calibration& b,
                                    const std::vector<Eigen::Vector3d>& samples,
                                    const std::vector<double>& weights,
                                    const std::vector<Eigen::Vector3d>& accelerometer,
                                    double dipDeg, std::size_t maxSamples = 2000);

/// Weights that keep clustered samples (a unit resting in one pose) from dominating the fit:
/// samples in a coverage region holding more than `medianFactor` times the median count of the
/// occupied regions share the weight of that many. Empty when every weight would be 1.
std::vector<double> declusteringWeights(const std::vector<int>& regions, double medianFactor = 2.0);

/// Coverage region (0..99) of every sample about a centre.
std::vector<int> regionsOf(const std::vector<Eigen::Vector3d>& samples,
                           const Eigen::Vector3d& centre);

/// withSampleStatistics = false skips the pass over the samples (residual, spread, coverage,
/// dip check): enough to compare candidates by their calibration and predicted heading error.
/// `excluded` (one per sample, or nullptr): samples the robust fit rejected; the statistics and
/// the verdict judge the others.
FitResult summarise(const std::vector<Eigen::Vector3d>& samples, const FitOptions& options,
                    FitModel model, const fit::RefineOptions& refineOptions,
                    const fit::Refined& refined, const Observability& observability,
                    bool withSampleStatistics = true, const std::vector<bool>* excluded = nullptr);

}  // namespace magcal
