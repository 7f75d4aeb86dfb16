// fitCalibration(): one pipeline. Prepare what every candidate shares (fit_context.h), decide
// whether to fit robustly (robust_screen.h), fit the candidates (model_choice.h), choose one by
// its expected heading error, then summarise it with one verdict (fit_quality.h) that also
// judges the rejected samples and says "no recalibration needed" when the current calibration
// is kept.
#include "core/calibration/fit.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

#include "core/calibration/dip_calibration.h"
#include "core/calibration/field_uniformity.h"
#include "core/calibration/fit_context.h"
#include "core/calibration/fit_quality.h"
#include "core/calibration/model_choice.h"
#include "core/calibration/robust_screen.h"

namespace magcal {
namespace {

std::string fmt(double v, int precision) {
  char text[32];
  std::snprintf(text, sizeof text, "%.*f", precision, v);
  return text;
}

std::vector<FitModel> modelsToFit(const FitOptions& options) {
  if (options.model == FitModel::Keep) return {};
  if (options.model != FitModel::Auto) return {options.model};
  return {FitModel::Sphere, FitModel::Diagonal, FitModel::Full};
}

std::vector<Candidate> fitCandidates(const std::vector<Eigen::Vector3d>& samples,
                                     const FitOptions& options, const FitContext& context) {
  std::vector<Candidate> candidates;
  // Keep the current calibration: a candidate whenever the fit may choose, and the only one
  // when it is asked to judge the current calibration.
  if (options.model == FitModel::Auto || options.model == FitModel::Keep)
    candidates.push_back(keepCandidate(samples, options, context));
  for (FitModel model : modelsToFit(options)) {
    candidates.push_back(fitCandidate(samples, options, context, model, false));
    if (context.gyroPriors)
      candidates.push_back(fitCandidate(samples, options, context, model, true));
    if (options.cancelled && options.cancelled()) throw std::runtime_error("cancelled");
  }
  return candidates;
}

// The gyroscope's word on the choice (model_choice.h: confirmWithGyroscope), when the samples
// (or the stream they were picked from) carry gyroscope, accelerometer and time stamps and the
// residual rule had a choice to make. The stream's own outliers are not known: it is taken whole.
std::size_t withGyroscope(std::vector<Candidate>& candidates, std::size_t chosen,
                          const std::vector<Eigen::Vector3d>& samples, const FitOptions& options,
                          const std::vector<bool>* excluded) {
  if (candidates.size() < 2) return chosen;
  // The residual rule's choice corrects the gyroscope's large errors first (gyro_heading.h).
  const Calibration* bootstrap = &candidates[chosen].calibration;
  const auto& stream = options.motionStream;
  const auto check =
      stream ? GyroHeadingCheck::build(stream->mag, stream->gyroscope, stream->accelerometer,
                                       stream->time, nullptr, bootstrap)
             : GyroHeadingCheck::build(samples, options.gyroscope, options.accelerometer,
                                       options.time, excluded, bootstrap);
  return check ? confirmWithGyroscope(candidates, chosen, *check) : chosen;
}

// The current calibration as a "fit" that does not move: its information at that point tells
// the verdict what these samples determine.
FitResult summariseKeep(const std::vector<Eigen::Vector3d>& samples, const FitOptions& options,
                        const FitContext& context, const Candidate& keep,
                        const std::vector<bool>* excluded) {
  fit::RefineOptions ro = context.base;
  ro.shape = fit::Shape::Full;
  ro.maxIterations = 0;
  EllipsoidEstimate e;
  e.hardIron = keep.calibration.hardIron;
  e.softIron = keep.calibration.softIron;
  e.fieldStrength = keep.calibration.fieldStrength;
  const fit::Refined still = fit::refine(context.columns, fit::thetaFrom(e, ro.shape), ro);
  FitResult r =
      summarise(samples, options, FitModel::Keep, ro, still, context.observability, true, excluded);
  r.calibration = keep.calibration;
  r.iterations = 0;
  r.terminationReason = "current calibration kept";
  return r;
}

void judgeRejection(FitResult& r) {
  RejectionSummary& x = r.rejection;
  if (x.count == 0) return;
  const std::string what =
      fmt(100 * x.fraction, 1) + " % of the samples rejected as outliers (" +
      std::to_string(x.count) + ")" +
      (x.ranges.empty() ? "" : ": " + describeRanges(x.ranges, x.rangesInSeconds));
  if (x.fraction > x.failAbove)
    r.verdict.reasons.push_back("too many samples rejected: " + what + " (limit " +
                                fmt(100 * x.failAbove, 0) +
                                " %); redo the motion away from magnetic disturbances");
  else if (x.fraction > x.warnAbove)
    r.verdict.warnings.push_back(what + "; above " + fmt(100 * x.warnAbove, 0) +
                                 " %: consider redoing those parts of the motion");
  else
    r.verdict.warnings.push_back(what);
}

void judgeHeading(FitResult& r) {
  // A calibration exists to give heading: limits as in fit_quality.cpp, now on the total.
  constexpr double kFailDeg = 2.0, kWarnDeg = 1.0;
  const double noise = r.heading.noiseDeg, total = r.heading.totalDeg;
  for (const auto& reason : r.verdict.reasons)
    if (reason.rfind("heading not determined", 0) == 0) return;  // said by summarise()
  if (total > kFailDeg && noise <= kFailDeg)
    r.verdict.reasons.push_back(
        "heading not determined by these samples: predicted heading error " + fmt(total, 2) +
        " deg (1 sigma with coverage and model error, limit 2.0 deg); turn the unit through more "
        "orientations");
  else if (total > kWarnDeg && noise <= kWarnDeg)
    r.verdict.warnings.push_back("predicted heading error " + fmt(total, 2) +
                                 " deg (1 sigma with coverage and model error)");
}

void writeSummary(FitResult& r) {
  r.verdict.pass = r.verdict.reasons.empty();
  if (!r.verdict.pass)
    r.verdict.summary = "FAIL";
  else if (r.model == FitModel::Keep)
    r.verdict.summary = "PASS: no recalibration needed (keep the current calibration)";
  else
    r.verdict.summary = "PASS";
}

// The samples `rejected` leaves, with their per-sample columns.
std::pair<std::vector<Eigen::Vector3d>, FitOptions> inliersOf(
    const std::vector<Eigen::Vector3d>& samples, const FitOptions& options,
    const std::vector<bool>& rejected) {
  std::pair<std::vector<Eigen::Vector3d>, FitOptions> out{{}, options};
  FitOptions& o = out.second;
  o.accelerometer.clear();
  o.gyroscope.clear();
  o.time.clear();
  for (std::size_t i = 0; i < samples.size(); ++i) {
    if (rejected[i]) continue;
    out.first.push_back(samples[i]);
    if (options.accelerometer.size() == samples.size())
      o.accelerometer.push_back(options.accelerometer[i]);
    if (options.gyroscope.size() == samples.size()) o.gyroscope.push_back(options.gyroscope[i]);
    if (options.time.size() == samples.size()) o.time.push_back(options.time[i]);
  }
  return out;
}

// The joint dip fit weighs samples itself; robust, it is refitted on the inliers of the
// anchored choice (plain, so the inner fit rejects nothing more), and the rejection is
// reported against the full recording. Nothing when nothing (or too much) is rejected.
std::optional<FitResult> dipFitOnInliers(const std::vector<Eigen::Vector3d>& samples,
                                         const FitOptions& options, const Calibration& anchored,
                                         RejectionSummary rejection) {
  const Rejection rej = rejectedSamples(samples, anchored, options.time);
  if (rej.count == 0 || rej.fraction > rejection.failAbove) return std::nullopt;
  auto [inliers, inner] = inliersOf(samples, options, rej.rejected);
  inner.robust = false;
  FitResult r = fitCalibration(inliers, inner);
  rejection.count = rej.count;
  rejection.fraction = rej.fraction;
  rejection.ranges = rej.ranges;
  rejection.rangesInSeconds = options.time.size() == samples.size();
  r.rejection = rejection;
  judgeRejection(r);
  writeSummary(r);
  return r;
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
    case FitModel::Keep:
      return "keep";
  }
  return "auto";
}

FitModel fitModelFromString(const std::string& text) {
  if (text == "sphere") return FitModel::Sphere;
  if (text == "diag" || text == "diagonal") return FitModel::Diagonal;
  if (text == "full") return FitModel::Full;
  if (text == "auto") return FitModel::Auto;
  if (text == "keep") return FitModel::Keep;
  throw std::invalid_argument("unknown fit model '" + text +
                              "' (expected auto, sphere, diag, full or keep)");
}

FitResult fitCalibration(const std::vector<Eigen::Vector3d>& samples, const FitOptions& options) {
  validateFitInput(samples, options);
  FitContext context = prepareFit(samples, options);
  if (options.cancelled && options.cancelled()) throw std::runtime_error("cancelled");

  // Robust by default: heavy tails in the algebraic fit's residuals switch the M-estimator on,
  // in the joint dip fit (narrow tilt with an accelerometer) too: its own mild Cauchy loss
  // alone left 5 % gross outliers at 3x the clean heading error (tilt30, 10 seeds: 0.553 deg
  // against 0.187, 7/10 PASS).
  const Observability& obs = context.observability;
  const auto wantsDipFit = [&] {
    return obs.narrow() && !obs.planar() && !options.accelerometer.empty() &&
           options.model != FitModel::Keep;
  };
  bool dipFit = wantsDipFit();
  const TailScreen tails = screenTails(samples, context.full);
  const bool robust = options.robust.value_or(tails.heavy);
  context.base.robust = robust;
  RejectionSummary rejection;
  rejection.robust = robust;
  rejection.tailFraction = tails.outlierFraction;
  rejection.robustWhy =
      options.robust ? (*options.robust ? "asked (--robust)" : "off (--no-robust)")
      : tails.heavy
          ? fmt(100 * tails.outlierFraction, 1) + " % of the first fit's residuals beyond 5 sigma"
          : "not needed";

  std::vector<Candidate> candidates = fitCandidates(samples, options, context);
  HeadingProbe heading = headingProbe(samples, options, context);
  Choice choice =
      chooseCandidate(candidates, heading, context.observability.narrow(), context.gapsPercent);
  std::optional<std::vector<bool>> excludedFromChoice;
  if (robust && !candidates[choice.chosen].keep()) {
    // Samples the robust fit rejects (outliers, transient windows) are left out of a second
    // pass, so they shape neither the fit nor the choice.
    const Rejection first =
        rejectedSamples(samples, candidates[choice.chosen].calibration, options.time);
    if (first.count > 0 && first.fraction <= rejection.failAbove) {
      context = prepareFit(samples, options, &first.rejected);
      context.base.robust = robust;
      candidates = fitCandidates(samples, options, context);
      heading = headingProbe(samples, options, context);
      choice =
          chooseCandidate(candidates, heading, context.observability.narrow(), context.gapsPercent);
      dipFit = wantsDipFit();  // the inliers may show the narrow tilt the outliers hid
      excludedFromChoice = first.rejected;
    }
  }
  // The joint dip fit (narrow tilt with accelerometer) makes its own choice below.
  if (!dipFit)
    choice.chosen = withGyroscope(candidates, choice.chosen, samples, options,
                                  excludedFromChoice ? &*excludedFromChoice : nullptr);
  if (dipFit && robust && !candidates[choice.chosen].keep())
    if (auto r =
            dipFitOnInliers(samples, options, candidates[choice.chosen].calibration, rejection))
      return *r;
  const std::size_t chosen = choice.chosen;
  const Candidate& c = candidates[chosen];

  // Narrow tilt with an accelerometer: the joint fit with the constant dip replaces the
  // anchored magnetometer-only one (dip_calibration.h).
  std::string dipNote;
  if (dipFit) {
    DipCandidates dc;
    std::vector<ModelCandidate> rows;
    const Candidate* richest = nullptr;
    for (const auto& x : candidates)
      if (!x.keep() && !x.gyroscopePrior) {
        dc.models.push_back(x.model);
        dc.starts.push_back(x.refined.theta);
        richest = &x;
      }
    dc.magnetometerOnly = reportRows(candidates, chosen);
    dc.folds = &context.folds;
    FitOptions dipOptions = options;
    dipOptions.robust = robust;  // the screen's decision, not only the flag
    dc.foldCount = kFitFolds;
    if (richest)
      if (auto dip = fitNarrowWithDip(samples, dipOptions, richest->options, richest->refined, dc,
                                      obs, dipNote)) {
        if (!context.gyro.note.empty()) dip->verdict.warnings.push_back(context.gyro.note);
        dip->heading.noiseDeg = dip->heading.totalDeg = dip->predictedHeadingErrorDeg;
        dip->rejection = rejection;
        judgeFieldUniformity(*dip, samples, options, nullptr);
        writeSummary(*dip);
        return *dip;
      }
  }

  if (rejection.robust) {
    const Rejection rej = rejectedSamples(samples, c.calibration, options.time);
    rejection.count = rej.count;
    rejection.fraction = rej.fraction;
    rejection.ranges = rej.ranges;
    rejection.rangesInSeconds = options.time.size() == samples.size();
    context.rejected = rej.rejected;
  }
  const std::vector<bool>* excluded = context.rejected.empty() ? nullptr : &context.rejected;
  FitResult result =
      c.keep() ? summariseKeep(samples, options, context, c, excluded)
               : summarise(samples, options, c.model, c.options, c.refined, obs, true, excluded);
  result.candidates = reportRows(candidates, chosen);
  result.rejection = rejection;
  // Predicted heading error with its coverage and model parts (model_choice.h). The kept
  // calibration estimates nothing; what the data leave open about it is its difference to the
  // reference model or that model's own sigma, whichever is larger.
  HeadingUncertainty& h = result.heading;
  if (c.keep()) {
    if (choice.reference < candidates.size()) {
      const Candidate& ref = candidates[choice.reference];
      h.modelDeg = std::max(heading(c.calibration, ref.calibration), ref.sigmaDeg());
    }
  } else {
    h.noiseDeg = c.noiseSigmaDeg;
    h.coverageDeg = c.coverageSigmaDeg;
    h.modelDeg = chosen == choice.reference
                     ? referenceModelErrorDeg(candidates, chosen, heading, context.gapsPercent)
                     : c.biasDeg;
  }
  h.totalDeg =
      std::sqrt(h.noiseDeg * h.noiseDeg + h.coverageDeg * h.coverageDeg + h.modelDeg * h.modelDeg);
  result.predictedHeadingErrorDeg = h.totalDeg;
  judgeHeading(result);
  judgeRejection(result);
  judgeFieldUniformity(result, samples, options, excluded);
  if (!context.gyro.note.empty()) result.verdict.warnings.push_back(context.gyro.note);
  if (!dipNote.empty()) result.verdict.warnings.push_back(dipNote);
  writeSummary(result);
  return result;
}

}  // namespace magcal
