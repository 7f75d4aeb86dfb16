#include "core/heading/robust_attitude_tilt.h"

#include <cmath>
#include <stdexcept>

#include "core/heading/robust_attitude_filter.h"

namespace magcal::heading {

TiltTrack robustTilt(const std::vector<double>& t, const std::vector<Eigen::Vector3d>& gyr,
                     const std::vector<Eigen::Vector3d>& acc, const RobustTiltOptions& options) {
  const std::size_t n = t.size();
  if (gyr.size() != n || acc.size() != n)
    throw std::invalid_argument("robustTilt: t, gyr and acc differ in length");
  std::vector<ImuSample> samples(n);
  for (std::size_t i = 0; i < n; ++i) samples[i] = {t[i], gyr[i], acc[i], std::nullopt};
  const std::vector<AttitudeEstimate> est = options.offline
                                                ? estimateAttitudeOffline(samples, options.filter)
                                                : estimateAttitude(samples, options.filter);
  TiltTrack out;
  out.tilt.resize(n);
  out.verticalRateRadS.resize(n);
  out.converged.resize(n);
  out.gyroBias.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    out.gyroBias[i] = est[i].gyroBias;
    const Eigen::Vector3d downInBody = est[i].bodyToNed.conjugate() * Eigen::Vector3d::UnitZ();
    out.tilt[i] = est[i].tilt();
    out.verticalRateRadS[i] = (gyr[i] - est[i].gyroBias).dot(downInBody);
    out.converged[i] = options.offline
                           ? est[i].tiltConverged
                           : est[i].tiltConverged && t[i] - t.front() >= options.realTimeSettleS;
  }
  return out;
}

TiltTrack combinedTilt(const std::vector<double>& t, const std::vector<Eigen::Vector3d>& gyr,
                       const std::vector<Eigen::Vector3d>& acc,
                       const CombinedTiltOptions& options) {
  TiltTrack out = complementaryTilt(t, gyr, acc, options.complementary);
  const double w = options.robustWeight;
  if (w <= 0) return out;
  const TiltTrack robust = robustTilt(t, gyr, acc, options.robust);
  for (std::size_t i = 0; i < t.size(); ++i) {
    const Eigen::Vector3d down =
        ((1 - w) * downInBody(out.tilt[i]) + w * downInBody(robust.tilt[i])).normalized();
    out.tilt[i] = tiltFromAccelerometer(-down);
    out.converged[i] = out.converged[i] && robust.converged[i];
  }
  if (options.velocity.weight > 0 && options.complementary.smooth)
    out = velocityAidedTilt(t, gyr, acc, out, options.velocity);
  return out;
}

TiltFilterFn robustTiltFilter(const RobustTiltOptions& options) {
  return [options](const std::vector<double>& t, const std::vector<Eigen::Vector3d>& gyr,
                   const std::vector<Eigen::Vector3d>& acc) {
    return robustTilt(t, gyr, acc, options);
  };
}

}  // namespace magcal::heading
