#include "core/calibration/fit.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

#include "core/calibration/algebraic_fit.h"
#include "core/calibration/error_model.h"
#include "core/calibration/fit_quality.h"
#include "core/calibration/geometric_fit.h"
#include "core/common/input_error.h"

namespace magcal {
namespace {

constexpr int kFolds = 5;
constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = 180.0 / kPi;

fit::Shape shapeOf(FitModel m) {
  switch (m) {
    case FitModel::Sphere:
      return fit::Shape::Sphere;
    case FitModel::Diagonal:
      return fit::Shape::Diagonal;
    default:
      return fit::Shape::Full;
  }
}

void validate(const std::vector<Eigen::Vector3d>& samples, const FitOptions& options) {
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
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& m : samples) mean += m;
  mean /= static_cast<double>(samples.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const auto& m : samples) cov += (m - mean) * (m - mean).transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov, Eigen::EigenvaluesOnly);
  const Eigen::Vector3d ev = eig.eigenvalues();
  if (!(ev(2) > 1e-300) || ev(2) <= 1e-20 * mean.squaredNorm() * samples.size())
    throw InputError(source, 0, "all samples are identical");
  if (ev(1) <= 1e-12 * ev(2)) throw InputError(source, 0, "all samples are collinear");
}

double meanResidualScale(const std::vector<Eigen::Vector3d>& samples, const EllipsoidEstimate& e) {
  double ss = 0;
  for (const auto& m : samples) {
    const double r = (e.softIron * (m - e.hardIron)).norm() - e.fieldStrength;
    ss += r * r;
  }
  return std::sqrt(ss / static_cast<double>(samples.size()));
}

}  // namespace

std::string toString(FitModel model) {
  switch (model) {
    case FitModel::Sphere:
      return "sphere";
    case FitModel::Diagonal:
      return "diag";
    case FitModel::Full:
      return "full";
    case FitModel::Auto:
      return "auto";
  }
  return "auto";
}

FitModel fitModelFromString(const std::string& text) {
  if (text == "sphere") return FitModel::Sphere;
  if (text == "diag" || text == "diagonal") return FitModel::Diagonal;
  if (text == "full") return FitModel::Full;
  if (text == "auto") return FitModel::Auto;
  throw std::invalid_argument("unknown fit model '" + text +
                              "' (expected auto, sphere, diag or full)");
}

FitResult fitCalibration(const std::vector<Eigen::Vector3d>& samples, const FitOptions& options) {
  validate(samples, options);
  const auto cancelled = [&] { return options.cancelled && options.cancelled(); };

  // Algebraic starts (one pass for the scatter matrix).
  const Normalisation norm = normalisationOf(samples);
  const Scatter scatter = scatterOf(samples, norm);
  auto sphere = sphereFromScatter(scatter, norm);
  if (!sphere) throw InputError("samples", 0, "no sphere fits the samples (degenerate geometry)");
  auto diagonal = diagonalFromScatter(scatter, norm);
  auto full = ellipsoidFromScatter(scatter, norm);
  if (!diagonal) diagonal = sphere;
  if (!full) full = diagonal;
  if (cancelled()) throw std::runtime_error("cancelled");

  // Data are weighted against the priors by a noise level from the best algebraic start.
  const double radius0 = full->fieldStrength;
  double sigma = std::max(meanResidualScale(samples, *full), 1e-4 * radius0);

  fit::RefineOptions base;
  base.robust = options.robust;
  base.noiseSigma = sigma;
  base.cancelled = options.cancelled;
  if (options.expectedFieldStrength && *options.expectedFieldStrength > 0) {
    base.priors.fieldStrength = *options.expectedFieldStrength;
    base.priors.fieldStrengthSigma = 0.05 * *options.expectedFieldStrength;
  }
  // A very weak prior on the centre (two radii) only keeps planar data finite.
  base.priors.hardIronMean = sphere->hardIron;
  base.priors.hardIronSigma = 2.0 * sphere->fieldStrength;

  const Observability obs = assessObservability(samples, sphere->hardIron);

  std::vector<FitModel> models;
  if (options.model == FitModel::Auto)
    models = {FitModel::Sphere, FitModel::Diagonal, FitModel::Full};
  else
    models = {options.model};

  // Fold labels for cross-validation, reproducible from the seed.
  std::vector<std::uint8_t> folds;
  if (models.size() > 1) {
    folds.resize(samples.size());
    std::mt19937 rng(options.seed);
    for (std::size_t i = 0; i < samples.size(); ++i)
      folds[i] = static_cast<std::uint8_t>(i % kFolds);
    std::shuffle(folds.begin(), folds.end(), rng);
  }

  struct Trial {
    FitModel model;
    fit::RefineOptions options;
    fit::Refined refined;
  };
  std::vector<Trial> trials;
  std::vector<ModelCandidate> candidates;
  for (FitModel model : models) {
    fit::RefineOptions ro = base;
    ro.shape = shapeOf(model);
    const EllipsoidEstimate& start = model == FitModel::Sphere     ? *sphere
                                     : model == FitModel::Diagonal ? *diagonal
                                                                   : *full;
    fit::Refined refined = fit::refine(samples, fit::thetaFrom(start, ro.shape), ro);
    ModelCandidate c;
    c.model = model;
    c.trainRms = refined.residualRms;
    if (!folds.empty()) {
      const auto cv = fit::crossValidate(samples, folds, kFolds, refined, ro);
      c.heldOutRms = cv.heldOutRms;
      c.trainRms = cv.trainRms;
    }
    trials.push_back({model, ro, refined});
    candidates.push_back(c);
  }

  // The simplest model whose held-out residual is within 1 % of the best one.
  std::size_t chosen = 0;
  if (trials.size() > 1) {
    double best = INFINITY;
    for (const auto& c : candidates) best = std::min(best, c.heldOutRms);
    for (std::size_t i = 0; i < candidates.size(); ++i) {
      if (candidates[i].heldOutRms <= 1.01 * best) {
        chosen = i;
        break;
      }
    }
    for (std::size_t i = 0; i < candidates.size(); ++i) {
      if (i < chosen)
        candidates[i].note = "held-out residual more than 1 % above the best";
      else if (i > chosen)
        candidates[i].note = "refused: not better on held-out samples than a simpler model";
    }
  }
  candidates[chosen].chosen = true;
  candidates[chosen].note = candidates[chosen].note.empty() ? "chosen" : candidates[chosen].note;

  const Trial& t = trials[chosen];
  FitResult result = summarise(samples, options, t.model, t.options, t.refined, obs);
  result.candidates = std::move(candidates);
  return result;
}

}  // namespace magcal
