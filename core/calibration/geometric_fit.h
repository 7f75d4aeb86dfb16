#pragma once
// Geometric maximum-likelihood refinement: minimise sum rho(|W (m - b)| - R) by Levenberg-Marquardt
// with the analytic Jacobian, the normal equations accumulated in one pass over the samples.
// The overall scale is pinned (trace W = 3), so residuals stay in input units and shrinking W
// is not rewarded. Gaussian priors (WMM field strength, plausible shape) enter as pseudo-
// observations; they keep limited-tilt data from running away to a huge flat ellipsoid.
#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/calibration/algebraic_fit.h"

namespace magcal::fit {

enum class Shape { Sphere = 0, Diagonal = 1, Full = 2 };
int parameterCount(Shape shape);  ///< 4, 6, 9

/// theta = (b, R, shape terms): W = [[1+d1, e12, e13], [e12, 1+d2, e23], [e13, e23, 1-d1-d2]].
using Theta = Eigen::Matrix<double, 9, 1>;
using Matrix9 = Eigen::Matrix<double, 9, 9>;
Eigen::Matrix3d softIronOf(const Theta& theta, Shape shape);
Theta thetaFrom(const EllipsoidEstimate& start, Shape shape);  ///< rescaled to trace W = 3

/// Independent Gaussian priors on theta; sigma 0 means none. Defaults: plausible shape about W = I
/// (scale terms 0.2, cross terms 0.1).
struct Priors {
  Theta mean = Theta::Zero();
  Theta sigma = (Theta() << 0, 0, 0, 0, 0.2, 0.2, 0.1, 0.1, 0.1).finished();
};
/// Diagonal prior information of the first p entries.
Matrix9 priorInformation(const Priors& priors, int p);

struct RefineOptions {
  Shape shape = Shape::Full;
  bool robust = false;
  double noiseSigma = 1.0;  ///< weighting of the data against the priors, input units
  Priors priors;
  /// Priors that count as information in the reported covariance (nullopt: `priors`). An anchor
  /// derived from the same data must not shrink the uncertainty.
  std::optional<Priors> reportedPriors;
  /// Cross-validation fold of every sample (nullptr: none); the LM pass then also keeps the
  /// per-fold normal equations, so cross-validation needs no pass of its own for them.
  const std::vector<std::uint8_t>* folds = nullptr;
  int foldCount = 0;
  /// Per-sample weights (nullptr: all 1), e.g. to keep clustered samples from dominating.
  const std::vector<double>* weights = nullptr;
  int maxIterations = 60;
  std::function<bool()> cancelled;
};

struct Refined {
  Theta theta = Theta::Zero();
  Matrix9 information = Matrix9::Zero();  ///< data + prior normal matrix (1/sigma^2 units)
  double residualRms = 0.0;               ///< unweighted RMS of residuals
  double robustScale = 0.0;               ///< MAD-based sigma (robust fits)
  double sigmaEstimate = 0.0;             ///< sqrt(sum w r^2 / (sum w - P))
  std::size_t downweighted = 0;
  std::vector<Matrix9> foldInformation;  ///< data part per fold at theta (when folds given)
  std::vector<Theta> foldGradient;
  int iterations = 0;
  std::string termination;
};

/// Residual |W(m - b)| - R of one sample.
double residualOf(const Theta& theta, Shape shape, const Eigen::Vector3d& m);

/// The samples as columns (x, y, z, weight), grouped by cross-validation fold so that every
/// fold's sums run over one contiguous range: the per-sample work then vectorises and the normal
/// equations of a block of samples are a few dot products. Built once, shared by all models.
struct SampleColumns {
  Eigen::VectorXd x, y, z, weight;     ///< weight 1 unless weights were given
  std::vector<std::size_t> foldBegin;  ///< fold k is [foldBegin[k], foldBegin[k + 1])
  [[nodiscard]] std::size_t size() const { return static_cast<std::size_t>(x.size()); }
  [[nodiscard]] int foldCount() const { return static_cast<int>(foldBegin.size()) - 1; }
};
/// folds nullptr: one fold. weights nullptr: all 1.
SampleColumns columnsOf(const std::vector<Eigen::Vector3d>& samples,
                        const std::vector<std::uint8_t>* folds, int foldCount,
                        const std::vector<double>* weights);

/// Uses the folds and weights of `columns` (options.folds and options.weights are ignored).
Refined refine(const SampleColumns& columns, const Theta& start, const RefineOptions& options);
/// Builds the columns from options.folds and options.weights, then refines.
Refined refine(const std::vector<Eigen::Vector3d>& samples, const Theta& start,
               const RefineOptions& options);

/// Held-out RMS by the one-step leave-fold-out approximation around the full-data optimum:
/// theta_-k = theta + (H - H_k)^-1 g_k, residuals of fold k evaluated at theta_-k.
struct CrossValidation {
  double heldOutRms = 0.0;
  double trainRms = 0.0;
  /// theta_-k of every fold: the fit without that fold's directions (jackknife of anything
  /// derived from theta, e.g. the heading: coverage error the covariance does not see).
  std::vector<Theta> leaveFoldOut;
  /// Weighted mean squared held-out residual of every fold (clipped as heldOutRms): paired
  /// across models on the same folds, their fold-to-fold scatter says whether a held-out gain
  /// is more than chance.
  std::vector<double> heldOutFoldMse;
};
CrossValidation crossValidate(const SampleColumns& columns, const Refined& fit,
                              const RefineOptions& options);
CrossValidation crossValidate(const std::vector<Eigen::Vector3d>& samples,
                              const std::vector<std::uint8_t>& folds, int foldCount,
                              const Refined& fit, const RefineOptions& options);

}  // namespace magcal::fit
