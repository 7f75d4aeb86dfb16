#include "ui/wizard/magnetometer_validation.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/calibration/fit_quality.h"

namespace magcal::ui {
namespace {

constexpr double kDeg = 180.0 / 3.14159265358979323846;

std::string fixed(double v, int digits = 2) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(digits);
  s << v;
  return s.str();
}

// std / mean of the magnitudes, %.
double spreadPercent(const std::vector<double>& magnitudes, double about) {
  double ss = 0;
  for (double m : magnitudes) ss += (m - about) * (m - about);
  return 100.0 * std::sqrt(ss / magnitudes.size()) / about;
}

double mean(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return s / v.size();
}

}  // namespace

FitOptions wizardFitOptions(double expectedFieldUt, double expectedDipDeg,
                            const std::vector<Eigen::Vector3d>& acc,
                            const std::optional<FitOptions::MotionStream>& stream) {
  FitOptions options;
  options.model = FitModel::Auto;
  options.expectedFieldStrength = expectedFieldUt;
  options.expectedDipDeg = expectedDipDeg;
  const bool haveAcc = !acc.empty() && std::all_of(acc.begin(), acc.end(),
                                                   [](const auto& a) { return a.allFinite(); });
  if (haveAcc) options.accelerometer = acc;
  options.motionStream = stream;
  return options;
}

MagnetometerValidation validateOnHeldOutSamples(const std::vector<Eigen::Vector3d>& raw,
                                                const std::vector<Eigen::Vector3d>& acc,
                                                const FitResult& allFit, const FitOptions& options,
                                                const MagnetometerValidationLimits& limits) {
  MagnetometerValidation v;
  // Interleaved: accepted samples are spaced over the sphere in the order they came, so every
  // 5th one leaves held-out samples all over the covered sphere.
  std::vector<Eigen::Vector3d> train, trainAcc, heldOut;
  const bool haveAcc = options.accelerometer.size() == raw.size() && acc.size() == raw.size();
  for (std::size_t i = 0; i < raw.size(); ++i) {
    if (int(i % std::size_t(limits.holdOutEvery)) == limits.holdOutEvery - 1) {
      heldOut.push_back(raw[i]);
    } else {
      train.push_back(raw[i]);
      if (haveAcc) trainAcc.push_back(acc[i]);
    }
  }
  v.trainCount = train.size();
  v.heldOutCount = heldOut.size();
  FitOptions trainOptions = options;
  trainOptions.accelerometer = trainAcc;
  v.trainFit = fitCalibration(train, trainOptions);
  const Calibration& cal = v.trainFit.calibration;
  v.trainResidualRms = v.trainFit.residualRms;

  std::vector<double> before, after;
  double ss = 0;
  for (const auto& m : heldOut) {
    before.push_back(m.norm());
    after.push_back(cal.apply(m).norm());
    ss += (after.back() - cal.fieldStrength) * (after.back() - cal.fieldStrength);
  }
  const double n = double(std::max<std::size_t>(heldOut.size(), 1));
  v.heldOutResidualRms = std::sqrt(ss / n);
  v.heldOutResidualPercent = 100.0 * v.heldOutResidualRms / cal.fieldStrength;
  if (!heldOut.empty()) {
    v.spreadBeforePercent = spreadPercent(before, mean(before));
    v.spreadAfterPercent = spreadPercent(after, cal.fieldStrength);
  }

  const double dip = options.expectedDipDeg.value_or(0.0);
  v.headingBeforeDeg = headingDifferenceDeg(Calibration{}, cal, dip);
  v.headingAfterDeg = v.trainFit.predictedHeadingErrorDeg;
  v.headingAfterUncertaintyDeg = headingDifferenceDeg(allFit.calibration, cal, dip);
  // A radial residual stands for the field error in any one direction (isotropic noise); across
  // the horizontal field it turns heading by residual / H.
  const double horizontal = cal.fieldStrength * std::cos(dip / kDeg);
  v.readingHeadingDeg = std::atan2(v.heldOutResidualRms, horizontal) * kDeg;
  v.readingHeadingSigmaDeg = v.readingHeadingDeg / std::sqrt(2.0 * n);
  v.coverage = allFit.coverage;

  if (v.heldOutResidualPercent > limits.residualLimitPercent)
    v.failures.push_back("held-out residual " + fixed(v.heldOutResidualPercent) +
                         " % of the radius (limit " + fixed(limits.residualLimitPercent, 1) +
                         " %)");
  if (v.trainResidualRms > 0 && v.heldOutResidualRms > limits.overfitRatio * v.trainResidualRms)
    v.failures.push_back("held-out residual " + fixed(v.heldOutResidualRms, 3) + " uT is " +
                         fixed(v.heldOutResidualRms / v.trainResidualRms) +
                         " times the training residual (limit " + fixed(limits.overfitRatio, 1) +
                         "): the fit follows its own samples");
  if (v.coverage.gapsPercent > limits.gapsLimitPercent)
    v.failures.push_back("coverage gaps " + fixed(v.coverage.gapsPercent, 1) + " % (limit " +
                         fixed(limits.gapsLimitPercent, 0) + " %)");
  if (v.headingAfterDeg > limits.headingLimitDeg)
    v.failures.push_back("predicted heading error " + fixed(v.headingAfterDeg) +
                         " deg (1 sigma, limit " + fixed(limits.headingLimitDeg) + " deg)");
  if (heldOut.size() < 10) v.failures.push_back("fewer than 10 held-out samples");
  v.pass = v.failures.empty();
  return v;
}

}  // namespace magcal::ui
