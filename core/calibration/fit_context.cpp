#include "core/calibration/fit_context.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <string>

#include "core/common/input_error.h"

namespace magcal {
namespace {

double residualRmsOf(const std::vector<Eigen::Vector3d>& samples, const EllipsoidEstimate& e) {
  double ss = 0;
  for (const auto& m : samples) {
    const double r = (e.softIron * (m - e.hardIron)).norm() - e.fieldStrength;
    ss += r * r;
  }
  return std::sqrt(ss / static_cast<double>(samples.size()));
}

// Limited tilt: the geometric optimum runs away to a huge flat ellipsoid. Keep the shape and
// the radius near an algebraic solution; the data still move the directions they determine.
void anchorNarrowTilt(const std::vector<Eigen::Vector3d>& samples, FitContext& c) {
  fit::Priors& priors = c.base.priors;
  c.base.reportedPriors = priors;
  // Anchor at MotionCal's 10-element eigen solution (unweighted, as MotionCal): on a 30 deg
  // cap it is less biased than Li-Griffiths (0.284 vs 0.300 deg, 20 seeds). Its shape sigma
  // follows the relative noise (0.5 sigma / R, 0.005 at 0.5 uT on 50 uT): the refinement then
  // improves on it (0.280); tighter gains little but makes the hard-iron sigma less honest
  // (z RMS 2.9 here, 3.2 at 0.003), looser drifts back to 0.30.
  const double radius0 = c.full.fieldStrength;
  const double shapeSigma = 0.5 * c.noiseSigma / radius0, rSigma = 0.02;
  EllipsoidEstimate anchorFit = c.full;
  if (auto e = motionCal10Eig(samples, c.sphere.fieldStrength)) anchorFit = *e;
  const fit::Theta anchor = fit::thetaFrom(anchorFit, fit::Shape::Full);
  priors.mean.segment<6>(3) = anchor.segment<6>(3);
  priors.sigma(3) = rSigma * anchor(3);
  priors.sigma.tail<5>().setConstant(shapeSigma);
}

void fieldStrengthPrior(double expected, fit::Priors& priors) {
  // The WMM total field is known to a few % (local anomalies, the sensor's scale): sigma 5 %.
  priors.mean(3) = expected;
  priors.sigma(3) = 0.05 * expected;
}

// MotionCal's gaps figure of the directions about the sphere centre: an empty region counts
// 1, one sample 0.2, two samples 0.01.
double gapsPercentOf(const std::vector<int>& regions) {
  std::array<int, 100> perRegion{};
  for (int r : regions) ++perRegion[static_cast<std::size_t>(r)];
  double gaps = 0;
  for (int c : perRegion) gaps += c == 0 ? 1.0 : c == 1 ? 0.2 : c == 2 ? 0.01 : 0.0;
  return gaps;
}

// Folds by sphere region, not by sample: a held-out fold is a set of directions the fit has
// not seen, so a model that only interpolates densely sampled neighbours (consecutive samples
// are near duplicates) gains nothing, and one that extrapolates badly into poorly covered
// directions is caught.
std::vector<std::uint8_t> foldsOf(const std::vector<int>& regions, unsigned seed) {
  std::array<std::uint8_t, 100> foldOfRegion{};
  for (std::size_t r = 0; r < foldOfRegion.size(); ++r)
    foldOfRegion[r] = static_cast<std::uint8_t>(r % kFitFolds);
  std::mt19937 rng(seed);
  std::shuffle(foldOfRegion.begin(), foldOfRegion.end(), rng);
  std::vector<std::uint8_t> folds(regions.size());
  for (std::size_t i = 0; i < regions.size(); ++i)
    folds[i] = foldOfRegion[static_cast<std::size_t>(regions[i])];
  return folds;
}

}  // namespace

void validateFitInput(const std::vector<Eigen::Vector3d>& samples, const FitOptions& options) {
  const std::string source = "samples";
  if (samples.size() < 12)
    throw InputError(
        source, 0, "too few samples: " + std::to_string(samples.size()) + " (at least 12 needed)");
  for (std::size_t i = 0; i < samples.size(); ++i)
    if (!samples[i].allFinite())
      throw InputError(source, static_cast<long>(i + 1), "sample is NaN or infinite");
  if (!options.accelerometer.empty() && options.accelerometer.size() != samples.size())
    throw InputError("accelerometer", 0,
                     "has " + std::to_string(options.accelerometer.size()) +
                         " samples, the magnetometer " + std::to_string(samples.size()));
  // One pass: mean and scatter about the first sample (shifted for numerical safety).
  const Eigen::Vector3d origin = samples.front();
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  Eigen::Matrix3d outer = Eigen::Matrix3d::Zero();
  for (const auto& m : samples) {
    const Eigen::Vector3d d = m - origin;
    sum += d;
    outer += d * d.transpose();
  }
  const double count = static_cast<double>(samples.size());
  const Eigen::Vector3d mean = origin + sum / count;
  const Eigen::Matrix3d cov = outer - sum * sum.transpose() / count;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov, Eigen::EigenvaluesOnly);
  const Eigen::Vector3d ev = eig.eigenvalues();
  if (!(ev(2) > 1e-300) || ev(2) <= 1e-20 * mean.squaredNorm() * samples.size())
    throw InputError(source, 0, "all samples are identical");
  if (ev(1) <= 1e-12 * ev(2)) throw InputError(source, 0, "all samples are collinear");
}

FitContext prepareFit(const std::vector<Eigen::Vector3d>& samples, const FitOptions& options,
                      const std::vector<bool>* excluded) {
  FitContext c;
  // Algebraic starts (one pass for the scatter matrix).
  const Normalisation norm = normalisationOf(samples);
  const Scatter scatter = scatterOf(samples, norm);
  auto sphere = sphereFromScatter(scatter, norm);
  if (!sphere) throw InputError("samples", 0, "no sphere fits the samples (degenerate geometry)");
  // Clustered samples (long rests in one pose) would pull the fit towards that pose.
  c.regions = regionsOf(samples, sphere->hardIron);
  c.weights = declusteringWeights(c.regions);
  if (excluded) {
    if (c.weights.empty()) c.weights.assign(samples.size(), 1.0);
    for (std::size_t i = 0; i < samples.size(); ++i)
      if ((*excluded)[i]) c.weights[i] = 0.0;
  }
  const Scatter weighted = c.weights.empty() ? scatter : scatterOf(samples, norm, &c.weights);
  if (!c.weights.empty())
    if (auto s = sphereFromScatter(weighted, norm)) sphere = s;
  auto diagonal = diagonalFromScatter(weighted, norm);
  auto full = ellipsoidFromScatter(weighted, norm);
  c.sphere = *sphere;
  c.diagonal = diagonal ? *diagonal : c.sphere;
  c.full = full ? *full : c.diagonal;

  // Data are weighted against the priors by a noise level from the best algebraic start.
  c.noiseSigma = std::max(residualRmsOf(samples, c.full), 1e-4 * c.full.fieldStrength);
  fit::RefineOptions& base = c.base;
  base.noiseSigma = c.noiseSigma;
  base.cancelled = options.cancelled;
  base.weights = c.weights.empty() ? nullptr : &c.weights;
  // A very weak prior on the centre (two radii) only keeps planar data finite.
  base.priors.mean.head<3>() = c.sphere.hardIron;
  base.priors.sigma.head<3>().setConstant(2.0 * c.sphere.fieldStrength);
  // Observability of the inliers: gross outliers scatter directions and would hide narrow tilt.
  if (excluded) {
    std::vector<Eigen::Vector3d> kept;
    for (std::size_t i = 0; i < samples.size(); ++i)
      if (!(*excluded)[i]) kept.push_back(samples[i]);
    c.observability = assessObservability(kept, c.sphere.hardIron);
  } else {
    c.observability = assessObservability(samples, c.sphere.hardIron);
  }
  if (c.observability.narrow()) anchorNarrowTilt(samples, c);
  if (options.expectedFieldStrength && *options.expectedFieldStrength > 0) {
    fieldStrengthPrior(*options.expectedFieldStrength, base.priors);
    if (base.reportedPriors)
      fieldStrengthPrior(*options.expectedFieldStrength, *base.reportedPriors);
  }
  fit::Priors gyroPriors = base.priors;
  c.gyro = applyGyroCentrePrior(samples, options, gyroPriors, c.full);
  if (c.gyro.estimate) c.gyroPriors = gyroPriors;
  c.gapsPercent = gapsPercentOf(c.regions);
  c.folds = foldsOf(c.regions, options.seed);
  // One fold-ordered copy of the samples serves every model's LM passes and cross-validation.
  c.columns = fit::columnsOf(samples, &c.folds, kFitFolds, base.weights);
  return c;
}

const EllipsoidEstimate& startOf(const FitContext& context, FitModel model) {
  return model == FitModel::Sphere     ? context.sphere
         : model == FitModel::Diagonal ? context.diagonal
                                       : context.full;
}

}  // namespace magcal
