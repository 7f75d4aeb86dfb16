#include "core/heading/rest_detector.h"

#include "core/heading/angles.h"

namespace magcal::heading {

RestDetector::RestDetector(const RobustAttitudeOptions& options, double periodS)
    : opt_(options),
      periodS_(periodS),
      gyrLp_(options.restFilterTauS, periodS),
      accLp_(options.restFilterTauS, periodS) {}

void RestDetector::updateGyro(const Eigen::Vector3d& gyr) {
  const Eigen::Vector3d& lp = gyrLp_.step(gyr);
  const double threshold = opt_.restGyrThDegS * kRadPerDeg;
  const double clip = opt_.biasClipDegS * kRadPerDeg;
  if ((gyr - lp).squaredNorm() >= threshold * threshold || lp.cwiseAbs().maxCoeff() > clip) {
    restS_ = 0;
    atRest_ = false;
  }
}

void RestDetector::updateAcc(const Eigen::Vector3d& acc) {
  const Eigen::Vector3d& lp = accLp_.step(acc);
  if ((acc - lp).squaredNorm() >= opt_.restAccThMs2 * opt_.restAccThMs2) {
    restS_ = 0;
    atRest_ = false;
    return;
  }
  restS_ += periodS_;
  if (restS_ >= opt_.restMinS) atRest_ = true;
}

}  // namespace magcal::heading
