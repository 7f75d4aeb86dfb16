#include "core/calibration/model_choice.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/calibration/fit_quality.h"

namespace magcal {
namespace {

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

// The applied calibration of theta: det W = 1, R the overall scale (as summarise()).
Calibration calibrationOf(const fit::Theta& theta, fit::Shape shape, const std::string& unit) {
  const Eigen::Matrix3d w0 = fit::softIronOf(theta, shape);
  const double c = 1.0 / std::cbrt(w0.determinant());
  Calibration cal;
  cal.hardIron = theta.head<3>();
  cal.softIron = c * w0;
  cal.fieldStrength = c * theta(3);
  cal.unit = unit;
  return cal;
}

// Jackknife over the K direction-region folds: var = (K - 1)/K sum_k d_k^2, d_k the RMS
// level-heading difference between the fit without fold k and the fit on all of them.
double jackknifeHeadingDeg(const std::vector<fit::Theta>& leaveFoldOut, fit::Shape shape,
                           const Calibration& all, const HeadingProbe& probe) {
  if (leaveFoldOut.size() < 2) return 0.0;
  double ss = 0;
  for (const auto& theta : leaveFoldOut) {
    const double d = probe(calibrationOf(theta, shape, all.unit), all);
    ss += d * d;
  }
  const double k = static_cast<double>(leaveFoldOut.size());
  return std::sqrt((k - 1) / k * ss);
}

std::string fmt(double v, int precision = 3) {
  char text[32];
  std::snprintf(text, sizeof text, "%.*f", precision, v);
  return text;
}

std::string nameOf(const Candidate& c) {
  return c.keep() ? "keep" : toString(c.model) + (c.gyroscopePrior ? "+gyro" : "");
}

// Whether `rich` beats `simple` on held-out data by more than chance: the mean of the paired
// per-fold differences of the held-out mean squared residual exceeds kFoldGainSignificance
// standard errors of that mean (same folds for both models, so fold difficulty cancels).
bool consistentlyBetter(const Candidate& rich, const Candidate& simple) {
  const std::size_t k = rich.heldOutFoldMse.size();
  if (k < 2 || simple.heldOutFoldMse.size() != k) return false;
  double s = 0, s2 = 0;
  for (std::size_t i = 0; i < k; ++i) {
    const double d = simple.heldOutFoldMse[i] - rich.heldOutFoldMse[i];
    s += d;
    s2 += d * d;
  }
  const double n = static_cast<double>(k);
  const double mean = s / n;
  const double se = std::sqrt(std::max(0.0, (s2 - n * mean * mean) / (n - 1)) / n);
  return mean > kFoldGainSignificance * se;
}

}  // namespace

double Candidate::sigmaDeg() const { return std::hypot(noiseSigmaDeg, coverageSigmaDeg); }

Candidate keepCandidate(const std::vector<Eigen::Vector3d>& samples, const FitOptions& options,
                        const FitContext& context) {
  Candidate c;
  c.model = FitModel::Keep;
  c.calibration = options.current.value_or(Calibration{});
  c.calibration.unit = options.unit;
  const bool identity = !options.current.has_value();
  double sum = 0, sumW = 0;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const double w = context.weights.empty() ? 1.0 : context.weights[i];
    sum += w * c.calibration.apply(samples[i]).norm();
    sumW += w;
  }
  if (identity) c.calibration.fieldStrength = sum / sumW;
  double ss = 0;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const double w = context.weights.empty() ? 1.0 : context.weights[i];
    const double r = c.calibration.apply(samples[i]).norm() - c.calibration.fieldStrength;
    ss += w * r * r;
  }
  // Nothing is estimated from held-out directions (R does not change heading).
  c.heldOutRms = c.trainRms = std::sqrt(ss / sumW);
  return c;
}

Candidate fitCandidate(const std::vector<Eigen::Vector3d>& samples, const FitOptions& options,
                       const FitContext& context, FitModel model, bool gyroscopePrior) {
  Candidate c;
  c.model = model;
  c.gyroscopePrior = gyroscopePrior;
  fit::RefineOptions& ro = c.options;
  ro = context.base;
  ro.shape = shapeOf(model);
  ro.folds = &context.folds;
  ro.foldCount = kFitFolds;
  if (gyroscopePrior && context.gyroPriors) {
    ro.priors.mean.head<3>() = context.gyroPriors->mean.head<3>();
    ro.priors.sigma.head<3>() = context.gyroPriors->sigma.head<3>();
    if (ro.reportedPriors) {
      ro.reportedPriors->mean.head<3>() = ro.priors.mean.head<3>();
      ro.reportedPriors->sigma.head<3>() = ro.priors.sigma.head<3>();
    }
  }
  const EllipsoidEstimate& start = startOf(context, model);
  c.refined = fit::refine(context.columns, fit::thetaFrom(start, ro.shape), ro);
  const fit::CrossValidation cv = fit::crossValidate(context.columns, c.refined, ro);
  c.heldOutRms = cv.heldOutRms;
  c.heldOutFoldMse = cv.heldOutFoldMse;
  c.trainRms = cv.trainRms;
  const FitResult s =
      summarise(samples, options, model, ro, c.refined, context.observability, false);
  c.calibration = s.calibration;
  c.noiseSigmaDeg = s.predictedHeadingErrorDeg;
  const double jackknife = jackknifeHeadingDeg(cv.leaveFoldOut, ro.shape, c.calibration,
                                               headingProbe(samples, options, context));
  c.coverageSigmaDeg = std::sqrt(std::max(
      0.0, jackknife * jackknife - kJackknifeNoiseRatio * c.noiseSigmaDeg * c.noiseSigmaDeg));
  return c;
}

HeadingProbe headingProbe(const std::vector<Eigen::Vector3d>& samples, const FitOptions& options,
                          const FitContext& context) {
  const double dip = options.expectedDipDeg.value_or(60.0);
  return [&samples, &options, &context, dip](const Calibration& a, const Calibration& b) {
    return recordedHeadingDifferenceDeg(a, b, samples, context.weights, options.accelerometer, dip);
  };
}

Choice chooseCandidate(std::vector<Candidate>& candidates, const HeadingProbe& heading,
                       bool narrowTilt, double gapsPercent) {
  const double gain = gapsPercent > kSparseGapsPercent ? kSparseReferenceGain : kReferenceGain;
  // Reference: the magnetometer-only fit with the lowest held-out residual, simplest first
  // (on narrow tilt richest first).
  std::size_t ref = candidates.size();
  // With a gyroscope centre the reference comes from the gyroscope-informed fits: that centre
  // is independent of coverage and shape, the bias a magnetometer-only reference would carry.
  bool gyro = false;
  for (const auto& c : candidates) gyro = gyro || c.gyroscopePrior;
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < candidates.size(); ++i)
    if (!candidates[i].keep() && candidates[i].gyroscopePrior == gyro) order.push_back(i);
  if (narrowTilt) std::reverse(order.begin(), order.end());
  const bool sparse = gapsPercent > kSparseGapsPercent;
  for (std::size_t i : order) {
    if (ref == candidates.size() ||
        candidates[i].heldOutRms < (1.0 - gain) * candidates[ref].heldOutRms ||
        (!sparse && !narrowTilt && candidates[i].model > candidates[ref].model &&
         candidates[i].heldOutRms < candidates[ref].heldOutRms &&
         consistentlyBetter(candidates[i], candidates[ref])))
      ref = i;
  }
  std::size_t keep = candidates.size();
  for (std::size_t i = 0; i < candidates.size(); ++i)
    if (candidates[i].keep()) keep = i;
  if (ref == candidates.size()) return {keep == candidates.size() ? 0 : keep, ref};
  const Candidate& r = candidates[ref];
  const double sRef2 = r.sigmaDeg() * r.sigmaDeg();
  std::size_t chosen = 0;
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    Candidate& c = candidates[i];
    const double s2 = c.sigmaDeg() * c.sigmaDeg();
    // Narrow tilt: only the reference (prior-held) and keep compete (see the header).
    const bool competes = !narrowTilt || i == ref || c.keep();
    const double d = i == ref ? 0.0 : heading(c.calibration, r.calibration);
    c.biasDeg = std::sqrt(std::max(0.0, d * d - std::max(0.0, sRef2 - s2)));
    c.expectedErrorDeg = std::sqrt(s2 + c.biasDeg * c.biasDeg);
    if (keep < candidates.size())
      c.changeDeg = heading(c.calibration, candidates[keep].calibration);
    if (competes && c.expectedErrorDeg < candidates[chosen].expectedErrorDeg) chosen = i;
  }
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    Candidate& c = candidates[i];
    std::string why = "expected heading error " + fmt(c.expectedErrorDeg) + " deg (sigma " +
                      fmt(c.sigmaDeg()) + ", bias " + fmt(c.biasDeg) + " against " + nameOf(r) +
                      ")";
    if (i == ref) why += "; reference: lowest held-out residual";
    c.note = (i == chosen ? "chosen: " : "refused: ") + why;
  }
  return {chosen, ref};
}

std::size_t confirmWithGyroscope(std::vector<Candidate>& candidates, std::size_t chosen,
                                 const GyroHeadingCheck& check) {
  for (auto& c : candidates) c.gyroHeading = check.score(c.calibration);
  const auto t = [&](std::size_t better, std::size_t than) {
    return gyroHeadingT(*candidates[better].gyroHeading, *candidates[than].gyroHeading);
  };
  const std::size_t residualChoice = chosen;
  std::size_t best = chosen;
  for (std::size_t i = 0; i < candidates.size(); ++i)
    if (t(i, residualChoice) > kGyroHeadingSignificance &&
        (best == residualChoice ||
         candidates[i].gyroHeading->rmsDeg < candidates[best].gyroHeading->rmsDeg))
      best = i;
  chosen = best;
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    Candidate& c = candidates[i];
    std::string why = "; gyroscope heading " + fmt(c.gyroHeading->rmsDeg, 2) + " deg";
    if (i != residualChoice) {
      const double ti = c.gyroHeadingT = t(i, residualChoice);
      why += " (" + fmt(std::abs(ti), 1) + " sigma " + (ti >= 0 ? "more" : "less") +
             " consistent than " + nameOf(candidates[residualChoice]) + ")";
    }
    if (i == chosen && i != residualChoice) why += ": the gyroscope's choice";
    if (i == residualChoice && i != chosen) why += ": overruled by the gyroscope";
    if (i == chosen && c.note.rfind("refused: ", 0) == 0)
      c.note.replace(0, 9, "chosen: ");
    else if (i != chosen && c.note.rfind("chosen: ", 0) == 0)
      c.note.replace(0, 8, "refused: ");
    c.note += why;
  }
  return chosen;
}

double referenceModelErrorDeg(const std::vector<Candidate>& candidates, std::size_t chosen,
                              const HeadingProbe& heading, double gapsPercent) {
  const Candidate& c = candidates[chosen];
  if (c.keep() || gapsPercent > kSparseGapsPercent) return 0.0;
  const Candidate* richer = nullptr;
  for (const auto& x : candidates)
    if (!x.keep() && x.gyroscopePrior == c.gyroscopePrior && x.model > c.model &&
        (!richer || x.model < richer->model))
      richer = &x;
  if (!richer) return 0.0;
  const double d = heading(richer->calibration, c.calibration);
  const double extra =
      std::max(0.0, richer->sigmaDeg() * richer->sigmaDeg() - c.sigmaDeg() * c.sigmaDeg());
  return std::sqrt(std::max(0.0, d * d - extra));
}

std::vector<ModelCandidate> reportRows(const std::vector<Candidate>& candidates,
                                       std::size_t chosen) {
  std::vector<ModelCandidate> rows;
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    const Candidate& c = candidates[i];
    ModelCandidate m;
    m.model = c.model;
    m.heldOutRms = c.heldOutRms;
    m.trainRms = c.trainRms;
    m.chosen = i == chosen;
    m.note = c.note;
    m.gyroscopePrior = c.gyroscopePrior;
    m.headingChangeDeg = c.changeDeg;
    m.headingSigmaDeg = c.sigmaDeg();
    m.headingBiasDeg = c.biasDeg;
    m.expectedHeadingErrorDeg = c.expectedErrorDeg;
    if (c.gyroHeading) {
      m.gyroHeadingRmsDeg = c.gyroHeading->rmsDeg;
      m.gyroHeadingT = c.gyroHeadingT;
    }
    rows.push_back(m);
  }
  return rows;
}

}  // namespace magcal
