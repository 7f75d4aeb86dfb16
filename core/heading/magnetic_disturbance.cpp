#include "core/heading/magnetic_disturbance.h"

#include <algorithm>
#include <cmath>

#include "core/heading/angles.h"

namespace magcal::heading {

MagneticDisturbanceDetector::MagneticDisturbanceDetector(const RobustAttitudeOptions& options,
                                                         double periodS)
    : opt_(options),
      periodS_(periodS),
      kRef_(firstOrderGain(options.magRefTauS, periodS)),
      normDipLp_(options.magCurrentTauS, periodS) {}

bool MagneticDisturbanceDetector::agrees(const Eigen::Vector2d& normDip, double norm,
                                         double dip) const {
  return std::abs(normDip[0] - norm) < opt_.magNormTh * norm &&
         std::abs(normDip[1] - dip) < opt_.magDipThDeg * kRadPerDeg;
}

void MagneticDisturbanceDetector::update(const Eigen::Vector3d& fieldWorld, double turnRate) {
  const double norm = fieldWorld.norm();
  if (!(norm > 0)) return;
  Eigen::Vector2d nd(norm, -std::asin(std::clamp(fieldWorld.z() / norm, -1.0, 1.0)));
  if (opt_.magCurrentTauS > 0) nd = normDipLp_.step(nd);

  if (agrees(nd, refNorm_, refDip_)) {
    undisturbedS_ += periodS_;
    if (undisturbedS_ >= opt_.magMinUndisturbedS) {
      disturbed_ = false;
      refNorm_ += kRef_ * (nd[0] - refNorm_);
      refDip_ += kRef_ * (nd[1] - refDip_);
    }
  } else {
    undisturbedS_ = 0;
    disturbed_ = true;
  }

  if (agrees(nd, candidateNorm_, candidateDip_)) {
    if (turnRate >= opt_.magNewMinGyrDegS * kRadPerDeg) candidateS_ += periodS_;
    candidateNorm_ += kRef_ * (nd[0] - candidateNorm_);
    candidateDip_ += kRef_ * (nd[1] - candidateDip_);
    const bool first = refNorm_ == 0.0;
    if (disturbed_ &&
        (candidateS_ >= opt_.magNewTimeS || (first && candidateS_ >= opt_.magNewFirstTimeS))) {
      refNorm_ = candidateNorm_;
      refDip_ = candidateDip_;
      disturbed_ = false;
      undisturbedS_ = opt_.magMinUndisturbedS;
    }
  } else {
    candidateS_ = 0;
    candidateNorm_ = nd[0];
    candidateDip_ = nd[1];
  }
}

HeadingGain::HeadingGain(const RobustAttitudeOptions& options, double periodS)
    : opt_(options),
      periodS_(periodS),
      k_(firstOrderGain(options.tauMagS, periodS)),
      rejectS_(options.magMaxRejectionS) {}

double HeadingGain::next(bool disturbed) {
  double k = k_;
  rejected_ = false;
  if (opt_.magDisturbanceRejection) {
    if (disturbed) {
      if (rejectS_ <= opt_.magMaxRejectionS) {
        rejectS_ += periodS_;
        k = 0;
        rejected_ = true;
      } else {
        k /= opt_.magRejectionFactor;
      }
    } else {
      rejectS_ = std::max(rejectS_ - opt_.magRejectionFactor * periodS_, 0.0);
    }
  }
  if (initGain_ != 0.0) {
    if (k < initGain_) k = initGain_, rejected_ = false;
    initGain_ = initGain_ / (initGain_ + 1.0);  // 1, 1/2, 1/3, ...
    if (initGain_ * opt_.tauMagS < periodS_) initGain_ = 0.0;
  }
  return k;
}

}  // namespace magcal::heading
