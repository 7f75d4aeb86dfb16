#include "core/calibration/sample_acceptance.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace magcal {

SampleAcceptance::SampleAcceptance(std::size_t target, std::optional<double> expectedRadius)
    : target_(std::max<std::size_t>(target, 4)), expectedRadius_(expectedRadius) {
  reset();
}

void SampleAcceptance::reset() {
  kept_.clear();
  lo_.setConstant(std::numeric_limits<double>::infinity());
  hi_ = -lo_;
  radiusAtLastThin_ = 0;
}

double SampleAcceptance::radius() const {
  if (expectedRadius_ && *expectedRadius_ > 0) return *expectedRadius_;
  if (kept_.size() < 2) return 0.0;
  return 0.5 * (hi_ - lo_).maxCoeff();
}

double SampleAcceptance::minimumSpacing() const {
  // target points spread evenly over the sphere each own a cap of area 4 pi / target, i.e. an
  // angular radius acos(1 - 2 / target); requiring that angle between neighbours leaves room
  // for about 3.6 x target points, so the target is reachable by ordinary hand movement.
  const double angle = std::acos(1.0 - 2.0 / static_cast<double>(target_));
  return 2.0 * radius() * std::sin(angle / 2.0);
}

bool SampleAcceptance::offer(const Eigen::Vector3d& raw) {
  if (!raw.allFinite() || kept_.size() >= 2 * target_) return false;
  const double spacing = minimumSpacing();
  const double spacing2 = spacing * spacing;
  for (const auto& k : kept_)
    if ((k - raw).squaredNorm() < spacing2) return false;
  kept_.push_back(raw);
  lo_ = lo_.cwiseMin(raw);
  hi_ = hi_.cwiseMax(raw);
  if (!expectedRadius_ && radius() > 1.25 * radiusAtLastThin_) thin();
  return true;
}

void SampleAcceptance::thin() {
  radiusAtLastThin_ = radius();
  const double spacing2 = minimumSpacing() * minimumSpacing();
  std::vector<Eigen::Vector3d> thinned;
  thinned.reserve(kept_.size());
  for (const auto& s : kept_) {
    bool farEnough = true;
    for (const auto& t : thinned)
      if ((t - s).squaredNorm() < spacing2) {
        farEnough = false;
        break;
      }
    if (farEnough) thinned.push_back(s);
  }
  kept_.swap(thinned);
}

}  // namespace magcal
