#include "core/heading/forward_speed_estimator.h"

#include <algorithm>
#include <cmath>

namespace magcal::heading {
namespace {

// rad/s: a brisk walker's turn (90 deg in 3 s), the scale of the prior.
constexpr double kPriorTurnRate = 0.5;

}  // namespace

ForwardSpeedEstimator::ForwardSpeedEstimator(const ForwardSpeedOptions& options, double periodS)
    : opt_(options),
      periodS_(periodS),
      forget_(std::exp(-periodS / options.forgettingS)),
      prior_(kPriorTurnRate * kPriorTurnRate * options.priorTurnS / periodS) {}

void ForwardSpeedEstimator::update(const Eigen::Vector3d& rate, double lateralResidual) {
  if (!rate.allFinite() || !std::isfinite(lateralResidual)) return;
  sxx_ = forget_ * sxx_ + rate.z() * rate.z();
  sxy_ = forget_ * sxy_ + rate.z() * lateralResidual;
  speed_ = std::clamp(sxy_ / (sxx_ + prior_), -opt_.maxSpeed, opt_.maxSpeed);
}

Eigen::Vector3d ForwardSpeedEstimator::centripetal(const Eigen::Vector3d& rate, double speed) {
  return rate.cross(Eigen::Vector3d(speed, 0.0, 0.0));
}

}  // namespace magcal::heading
