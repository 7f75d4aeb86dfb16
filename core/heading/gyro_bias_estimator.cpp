#include "core/heading/gyro_bias_estimator.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>

#include "core/heading/angles.h"

namespace magcal::heading {
namespace {

double square(double x) { return x * x; }

// Measurement variance whose steady state leaves the bias with variance p when the variance
// grows by v per step: for a scalar filter P^2 ~ v W, hence W = p^2 / v (+ p for the update).
double steadyStateNoise(double p, double v) { return p * p / v + p; }

}  // namespace

GyroBiasEstimator::GyroBiasEstimator(const RobustAttitudeOptions& options, double periodS)
    : opt_(options), rotationLp_(options.tauAccS, periodS), driftLp_(options.tauAccS, periodS) {
  clip_ = opt_.biasClipDegS * kRadPerDeg;
  p0_ = square(opt_.biasSigmaInitDegS * kRadPerDeg);
  v_ = square(0.1 * kRadPerDeg) * periodS / opt_.biasForgettingTimeS;
  wMotion_ = steadyStateNoise(square(opt_.biasSigmaMotionDegS * kRadPerDeg), v_);
  wVertical_ = wMotion_ / std::max(opt_.biasVerticalForgettingFactor, 1e-10);
  wRest_ = steadyStateNoise(square(opt_.biasSigmaRestDegS * kRadPerDeg), v_);
  p_ = Eigen::Matrix3d::Identity() * p0_;
}

void GyroBiasEstimator::update(const Eigen::Matrix3d& bodyToWorld,
                               const Eigen::Vector2d& correctionRate,
                               const Eigen::Vector3d* restRate) {
  // The drift R b and R itself are low-passed like the specific force, so that the measurement
  // and its model see the same delay.
  const Eigen::Vector2d drift = (bodyToWorld * bias_).head<2>();
  Eigen::Matrix<double, 9, 1> r9 =
      Eigen::Map<const Eigen::Matrix<double, 9, 1>>(bodyToWorld.data());
  r9 = rotationLp_.step(r9);
  const Eigen::Matrix3d rLp = Eigen::Map<const Eigen::Matrix3d>(r9.data());
  const Eigen::Vector2d driftLp = driftLp_.step(drift);

  // Prediction: forget old evidence, never beyond the prior.
  for (int i = 0; i < 3; ++i)
    if (p_(i, i) < p0_) p_(i, i) += v_;

  if (restRate && opt_.restBiasEstimation) {
    kalmanUpdate(Eigen::Matrix3d::Identity(), *restRate - bias_, Eigen::Vector3d::Constant(wRest_));
  } else if (opt_.motionBiasEstimation) {
    // The correction undoes the drift: R b_true = R b_hat - correction rate (horizontal part);
    // the vertical component is only weakly pulled towards zero change.
    Eigen::Vector3d e;
    e.head<2>() = driftLp - correctionRate - (rLp * bias_).head<2>();
    e.z() = -(rLp.row(2) * bias_)(0);
    kalmanUpdate(rLp, e, Eigen::Vector3d(wMotion_, wMotion_, wVertical_));
  }
}

void GyroBiasEstimator::kalmanUpdate(const Eigen::Matrix3d& h, const Eigen::Vector3d& innovation,
                                     const Eigen::Vector3d& noise) {
  // One inconsistent step (the first inclination correction, a knock) moves the bias by at most
  // the clip.
  const Eigen::Vector3d e = innovation.cwiseMax(-clip_).cwiseMin(clip_);
  Eigen::Matrix3d s = h * p_ * h.transpose();
  s.diagonal() += noise;
  const Eigen::Matrix3d k = p_ * h.transpose() * s.inverse();
  bias_ += k * e;
  p_ -= k * h * p_;
  bias_ = bias_.cwiseMax(-clip_).cwiseMin(clip_);
}

double GyroBiasEstimator::sigma() const {
  const double rowSum = p_.cwiseAbs().rowwise().sum().maxCoeff();
  return std::min(std::sqrt(rowSum), opt_.biasSigmaInitDegS * kRadPerDeg);
}

}  // namespace magcal::heading
