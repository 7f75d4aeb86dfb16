#include "core/heading/robust_attitude_filter.h"

#include <algorithm>
#include <cmath>

#include "core/heading/angles.h"
#include "core/heading/attitude_steps.h"

namespace magcal::heading {
namespace {

// A time step longer than this many nominal periods is a dropout: the rate during it is unknown,
// so one nominal step is integrated instead of stretching the last rate over the gap.
constexpr double kMaxStepPeriods = 10.0;

}  // namespace

double AttitudeEstimate::headingDeg() const { return heading::headingDeg(bodyToNed); }
Tilt AttitudeEstimate::tilt() const { return tiltOf(bodyToNed); }

RobustAttitudeFilter::RobustAttitudeFilter(double periodS, RobustAttitudeOptions options)
    : opt_(options),
      periodS_(periodS > 0 && std::isfinite(periodS) ? periodS : 0.01),
      accLp_(options.tauAccS, periodS_),
      rest_(options, periodS_),
      bias_(options, periodS_),
      magDetector_(options, periodS_),
      speed_(options.forwardSpeed, periodS_),
      magGain_(options, periodS_) {}

double RobustAttitudeFilter::stepOf(double t) {
  double dt = periodS_;
  if (lastT_ && std::isfinite(t)) {
    const double d = t - *lastT_;
    if (d > 0 && d <= kMaxStepPeriods * periodS_) dt = d;
  }
  if (std::isfinite(t)) lastT_ = t;
  return dt;
}

AttitudeEstimate RobustAttitudeFilter::update(const ImuSample& s) {
  const double dt = stepOf(s.t);
  if (s.gyr.allFinite()) {
    rest_.updateGyro(s.gyr);
    const Eigen::Vector3d rate = s.gyr - bias_.bias();
    const Eigen::Vector3d start = opt_.twoSampleIntegration ? lastRate_.value_or(rate) : rate;
    gyrQuat_ = (gyrQuat_ * twoSampleStep(start, rate, dt)).normalized();
    lastRate_ = rate;
  }
  accRejected_ = !(s.acc.allFinite() && s.acc.squaredNorm() > 0);
  if (!accRejected_) {
    rest_.updateAcc(s.acc);
    correctInclination(s.gyr.allFinite() ? withoutCentripetal(s.acc, s.gyr) : s.acc);
  }
  magRejected_ = true;
  if (s.mag && s.mag->allFinite() && s.mag->squaredNorm() > 0) correctHeading(*s.mag);
  return estimate();
}

Eigen::Vector3d RobustAttitudeFilter::withoutCentripetal(const Eigen::Vector3d& acc,
                                                         const Eigen::Vector3d& gyr) {
  if (!opt_.forwardSpeedEstimation) return acc;
  const Eigen::Vector3d rate = gyr - bias_.bias();
  // Gravity's specific force (z up, |g| from the filtered specific force) seen in the body.
  const double g = accLp_.started() ? accLp_.output().norm() : acc.norm();
  const Eigen::Vector3d gravityBody = tiltOnly().conjugate() * Eigen::Vector3d(0, 0, g);
  speed_.update(rate, acc.y() - gravityBody.y());
  return acc - ForwardSpeedEstimator::centripetal(rate, speed_.speed());
}

void RobustAttitudeFilter::correctInclination(const Eigen::Vector3d& acc) {
  const Eigen::Vector3d& filtered = accLp_.step(gyrQuat_ * acc);
  const Eigen::Vector3d inWorld = accQuat_ * filtered;
  if (!(inWorld.norm() > 0)) return;
  const Eigen::Vector3d up = inWorld.normalized();
  accQuat_ = (rotationToVertical(up) * accQuat_).normalized();
  accElapsedS_ += periodS_;
  // The correction turned the frame by about (up.y, -up.x, 0) this step.
  const Eigen::Vector2d correctionRate(up.y() / periodS_, -up.x() / periodS_);
  const Eigen::Vector3d restRate = rest_.lowPassedRate();
  bias_.update(tiltOnly().toRotationMatrix(), correctionRate, rest_.atRest() ? &restRate : nullptr);
}

void RobustAttitudeFilter::correctHeading(const Eigen::Vector3d& mag) {
  const Eigen::Vector3d field = tiltOnly() * mag;
  if (opt_.magDisturbanceRejection) magDetector_.update(field, rest_.lowPassedRate().norm());
  // Heading of the horizontal field, clockwise from the frame's y axis (north).
  const double disagreement = wrapPi(std::atan2(field.x(), field.y()) - delta_);
  const double k = magGain_.next(opt_.magDisturbanceRejection && magDetector_.disturbed());
  delta_ = wrapPi(delta_ + k * disagreement);
  magRejected_ = magGain_.rejected();
}

AttitudeEstimate RobustAttitudeFilter::estimate() const {
  AttitudeEstimate e;
  e.bodyToNed = zUpToNed(headingRotation(delta_) * tiltOnly());
  e.gyroBias = bias_.bias();
  e.gyroBiasSigma = bias_.sigma();
  e.forwardSpeed = speed_.speed();
  e.atRest = rest_.atRest();
  e.accRejected = accRejected_;
  e.magRejected = magRejected_;
  e.tiltConverged = accElapsedS_ >= opt_.tauAccS;
  e.headingConverged = e.tiltConverged && magGain_.settled();
  return e;
}

double nominalPeriod(const std::vector<ImuSample>& samples, double fallback) {
  std::vector<double> steps;
  for (std::size_t i = 1; i < samples.size(); ++i) {
    const double d = samples[i].t - samples[i - 1].t;
    if (d > 0 && std::isfinite(d)) steps.push_back(d);
  }
  if (steps.empty()) return fallback;
  std::nth_element(steps.begin(), steps.begin() + steps.size() / 2, steps.end());
  return steps[steps.size() / 2];
}

std::vector<AttitudeEstimate> estimateAttitude(const std::vector<ImuSample>& samples,
                                               const RobustAttitudeOptions& options) {
  RobustAttitudeFilter filter(nominalPeriod(samples), options);
  std::vector<AttitudeEstimate> out;
  out.reserve(samples.size());
  for (const auto& s : samples) out.push_back(filter.update(s));
  return out;
}

}  // namespace magcal::heading
