#include "core/calibration/dip_calibration.h"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "core/calibration/dip_fit.h"

namespace magcal {
namespace {
constexpr double kDeg = 180.0 / 3.14159265358979323846;
// Cross-validation refits use at most about this many samples (every k-th): consecutive samples
// are near duplicates, and 5 refits per model stay affordable at large N.
constexpr std::size_t kRefitSamples = 2000;

// De-clustering for the dip fit: only regions holding more than `factor` times the median count
// of the occupied regions (a unit resting in one pose) share that count's weight. A cap of
// directions fills its few edge regions partly, so the fit's 2x rule would down-weight evenly
// spread samples there and throw information away (tilt30 N=650: 0.206 vs 0.178 deg).
std::vector<double> restWeights(const std::vector<Eigen::Vector3d>& samples,
                                const Eigen::Vector3d& centre, double factor) {
  return declusteringWeights(regionsOf(samples, centre), factor);
}

fit::Shape shapeOf(FitModel m) {
  return m == FitModel::Sphere     ? fit::Shape::Sphere
         : m == FitModel::Diagonal ? fit::Shape::Diagonal
                                   : fit::Shape::Full;
}

// The dip fit as a FitResult: summarise() gets the marginal information of the model's (b, R,
// shape) with no priors to subtract.
FitResult resultOf(const std::vector<Eigen::Vector3d>& samples, const FitOptions& options,
                   FitModel model, const fit::RefineOptions& fullOptions, const fit::DipFitted& dip,
                   const Observability& observability) {
  const fit::Shape shape = shapeOf(model);
  const int p = fit::parameterCount(shape);
  fit::Refined refined;
  refined.theta = dip.theta;
  const Eigen::MatrixXd cov = dip.covariance.topLeftCorner(p, p);
  refined.information.topLeftCorner(p, p) = cov.ldlt().solve(Eigen::MatrixXd::Identity(p, p));
  refined.information = 0.5 * (refined.information + refined.information.transpose()).eval();
  refined.residualRms = dip.residualRms;
  refined.sigmaEstimate = 1.0;
  refined.iterations = dip.iterations;
  refined.termination = "joint dip fit, " + dip.termination;
  refined.downweighted = options.robust.value_or(false) ? dip.downweighted : 0;
  fit::RefineOptions ro = fullOptions;
  ro.shape = shape;
  ro.noiseSigma = 1.0;
  ro.priors.sigma.setZero();
  ro.reportedPriors.reset();
  FitResult r = summarise(samples, options, model, ro, refined, observability);

  AccelerometerAlignment& a = r.accelerometerAlignment;
  a.used = true;
  a.rotation = dip.rotation;
  a.rotationDeg = dip.rotationVector * kDeg;
  a.rotationSigmaDeg = dip.rotationCovariance.diagonal().cwiseMax(0.0).cwiseSqrt() * kDeg;
  a.dipDeg = std::atan2(std::abs(dip.vertical), dip.horizontal) * kDeg;
  a.dipSigmaDeg = dip.dipSigma * kDeg;
  const double scale = r.calibration.fieldStrength / dip.theta(3);  // det-pinned units
  a.verticalComponent = dip.vertical * scale;
  a.gravity = dip.gravity;
  a.downweighted = dip.downweighted;
  a.verticalSigma = dip.sigmaVertical * scale;
  a.horizontalSigma = dip.sigmaHorizontal * scale;
  a.verticalCorrelation = dip.correlationVertical;
  a.horizontalCorrelation = dip.correlationHorizontal;
  for (auto& w : r.verdict.warnings)
    if (w.rfind("narrow tilt", 0) == 0) {
      std::ostringstream s;
      s.setf(std::ios::fixed);
      s.precision(2);
      s << "narrow tilt: sample directions cover only a cap of the sphere; fitted jointly with "
           "the accelerometer's constant dip ("
        << a.dipDeg << " +- " << a.dipSigmaDeg << " deg); the applied W is symmetric, the "
        << "magnetometer-to-accelerometer rotation Q (" << dip.rotationVector.norm() * kDeg
        << " deg) is reported beside it";
      w = s.str();
    }
  if (dip.correlationVertical > 1.5 || dip.correlationHorizontal > 1.5) {
    std::ostringstream s;
    s.setf(std::ios::fixed);
    s.precision(1);
    s << "consecutive samples are correlated (dip fit residual correlation time "
      << dip.correlationVertical << " / " << dip.correlationHorizontal
      << " samples): uncertainties count that many samples as one";
    r.verdict.warnings.push_back(s.str());
  }
  if (!options.robust.value_or(false) && dip.downweighted > 0)
    r.verdict.warnings.push_back(std::to_string(dip.downweighted) +
                                 " samples down-weighted in the dip fit (accelerometer off "
                                 "gravity: motion or jerks)");
  return r;
}

std::string fixed(double x, int precision) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(precision);
  s << x;
  return s.str();
}

struct HeldOut {
  fit::DipResiduals test, train;
};

// Leave one direction-region fold out, refit (warm start, every k-th sample for large N), score
// both residuals of the held-out fold at that refit.
HeldOut crossValidate(const std::vector<Eigen::Vector3d>& samples, const FitOptions& options,
                      fit::DipFitOptions o, const fit::Theta& start,
                      const Eigen::Matrix3d& startRotation, const std::vector<double>& rest,
                      const DipCandidates& c) {
  HeldOut h;
  const std::size_t n = samples.size();
  const std::size_t stride = std::max<std::size_t>(1, (n + kRefitSamples - 1) / kRefitSamples);
  o.covariance = false;
  o.rounds = 1;
  o.startRotation = startRotation;
  std::vector<double> test(n), trainWeights;
  std::vector<Eigen::Vector3d> trainSamples, trainAcc;
  for (int k = 0; k < c.foldCount; ++k) {
    bool any = false;
    trainSamples.clear();
    trainAcc.clear();
    trainWeights.clear();
    for (std::size_t i = 0; i < n; ++i) {
      const double w = rest.empty() ? 1.0 : rest[i];
      const bool held = (*c.folds)[i] == k;
      test[i] = held ? w : 0.0;
      any = any || held;
      if (!held && i % stride == 0) {  // a compact copy: the refit touches only its samples
        trainSamples.push_back(samples[i]);
        trainAcc.push_back(options.accelerometer[i]);
        trainWeights.push_back(w * static_cast<double>(stride));
      }
    }
    if (!any || trainSamples.size() < 12) continue;
    o.weights = &trainWeights;
    const fit::DipFitted refit = fit::fitWithDip(trainSamples, trainAcc, start, o);
    const fit::DipResiduals r = fit::dipResiduals(samples, options.accelerometer, refit, &test);
    h.test.vertical += r.vertical;
    h.test.horizontal += r.horizontal;
    h.test.weight += r.weight;
    const fit::DipResiduals t = fit::dipResiduals(trainSamples, trainAcc, refit, &trainWeights);
    h.train.vertical += t.vertical;
    h.train.horizontal += t.horizontal;
    h.train.weight += t.weight;
  }
  return h;
}
}  // namespace

std::optional<FitResult> fitNarrowWithDip(const std::vector<Eigen::Vector3d>& samples,
                                          const FitOptions& options,
                                          const fit::RefineOptions& fullOptions,
                                          const fit::Refined& fullFit, const DipCandidates& c,
                                          const Observability& observability, std::string& why) {
  fit::DipFitOptions o;
  // Only real priors (plausible shape, weak centre, WMM strength): no anchor from the same data.
  o.priors = fullOptions.reportedPriors.value_or(fullOptions.priors);
  const std::vector<double> weights = restWeights(samples, fullFit.theta.head<3>(), 4.0);
  o.weights = weights.empty() ? nullptr : &weights;
  o.robust = options.robust.value_or(false);
  o.cancelled = options.cancelled;
  const std::size_t m = c.models.size();
  // The richest model on all data first: it judges the accelerometer, and its rotation warm-
  // starts the others. A simpler model is fitted on all data only when it is chosen.
  std::vector<fit::DipFitted> dips(m);
  try {
    o.shape = shapeOf(c.models[m - 1]);
    dips[m - 1] = fit::fitWithDip(samples, options.accelerometer, c.starts[m - 1], o);
  } catch (const std::invalid_argument& e) {
    why = e.what();
    return std::nullopt;
  }
  {
    // An accelerometer that does not see gravity (motion, wrong time alignment) scatters the
    // vertical component far beyond the magnetometer noise (and beyond 0.5 % of R, so
    // noise-free data are not judged by rounding): do not trust it then.
    const fit::DipFitted& dip = dips[m - 1];
    const double magSigma = std::max(fullFit.sigmaEstimate, 1e-9 * dip.theta(3));
    if (dip.sigmaVertical > std::max(4.0 * magSigma, 0.005 * dip.theta(3))) {
      std::ostringstream s;
      s.precision(3);
      s << "accelerometer not used for the dip fit: the field's vertical component scatters by "
        << dip.sigmaVertical << " " << options.unit << " (magnetometer noise " << magSigma << ")";
      why = s.str();
      return std::nullopt;
    }
  }
  const Eigen::Matrix3d rotation = dips[m - 1].rotation;

  std::vector<ModelCandidate> candidates(m);
  for (std::size_t i = 0; i < m; ++i) candidates[i].model = c.models[i];
  candidates[m - 1].trainRms = fit::dipResiduals(samples, options.accelerometer, dips[m - 1],
                                                 weights.empty() ? nullptr : &weights)
                                   .rms();
  std::size_t chosen = 0;
  if (m > 1 && c.folds && c.foldCount > 1) {
    std::vector<std::string> figures(m);
    for (std::size_t i = 0; i < m; ++i) {
      o.shape = shapeOf(c.models[i]);
      const bool richest = i + 1 == m;
      const HeldOut h = crossValidate(samples, options, o, richest ? dips[i].theta : c.starts[i],
                                      rotation, weights, c);
      candidates[i].heldOutRms = h.test.rms();
      candidates[i].trainRms = h.train.rms();
      figures[i] = "with the accelerometer's dip: held-out vertical " +
                   fixed(h.test.verticalRms(), 3) + ", horizontal " +
                   fixed(h.test.horizontalRms(), 3) + " " + options.unit;
      if (i < c.magnetometerOnly.size())
        figures[i] +=
            " (magnetometer-only held-out " + fixed(c.magnetometerOnly[i].heldOutRms, 3) + ")";
    }
    // The narrow-tilt rule of the magnetometer-only selection, now on the dip-constrained held-
    // out score: the richest model is kept unless a simpler one is more than 1 % better. A
    // simpler model's bias from soft iron it cannot express shows in heading far more than in
    // the residual (tilt30 seed 1: diag and full equal on held-out regions, heading 0.52 vs
    // 0.24 deg) and in no covariance, while the richer model's extra variance is in its own
    // predicted heading error; a model that extrapolates badly (x-io: full+dip 27 % worse
    // than sphere+dip) is still refused.
    std::vector<std::string> verdicts(m);
    chosen = m - 1;
    for (std::size_t i = 0; i + 1 < m; ++i)
      if (candidates[i].heldOutRms < 0.99 * candidates[chosen].heldOutRms) chosen = i;
    for (std::size_t i = 0; i < m; ++i) {
      if (i == chosen) continue;
      const double gain = 1.0 - candidates[i].heldOutRms / candidates[chosen].heldOutRms;
      verdicts[i] = "refused: held-out " + fixed(100 * std::abs(gain), 1) +
                    (gain < 0 ? " % worse than " : " % better than ") + toString(c.models[chosen]) +
                    (i < chosen ? " (a simpler model needs 1 % better)" : "");
    }
    verdicts[chosen] = "chosen";
    for (std::size_t i = 0; i < m; ++i) {
      candidates[i].note = verdicts[i] + "; " + figures[i];
    }
  } else {
    chosen = m - 1;
    candidates[chosen].note = "chosen: fitted jointly with the accelerometer's constant dip";
  }
  candidates[chosen].chosen = true;
  if (chosen + 1 != m) {
    o.shape = shapeOf(c.models[chosen]);
    o.startRotation = rotation;
    dips[chosen] = fit::fitWithDip(samples, options.accelerometer, c.starts[chosen], o);
  }
  FitResult r =
      resultOf(samples, options, c.models[chosen], fullOptions, dips[chosen], observability);
  r.candidates = std::move(candidates);
  return r;
}

}  // namespace magcal
