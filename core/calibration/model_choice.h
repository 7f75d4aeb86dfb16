#pragma once
// The candidates of fitCalibration() and the one rule that chooses among them.
//
// Candidates: keep the current calibration; sphere, diag and full, each also with the
// gyroscope's centre prior when the gyroscope determined one. Every fitted candidate carries
// its held-out residual (direction-region cross-validation) and the 1-sigma of its level
// heading from noise (covariance) and coverage (jackknife over the held-out folds: how much
// heading moves when a fifth of the directions is left out).
//
// Rule (heading is what the calibration is for): the reference is the magnetometer-only model
// with the lowest held-out residual (a richer one must be 1 % lower, or lower consistently over
// the folds: kFoldGainSignificance). Against it every
// candidate's heading bias is estimated as the part of its heading difference to the
// reference that the reference's own uncertainty does not explain, bias^2 = max(0, D^2 -
// max(0, s_ref^2 - s^2)) (nested fits on the same data: the difference has the variance
// s_ref^2 - s^2). The candidate with the smallest expected heading error sqrt(s^2 + bias^2)
// is chosen, the simpler one on a tie, so "keep" (s = 0) wins unless the data show a heading
// change beyond the new calibration's uncertainty. The same rule with or without IMU columns:
// they only add candidates (gyroscope) or tighten a candidate's sigma.
#include <Eigen/Core>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/calibration/fit.h"
#include "core/calibration/fit_context.h"
#include "core/calibration/geometric_fit.h"
#include "core/calibration/gyro_heading.h"

namespace magcal {

/// A richer model becomes the reference only when its held-out residual is this much lower.
/// Inherited from the earlier sphere-first rule (1 %), not re-measured here; on the BROAD clean
/// trials the full model's held-out gain over the sphere is 2.7-13 % (01: 2.7 %, 03: 13 %).
constexpr double kReferenceGain = 0.01;
/// With more than this MotionCal gaps figure (MotionCal wants < 15 %) a richer model
/// extrapolates into directions it has not seen, and the held-out folds (regions) hold few of
/// those: the gain needed to become the reference is then kSparseReferenceGain. Chosen in the
/// first session on BROAD 32 (gaps 55 %, full 4 % lower held-out but 1.23x against the
/// sphere's 1.11x); held out: 33 (47 %), 34 (39 %), 06 (42 %).
constexpr double kSparseGapsPercent = 40.0;
constexpr double kSparseReferenceGain = 0.10;

/// A richer model also becomes the reference (not on sparse coverage or narrow tilt) when its
/// held-out gain is below kReferenceGain but consistent over the folds: the mean of the paired
/// per-fold differences of the held-out mean squared residual exceeds this many standard errors
/// (the one-sided 95 % quantile of Student's t with kFitFolds - 1 = 4 degrees of freedom; a
/// textbook figure, not fitted). The fixed 1 % ignores how precisely the folds measure a gain.
/// Measured t (richer vs reference, BROAD, where the gain is below 1 %): 34 magnetometer only
/// diag vs sphere 3.36 (gain 0.55 %: diag becomes the reference, 0.927x -> 0.913x); every other
/// case 1.92 at most (34 with IMU full+gyro 1.92, 28 1.17, 33 1.19/0.51, 34 control 1.75).
/// Motivated by 34, so BROAD 34 does not test it independently; the constant itself was not
/// chosen on any trial.
constexpr double kFoldGainSignificance = 2.132;

/// The jackknife responds to noise too: on simulated full spheres (tumble, N = 1000, 0.5 uT,
/// where the covariance is honest: hard-iron z RMS 0.86) its variance is about 2.0x the
/// covariance's heading variance (0.143 vs 0.099 deg on seed 1; with the ratio, 40 seeds of the
/// full fit predict 0.094 deg for an actual 0.095). Only the excess counts as
/// coverage error: coverage^2 = max(0, jackknife^2 - kJackknifeNoiseRatio * noise^2).
constexpr double kJackknifeNoiseRatio = 2.0;

struct Candidate {
  FitModel model = FitModel::Keep;
  bool gyroscopePrior = false;
  fit::RefineOptions options;
  fit::Refined refined;
  Calibration calibration;
  double heldOutRms = 0.0, trainRms = 0.0;
  std::vector<double> heldOutFoldMse;  ///< per cross-validation fold (fit::CrossValidation)
  double noiseSigmaDeg = 0.0, coverageSigmaDeg = 0.0;
  double biasDeg = 0.0, expectedErrorDeg = 0.0, changeDeg = 0.0;
  std::optional<GyroHeadingScore>
      gyroHeading;  ///< with gyroscope and accelerometer (gyro_heading.h)
  double gyroHeadingT =
      0.0;  ///< paired t against the residual rule's choice (> 0: more consistent)
  std::string note;
  [[nodiscard]] double sigmaDeg() const;
  [[nodiscard]] bool keep() const { return model == FitModel::Keep; }
};

/// The current calibration (options.current, else identity with R = mean |m|), judged by the
/// same residual; it estimates nothing, so its sigma is 0.
Candidate keepCandidate(const std::vector<Eigen::Vector3d>& samples, const FitOptions& options,
                        const FitContext& context);

/// One fitted model, with its cross-validation and heading sigmas.
Candidate fitCandidate(const std::vector<Eigen::Vector3d>& samples, const FitOptions& options,
                       const FitContext& context, FitModel model, bool gyroscopePrior);

/// RMS heading difference (deg) of two calibrations over the recorded attitudes
/// (recordedHeadingDifferenceDeg: with the accelerometer exact, without isotropic).
using HeadingProbe = std::function<double(const Calibration&, const Calibration&)>;
HeadingProbe headingProbe(const std::vector<Eigen::Vector3d>& samples, const FitOptions& options,
                          const FitContext& context);

struct Choice {
  std::size_t chosen = 0;
  std::size_t reference = 0;  ///< == candidates.size() when no model was fitted
};
/// Fills bias, expected error, change and every note. `narrowTilt`: the reference is the
/// richest (prior-held) model unless a simpler one is kReferenceGain better on held-out data,
/// since there the simpler models' soft-iron bias shows in heading far more than in the
/// residual (tilt30 seed 1: diag and full equal on held-out data, heading 0.52 vs 0.24 deg).
Choice chooseCandidate(std::vector<Candidate>& candidates, const HeadingProbe& heading,
                       bool narrowTilt, double gapsPercent);

/// The gyroscope's word on the choice (with gyroscope, accelerometer and time stamps): the
/// residual rule's choice gives way to the candidate most consistent with the gyroscope among
/// those more consistent than it by kGyroHeadingSignificance (keep included). Where the
/// gyroscope cannot tell them apart the residual rule's choice stands: it sees heading only
/// through the ellipsoid, the gyroscope sees it directly but with its own noise. (A stricter
/// variant, keep unless the gyroscope shows the new calibration better, chose keep on BROAD 04
/// with IMU, 1.933 deg against its goal 1.897, and kept a worse current calibration on 1 of 40
/// simulated seeds, DISABLED_KeepOrRefitFamily; not adopted.) Fills every candidate's
/// gyroHeading and adds to the notes; returns the chosen index.
std::size_t confirmWithGyroscope(std::vector<Candidate>& candidates, std::size_t chosen,
                                 const GyroHeadingCheck& check);

/// Model error of a chosen candidate that is its own reference (its bias against itself is 0 by
/// construction): the heading difference to the next richer fitted model (same gyroscope
/// prior) beyond what that model's extra uncertainty explains, sqrt(max(0, D^2 - max(0,
/// s_rich^2 - s^2))), the same nested-fit argument as the bias. 0 when nothing richer was
/// fitted (the richest model, a forced model) and on sparse data (gaps > kSparseGapsPercent),
/// where the richer fits extrapolate into unseen directions and their difference says more
/// about them than about the reference (BROAD 33 with IMU: diag+gyro 1.86 deg away from
/// sphere+gyro, whose actual change is 0.43 deg). No new constant; the term was added after
/// seeing the BROAD magnet trials' coverage (sphere chosen, sigma 0.17-0.29 deg, actual change
/// 0.32-0.64 deg), so BROAD does not test it independently.
double referenceModelErrorDeg(const std::vector<Candidate>& candidates, std::size_t chosen,
                              const HeadingProbe& heading, double gapsPercent);

/// The report rows (ModelCandidate) of the candidates.
std::vector<ModelCandidate> reportRows(const std::vector<Candidate>& candidates,
                                       std::size_t chosen);

}  // namespace magcal
