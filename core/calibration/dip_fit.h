#pragma once
// Joint maximum-likelihood fit of the magnetometer calibration with the accelerometer's constant
// dip: c = Q S (m - b) is the field in the accelerometer frame, S the symmetric correction (trace
// pinned as in geometric_fit), Q = exp([r]x) a small rotation (magnetometer to accelerometer plus
// the rotation part of the distortion, which a symmetric S cannot absorb). With n the unit
// accelerometer vector, each sample gives two orthogonal residuals, independent under isotropic
// noise: r_v = n.c - d (vertical component) and r_h = |c - (n.c) n| - H (horizontal length).
// d is free, so z-up and z-down specific force both work; R = sqrt(H^2 + d^2).
// On limited tilt this adds the information the magnetometer alone lacks (below its 9-parameter
// Cramer-Rao bound), so the covariance is honest without a data-derived anchor.
#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

#include "core/calibration/geometric_fit.h"

namespace magcal::fit {

struct DipFitOptions {
  Shape shape = Shape::Full;     ///< Sphere: S = I; Diagonal: no cross terms (start's kept at 0)
  Priors priors;                 ///< on (b, R, shape) as in geometric_fit; sigma 0 = none
  double rotationSigma = 0.087;  ///< small-angle prior on each component of r, rad (5 deg)
  const std::vector<double>* weights = nullptr;  ///< per sample (de-clustering), nullptr: all 1
  bool robust = false;                           ///< Cauchy on the normalised residuals
  int maxIterations = 60;
  int rounds = 2;  ///< noise re-estimates; 1 is enough from a warm start (cross-validation)
  Eigen::Matrix3d startRotation = Eigen::Matrix3d::Identity();  ///< warm start of Q
  /// Samples in time order: inflate the data information by the residuals' integrated
  /// autocorrelation time, so N consecutive, correlated samples do not count as N independent.
  bool serialCorrelation = true;
  bool covariance = true;  ///< false: skip the covariance (cross-validation refits)
  std::function<bool()> cancelled;
};

struct DipFitted {
  Theta theta = Theta::Zero();  ///< (b, R, shape) of the symmetric correction, Shape::Full
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();    ///< Q
  Eigen::Vector3d rotationVector = Eigen::Vector3d::Zero();  ///< r = log Q, rad
  double vertical = 0.0;    ///< d = n.c (sign follows the accelerometer convention)
  double horizontal = 0.0;  ///< H
  /// Covariance of (b, R, shape) (9) with r and d marginalised out, and of r (3) and d.
  Matrix9 covariance = Matrix9::Zero();
  Eigen::Matrix3d rotationCovariance = Eigen::Matrix3d::Zero();
  double verticalSigma = 0.0, horizontalSigma = 0.0;  ///< of d and H
  double dipSigma = 0.0;                              ///< of atan(|d| / H), rad
  double sigmaVertical = 0.0, sigmaHorizontal = 0.0;  ///< residual noise found, input units
  double residualRms = 0.0;                           ///< of | |c| - R |, input units
  double gravity = 0.0;                               ///< median |a|, accelerometer units
  std::size_t downweighted = 0;  ///< samples with weight < 0.5 (dynamic acceleration, robust)
  /// Integrated autocorrelation time of r_v and r_h in samples (1: independent); the
  /// covariance is inflated by it.
  double correlationVertical = 1.0, correlationHorizontal = 1.0;
  int iterations = 0;
  std::string termination;
};

/// `start` is a Shape::Full theta (e.g. the magnetometer-only fit). Throws std::invalid_argument
/// when the accelerometer count differs or no accelerometer sample is usable.
DipFitted fitWithDip(const std::vector<Eigen::Vector3d>& samples,
                     const std::vector<Eigen::Vector3d>& accelerometer, const Theta& start,
                     const DipFitOptions& options);

/// Squared residuals (r_v, r_h) of a fitted state, summed with `weights` (nullptr: all 1; a zero
/// weight skips the sample): the held-out score of the dip cross-validation.
struct DipResiduals {
  double vertical = 0.0, horizontal = 0.0;  ///< weighted sums of squares
  double weight = 0.0;                      ///< sum of weights of usable samples
  [[nodiscard]] double rms() const;         ///< over both residuals
  [[nodiscard]] double verticalRms() const;
  [[nodiscard]] double horizontalRms() const;
};
DipResiduals dipResiduals(const std::vector<Eigen::Vector3d>& samples,
                          const std::vector<Eigen::Vector3d>& accelerometer, const DipFitted& fit,
                          const std::vector<double>* weights);

/// Integrated autocorrelation time of a series (Sokal's window: the smallest M >= 5 tau(M)),
/// at least 1.
double integratedAutocorrelationTime(const std::vector<double>& series);

}  // namespace magcal::fit
