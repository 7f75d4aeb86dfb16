// Offline mode of the robust attitude filter (see robust_attitude_filter.h), after the offline
// variant described for VQF: every stage that the real-time filter runs causally runs here both
// ways, so no estimate lags the motion.
#include <Eigen/LU>
#include <cmath>
#include <optional>

#include "core/heading/attitude_steps.h"
#include "core/heading/robust_attitude_filter.h"

namespace magcal::heading {
namespace {

struct BiasTrack {
  std::vector<Eigen::Vector3d> bias;
  std::vector<double> sigma;
  std::vector<double> speed;  ///< forward speed, m/s, both runs fused
  std::vector<bool> rest, magDisturbed;
};

bool validField(const ImuSample& s) {
  return s.mag && s.mag->allFinite() && s.mag->squaredNorm() > 0;
}
bool validAcc(const ImuSample& s) { return s.acc.allFinite() && s.acc.squaredNorm() > 0; }

// Forward and backward real-time runs; the backward one sees time reversed, so its rates are
// negated and it estimates minus the bias. The two estimates are fused with their covariances.
BiasTrack fuseBias(const std::vector<ImuSample>& samples, double period,
                   const RobustAttitudeOptions& options) {
  const std::size_t n = samples.size();
  BiasTrack track;
  track.bias.resize(n);
  track.sigma.resize(n);
  track.rest.resize(n);
  track.magDisturbed.resize(n);
  track.speed.resize(n);
  std::vector<Eigen::Matrix3d> info(n);
  std::vector<double> speedInfo(n);
  RobustAttitudeFilter forward(period, options);
  for (std::size_t i = 0; i < n; ++i) {
    const AttitudeEstimate e = forward.update(samples[i]);
    info[i] = forward.biasCovariance().inverse();
    track.bias[i] = info[i] * e.gyroBias;
    track.rest[i] = e.atRest;
    track.magDisturbed[i] = forward.magDisturbed();
    speedInfo[i] = forward.speedInformation();
    track.speed[i] = speedInfo[i] * e.forwardSpeed;
  }
  RobustAttitudeFilter backward(period, options);
  for (std::size_t j = n; j-- > 0;) {
    ImuSample s = samples[j];
    s.t = -s.t;
    s.gyr = -s.gyr;
    const AttitudeEstimate e = backward.update(s);
    const Eigen::Matrix3d infoBiasBack = backward.biasCovariance().inverse();
    const Eigen::Matrix3d cov = (info[j] + infoBiasBack).inverse();
    track.bias[j] = cov * (track.bias[j] - infoBiasBack * e.gyroBias);
    track.sigma[j] = std::min(std::sqrt(cov.cwiseAbs().rowwise().sum().maxCoeff()),
                              options.biasSigmaInitDegS * M_PI / 180.0);
    track.rest[j] = track.rest[j] || e.atRest;
    track.magDisturbed[j] = track.magDisturbed[j] && backward.magDisturbed();
    // Reversed time reverses the velocity and the rate, so the backward run sees minus the speed.
    const double infoBack = backward.speedInformation(), sum = speedInfo[j] + infoBack;
    track.speed[j] = sum > 0 ? (track.speed[j] - infoBack * e.forwardSpeed) / sum : 0.0;
  }
  return track;
}

// Integration step of sample i, as the real-time filter takes it.
double stepAt(const std::vector<ImuSample>& s, std::size_t i, double period) {
  if (i == 0) return period;
  const double d = s[i].t - s[i - 1].t;
  return d > 0 && d <= 10.0 * period ? d : period;
}

// Zero-phase low-pass of the specific force in the almost-inertial frame: forward (started on the
// mean of the first tauAcc seconds), then backward from the steady state of the last output.
std::vector<Eigen::Vector3d> zeroPhaseLowPass(std::vector<Eigen::Vector3d> x, double tauS,
                                              double period) {
  if (x.empty()) return x;
  ButterworthLowPass<3> forward(tauS, period);
  for (auto& v : x) v = forward.step(v);
  ButterworthLowPass<3> backward(tauS, period);
  backward.startAt(x.back());
  for (std::size_t j = x.size(); j-- > 0;) x[j] = backward.step(x[j]);
  return x;
}

// One pass of the first-order heading correction over the raw field headings (rad), in the given
// direction; samples without a field keep the current value.
void headingPass(std::vector<double>& delta, const std::vector<bool>& hasField,
                 const std::vector<bool>& disturbed, double period,
                 const RobustAttitudeOptions& options, bool backward) {
  const std::size_t n = delta.size();
  HeadingGain gain(options, period);
  bool started = false;
  double d = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = backward ? n - 1 - i : i;
    if (!hasField[j]) {
      delta[j] = d;
      continue;
    }
    if (!started) d = delta[j], started = true;
    const double k = gain.next(options.magDisturbanceRejection && disturbed[j]);
    d = wrapPi(d + k * wrapPi(delta[j] - d));
    delta[j] = d;
  }
}

}  // namespace

std::vector<AttitudeEstimate> estimateAttitudeOffline(const std::vector<ImuSample>& samples,
                                                      const RobustAttitudeOptions& options) {
  const std::size_t n = samples.size();
  std::vector<AttitudeEstimate> out(n);
  if (n == 0) return out;
  const double period = nominalPeriod(samples);
  const BiasTrack bias = fuseBias(samples, period, options);

  // Strapdown integration with the fused bias; the specific force into that frame.
  std::vector<Eigen::Quaterniond> inertial(n);
  std::vector<Eigen::Vector3d> accInertial(n, Eigen::Vector3d::Zero());
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
  bool haveAcc = false;
  std::optional<Eigen::Vector3d> lastRate;
  for (std::size_t i = 0; i < n; ++i) {
    const ImuSample& s = samples[i];
    if (s.gyr.allFinite()) {
      const Eigen::Vector3d rate = s.gyr - bias.bias[i];
      const Eigen::Vector3d start = options.twoSampleIntegration ? lastRate.value_or(rate) : rate;
      q = (q * twoSampleStep(start, rate, stepAt(samples, i, period))).normalized();
      lastRate = rate;
    }
    inertial[i] = q;
    // A missing accelerometer sample repeats the last one (it is held in the inertial frame).
    if (validAcc(s) && s.gyr.allFinite() && options.forwardSpeedEstimation)
      accInertial[i] =
          q * (s.acc - ForwardSpeedEstimator::centripetal(s.gyr - bias.bias[i], bias.speed[i])),
      haveAcc = true;
    else if (validAcc(s))
      accInertial[i] = q * s.acc, haveAcc = true;
    else if (i > 0)
      accInertial[i] = accInertial[i - 1];
  }
  if (haveAcc) {
    // Leading missing samples take the first valid value.
    std::size_t first = 0;
    while (!validAcc(samples[first])) ++first;
    for (std::size_t i = 0; i < first; ++i) accInertial[i] = accInertial[first];
  }
  accInertial = zeroPhaseLowPass(accInertial, options.tauAccS, period);

  // Inclination correction towards the filtered vertical.
  std::vector<Eigen::Quaterniond> tilted(n);
  Eigen::Quaterniond accQuat = Eigen::Quaterniond::Identity();
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d up = accQuat * accInertial[i];
    if (up.norm() > 0) accQuat = (rotationToVertical(up.normalized()) * accQuat).normalized();
    tilted[i] = accQuat * inertial[i];
  }

  // Heading: the field's heading in the tilt-corrected frame, filtered forward then backward.
  std::vector<double> delta(n, 0.0);
  std::vector<bool> hasField(n, false);
  bool anyField = false;
  for (std::size_t i = 0; i < n; ++i) {
    if (!validField(samples[i])) continue;
    const Eigen::Vector3d f = tilted[i] * *samples[i].mag;
    delta[i] = std::atan2(f.x(), f.y());
    hasField[i] = anyField = true;
  }
  headingPass(delta, hasField, bias.magDisturbed, period, options, false);
  headingPass(delta, hasField, bias.magDisturbed, period, options, true);

  for (std::size_t i = 0; i < n; ++i) {
    AttitudeEstimate& e = out[i];
    e.bodyToNed = zUpToNed(headingRotation(delta[i]) * tilted[i]);
    e.gyroBias = bias.bias[i];
    e.gyroBiasSigma = bias.sigma[i];
    e.forwardSpeed = options.forwardSpeedEstimation ? bias.speed[i] : 0.0;
    e.atRest = bias.rest[i];
    e.accRejected = !validAcc(samples[i]);
    e.magRejected = !hasField[i] || bias.magDisturbed[i];
    e.tiltConverged = haveAcc;
    e.headingConverged = haveAcc && anyField;
  }
  return out;
}

}  // namespace magcal::heading
