#include "core/calibration/fit.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

#include "core/calibration/algebraic_fit.h"
#include "core/calibration/dip_calibration.h"
#include "core/calibration/error_model.h"
#include "core/calibration/fit_quality.h"
#include "core/calibration/geometric_fit.h"
#include "core/calibration/gyro_centre.h"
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
  // Clustered samples (long rests in one pose) would pull the fit towards that pose.
  const std::vector<int> regions = regionsOf(samples, sphere->hardIron);
  const std::vector<double> weights = declusteringWeights(regions);
  const Scatter weighted = weights.empty() ? scatter : scatterOf(samples, norm, &weights);
  if (!weights.empty())
    if (auto s = sphereFromScatter(weighted, norm)) sphere = s;
  auto diagonal = diagonalFromScatter(weighted, norm);
  auto full = ellipsoidFromScatter(weighted, norm);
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
  base.weights = weights.empty() ? nullptr : &weights;
  // A very weak prior on the centre (two radii) only keeps planar data finite.
  base.priors.mean.head<3>() = sphere->hardIron;
  base.priors.sigma.head<3>().setConstant(2.0 * sphere->fieldStrength);
  const GyroCentre gyro = applyGyroCentrePrior(samples, options, base.priors, *full);
  const Observability obs = assessObservability(samples, sphere->hardIron);
  if (obs.narrow()) {
    // Limited tilt: the geometric optimum runs away to a huge flat ellipsoid. Keep the shape and
    // the radius near an algebraic solution; the data still move the directions they determine.
    base.reportedPriors = base.priors;
    // Anchor at MotionCal's 10-element eigen solution (unweighted, as MotionCal): on a 30 deg
    // cap it is less biased than Li-Griffiths (0.284 vs 0.300 deg, 20 seeds). Its shape sigma
    // follows the relative noise (0.5 sigma / R, 0.005 at 0.5 uT on 50 uT): the refinement then
    // improves on it (0.280); tighter gains little but makes the hard-iron sigma less honest
    // (z RMS 2.9 here, 3.2 at 0.003), looser drifts back to 0.30.
    const double shapeSigma = 0.5 * sigma / radius0, rSigma = 0.02;
    EllipsoidEstimate anchorFit = *full;
    if (auto e = motionCal10Eig(samples, sphere->fieldStrength)) anchorFit = *e;
    const fit::Theta anchor = fit::thetaFrom(anchorFit, fit::Shape::Full);
    base.priors.mean.segment<6>(3) = anchor.segment<6>(3);
    base.priors.sigma(3) = rSigma * anchor(3);
    base.priors.sigma.tail<5>().setConstant(shapeSigma);
  }
  if (options.expectedFieldStrength && *options.expectedFieldStrength > 0) {
    base.priors.mean(3) = *options.expectedFieldStrength;
    base.priors.sigma(3) = 0.05 * *options.expectedFieldStrength;
    if (base.reportedPriors) {
      base.reportedPriors->mean(3) = base.priors.mean(3);
      base.reportedPriors->sigma(3) = base.priors.sigma(3);
    }
  }

  std::vector<FitModel> models;
  if (options.model == FitModel::Auto)
    models = {FitModel::Sphere, FitModel::Diagonal, FitModel::Full};
  else
    models = {options.model};

  // Cross-validation folds by sphere region, not by sample: a held-out fold is a set of
  // directions the fit has not seen, so a model that only interpolates densely sampled
  // neighbours (consecutive samples are near duplicates) gains nothing, and one that
  // extrapolates badly into poorly covered directions is caught.
  std::vector<std::uint8_t> folds;
  if (models.size() > 1) {
    std::array<std::uint8_t, 100> foldOfRegion{};
    for (std::size_t r = 0; r < foldOfRegion.size(); ++r)
      foldOfRegion[r] = static_cast<std::uint8_t>(r % kFolds);
    std::mt19937 rng(options.seed);
    std::shuffle(foldOfRegion.begin(), foldOfRegion.end(), rng);
    folds.resize(samples.size());
    for (std::size_t i = 0; i < samples.size(); ++i)
      folds[i] = foldOfRegion[static_cast<std::size_t>(regions[i])];
  }
  // One fold-ordered copy of the samples serves every model's LM passes and cross-validation.
  const fit::SampleColumns columns =
      fit::columnsOf(samples, folds.empty() ? nullptr : &folds, kFolds, base.weights);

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
    if (!folds.empty()) {
      ro.folds = &folds;
      ro.foldCount = kFolds;
    }
    fit::Refined refined = fit::refine(columns, fit::thetaFrom(start, ro.shape), ro);
    ModelCandidate c;
    c.model = model;
    c.trainRms = refined.residualRms;
    if (!folds.empty()) {
      const auto cv = fit::crossValidate(columns, refined, ro);
      c.heldOutRms = cv.heldOutRms;
      c.trainRms = cv.trainRms;
    }
    trials.push_back({model, ro, refined});
    candidates.push_back(c);
  }

  // Model selection: start from the simplest; a richer model replaces it only when the
  // coverage supports it, it lowers the held-out residual by more than 1 % and it changes
  // heading by more than twice its own predicted heading uncertainty (otherwise the extra
  // parameters only add variance).
  std::vector<FitResult> summaries;
  for (const auto& t : trials)
    summaries.push_back(summarise(samples, options, t.model, t.options, t.refined, obs, false));
  // MotionCal's gaps figure of the directions about the sphere centre: an empty region counts
  // 1, one sample 0.2, two samples 0.01.
  std::array<int, 100> perRegion{};
  for (int r : regions) ++perRegion[static_cast<std::size_t>(r)];
  double gapsPercent = 0;
  for (int c : perRegion) gapsPercent += c == 0 ? 1.0 : c == 1 ? 0.2 : c == 2 ? 0.01 : 0.0;
  std::size_t chosen = 0;
  const double dipDeg = options.expectedDipDeg.value_or(60.0);
  if (obs.narrow() && trials.size() > 1) {
    // Narrow tilt: the full ellipsoid is held at the algebraic shape by priors, so it has few
    // effective free parameters, while the simpler models are biased by any soft iron. Keep it
    // unless a simpler model is clearly (1 %) better on held-out directions.
    chosen = trials.size() - 1;
    for (std::size_t i = 0; i + 1 < trials.size(); ++i) {
      if (candidates[i].heldOutRms < 0.99 * candidates[chosen].heldOutRms) chosen = i;
    }
    for (std::size_t i = 0; i < trials.size(); ++i)
      if (i != chosen)
        candidates[i].note =
            "refused on narrow tilt: the prior-held full model is kept unless a "
            "simpler one is 1 % better on held-out directions";
  }
  for (std::size_t i = 1; i < trials.size() && !obs.narrow(); ++i) {
    const double gain = 1.0 - candidates[i].heldOutRms / candidates[chosen].heldOutRms;
    const double change =
        headingDifferenceDeg(summaries[chosen].calibration, summaries[i].calibration, dipDeg);
    const double noise = 2.0 * summaries[i].predictedHeadingErrorDeg;
    // With more than 40 % gaps (MotionCal wants < 15 %) a richer model extrapolates into
    // directions it has not seen; it then has to earn its place by a large held-out gain
    // (10 %), not a marginal one.
    const bool sparse = gapsPercent > 40.0;
    const double required = sparse ? 0.10 : 0.01;
    if (sparse && gain > 0.01 && gain <= required) {
      candidates[i].note = "refused: " + std::to_string(static_cast<int>(gapsPercent)) +
                           " % coverage gaps do not support a " +
                           std::to_string(static_cast<int>(std::round(100 * gain))) +
                           " % held-out gain (needs 10 % above 40 % gaps)";
      continue;
    }
    if (gain > required && change > noise) {
      candidates[chosen].note = "replaced: " + toString(candidates[i].model) +
                                " lowers the held-out residual by " +
                                std::to_string(static_cast<int>(std::round(100 * gain))) + " %";
      chosen = i;
    } else {
      candidates[i].note = gain <= 0.01
                               ? "refused: held-out residual not 1 % better than " +
                                     toString(candidates[chosen].model)
                               : "refused: heading change " + std::to_string(change).substr(0, 5) +
                                     " deg within twice its predicted uncertainty";
    }
  }
  candidates[chosen].chosen = true;
  if (candidates[chosen].note.empty() || candidates[chosen].note.rfind("replaced", 0) == 0)
    candidates[chosen].note = "chosen";

  // Narrow tilt with an accelerometer: the joint fit with the constant dip replaces the
  // anchored magnetometer-only one (dip_calibration.h); without one, today's path.
  std::string dipNote;
  if (obs.narrow() && !obs.planar() && !options.accelerometer.empty()) {
    DipCandidates dc;
    for (const auto& t : trials) {
      dc.models.push_back(t.model);
      dc.starts.push_back(t.refined.theta);
    }
    dc.magnetometerOnly = candidates;
    dc.folds = folds.empty() ? nullptr : &folds;
    dc.foldCount = kFolds;
    if (auto dip = fitNarrowWithDip(samples, options, trials.back().options, trials.back().refined,
                                    dc, obs, dipNote)) {
      if (!gyro.note.empty()) dip->verdict.warnings.push_back(gyro.note);
      return *dip;
    }
  }
  const Trial& t = trials[chosen];
  FitResult result = summarise(samples, options, t.model, t.options, t.refined, obs);
  result.candidates = std::move(candidates);
  if (!gyro.note.empty()) result.verdict.warnings.push_back(gyro.note);
  if (!dipNote.empty()) result.verdict.warnings.push_back(dipNote);
  return result;
}
}  // namespace magcal
