#include "core/heading/attitude_ekf.h"

#include <algorithm>
#include <cmath>

#include "core/heading/angles.h"

namespace magcal::heading {
namespace {

Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d s;
  s << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return s;
}

Eigen::Quaterniond rotationVector(const Eigen::Vector3d& v) {
  const double angle = v.norm();
  if (angle < 1e-12)
    return Eigen::Quaterniond(1, 0.5 * v.x(), 0.5 * v.y(), 0.5 * v.z()).normalized();
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle, v / angle));
}

}  // namespace

AttitudeEkf::AttitudeEkf(EkfOptions options) : opt_(std::move(options)) {}

void AttitudeEkf::initialize(const Eigen::Quaterniond& frdToNed) {
  q_ = frdToNed.normalized();
  bias_.setZero();
  p_.setZero();
  p_.diagonal() << 0.05 * 0.05, 0.05 * 0.05, 0.3 * 0.3,
      Eigen::Vector3d::Constant(opt_.initialBiasSigma * opt_.initialBiasSigma);
  initialized_ = true;
}

void AttitudeEkf::initialize(const Eigen::Vector3d& acc, const Eigen::Vector3d& mag) {
  const Tilt t = tiltFromAccelerometer(acc);
  const double yaw = magneticHeadingDeg(mag, t) * kRadPerDeg;
  initialize(fromEuler(yaw, t.pitchRad, t.rollRad));
}

double AttitudeEkf::headingDeg() const { return heading::headingDeg(q_); }

Tilt AttitudeEkf::tilt() const { return tiltOf(q_); }

void AttitudeEkf::applyCorrection(const Eigen::Matrix<double, 6, 1>& dx) {
  q_ = (rotationVector(dx.head<3>()) * q_).normalized();  // world-frame (left) error
  bias_ += dx.tail<3>();
}

bool AttitudeEkf::magAcceptable(const Eigen::Vector3d& mag) {
  const double norm = mag.norm();
  if (norm <= 0) return false;
  const Eigen::Vector3d world = q_ * mag;
  const double dip = std::asin(std::clamp(world.z() / norm, -1.0, 1.0)) * kDegPerRad;
  if (!opt_.expectedField || !opt_.expectedDipDeg) {
    // Learn the undisturbed field at the start; until then every sample is used.
    fieldSum_ += norm;
    dipSum_ += dip;
    if (++learned_ >= opt_.learnSamples) {
      if (!opt_.expectedField) opt_.expectedField = fieldSum_ / learned_;
      if (!opt_.expectedDipDeg) opt_.expectedDipDeg = dipSum_ / learned_;
    }
    return true;
  }
  return std::abs(norm - *opt_.expectedField) <= opt_.fieldTolerance * *opt_.expectedField &&
         std::abs(dip - *opt_.expectedDipDeg) <= opt_.dipToleranceDeg;
}

EkfStep AttitudeEkf::update(double dt, const Eigen::Vector3d& gyr, const Eigen::Vector3d& acc,
                            const std::optional<Eigen::Vector3d>& mag) {
  EkfStep step;
  if (!initialized_) {
    if (mag)
      initialize(acc, *mag);
    else
      initialize(acc, Eigen::Vector3d::UnitX());
  }
  if (dt > 0) {
    const Eigen::Matrix3d r = q_.toRotationMatrix();
    q_ = (q_ * rotationVector((gyr - bias_) * dt)).normalized();
    Eigen::Matrix<double, 6, 6> f = Eigen::Matrix<double, 6, 6>::Identity();
    f.block<3, 3>(0, 3) = -r * dt;
    p_ = f * p_ * f.transpose();
    p_.diagonal().head<3>().array() += opt_.gyroNoise * opt_.gyroNoise * dt;
    p_.diagonal().tail<3>().array() += opt_.gyroBiasWalk * opt_.gyroBiasWalk * dt;
  }

  // Accelerometer: direction of specific force; it carries no information about heading.
  Eigen::Vector3d f = acc;
  if (opt_.forwardSpeed != 0) {
    // The path turns with the heading rate, not with the hand's wobble: centripetal acceleration
    // is heading rate x horizontal velocity along the projected body x axis.
    Eigen::Vector3d forward = q_ * Eigen::Vector3d::UnitX();
    forward.z() = 0;
    if (forward.norm() > 0.1) {
      const double headingRate = (q_ * (gyr - bias_)).z();
      const Eigen::Vector3d centripetal =
          headingRate * opt_.forwardSpeed * Eigen::Vector3d::UnitZ().cross(forward.normalized());
      f -= q_.conjugate() * centripetal;
    }
  }
  const double an = f.norm();
  if (an > 0 && std::abs(an - opt_.gravity) <= opt_.accRejection) {
    const Eigen::Matrix3d rt = q_.toRotationMatrix().transpose();
    const Eigen::Vector3d fw(0, 0, -1);
    const Eigen::Vector3d predicted = rt * fw;
    Eigen::Matrix<double, 3, 6> h = Eigen::Matrix<double, 3, 6>::Zero();
    h.block<3, 3>(0, 0) = rt * skew(fw);
    const double rate =
        opt_.turnRate > 0 ? std::abs((q_ * (gyr - bias_)).z()) / opt_.turnRate : 0.0;
    const double s2 = std::pow(opt_.accNoise / opt_.gravity, 2) * (1.0 + rate * rate * rate * rate);
    const Eigen::Matrix3d s = h * p_ * h.transpose() + s2 * Eigen::Matrix3d::Identity();
    const Eigen::Matrix<double, 6, 3> k = p_ * h.transpose() * s.inverse();
    applyCorrection(k * (f / an - predicted));
    p_ = (Eigen::Matrix<double, 6, 6>::Identity() - k * h) * p_;
    step.accUsed = true;
  }

  // Field: a heading measurement with the filter's own tilt, so the field never tilts the estimate.
  if (mag) {
    if (magAcceptable(*mag)) {
      // Azimuth of the field's horizontal part in the world frame: zero when the heading is right.
      // Unlike a tilt-compensated heading from Euler angles this holds at any attitude.
      const Eigen::Vector3d world = q_ * *mag;
      const double innovation = -std::atan2(world.y(), world.x());
      Eigen::Matrix<double, 1, 6> h = Eigen::Matrix<double, 1, 6>::Zero();
      h(0, 2) = 1.0;  // a rotation about world down adds to the heading one to one
      const double r = std::pow(opt_.magHeadingNoiseDeg * kRadPerDeg, 2);
      const double s = (h * p_ * h.transpose())(0, 0) + r;
      Eigen::Matrix<double, 6, 1> k = p_ * h.transpose() / s;
      // A disturbed field is a heading error that persists for seconds: let it move only the
      // heading and the bias about world down, never roll, pitch or the horizontal bias that
      // holds them (suboptimal gain, hence the Joseph form below).
      const Eigen::Vector3d down = q_.conjugate() * Eigen::Vector3d::UnitZ();
      k(0) = k(1) = 0;
      k.tail<3>() = down * down.dot(k.tail<3>());
      applyCorrection(k * innovation);
      const Eigen::Matrix<double, 6, 6> a = Eigen::Matrix<double, 6, 6>::Identity() - k * h;
      p_ = a * p_ * a.transpose() + k * r * k.transpose();
      step.magUsed = true;
    } else {
      step.magRejected = true;
    }
  }
  p_ = 0.5 * (p_ + p_.transpose()).eval();
  return step;
}

namespace {

struct Pass {
  std::vector<Eigen::Quaterniond> q;
  std::vector<Eigen::Vector3d> var;  // world-frame attitude variances
  int magRejected = 0;
};

// One filter pass over the samples in `order` (forward or reversed; reversed time negates rates).
Pass runPass(const std::vector<double>& t, const std::vector<Eigen::Vector3d>& gyr,
             const std::vector<Eigen::Vector3d>& acc, const std::vector<Eigen::Vector3d>& mag,
             const EkfOptions& options, int initSamples, bool backwards) {
  const std::size_t n = t.size();
  auto at = [&](std::size_t k) { return backwards ? n - 1 - k : k; };
  const bool haveMag = mag.size() == n;
  const std::size_t m = std::min<std::size_t>(std::max(initSamples, 1), n);
  Eigen::Vector3d a0 = Eigen::Vector3d::Zero(), m0 = Eigen::Vector3d::UnitX();
  for (std::size_t k = 0; k < m; ++k) a0 += acc[at(k)] / double(m);
  if (haveMag) {
    m0.setZero();
    for (std::size_t k = 0; k < m; ++k) m0 += mag[at(k)] / double(m);
  }
  EkfOptions passOptions = options;
  if (backwards)
    passOptions.forwardSpeed = -options.forwardSpeed;  // time reversed: walks backwards
  AttitudeEkf ekf(passOptions);
  ekf.initialize(a0, m0);
  Pass pass;
  pass.q.resize(n);
  pass.var.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t i = at(k);
    double dt = 0.0;
    Eigen::Vector3d w = gyr[i];
    if (k > 0) {
      // The gyro sample at i covers the interval ending at i; backwards, that interval ends at the
      // previous index, so the rate of the sample visited before is used, negated.
      dt = std::abs(t[i] - t[at(k - 1)]);
      if (backwards) w = -gyr[at(k - 1)];
    }
    std::optional<Eigen::Vector3d> field;
    if (haveMag && mag[i].allFinite()) field = mag[i];
    const EkfStep s = ekf.update(dt, w, acc[i], field);
    pass.magRejected += s.magRejected ? 1 : 0;
    pass.q[i] = ekf.attitude();
    pass.var[i] = ekf.covariance().diagonal().head<3>();
  }
  return pass;
}

Eigen::Vector3d rotationVectorOf(const Eigen::Quaterniond& q) {
  const Eigen::AngleAxisd aa(q.w() < 0 ? Eigen::Quaterniond(-q.coeffs()) : q);
  return aa.axis() * aa.angle();
}

}  // namespace

EkfTrack runEkf(const std::vector<double>& t, const std::vector<Eigen::Vector3d>& gyr,
                const std::vector<Eigen::Vector3d>& acc, const std::vector<Eigen::Vector3d>& mag,
                const EkfOptions& options, int initSamples) {
  EkfTrack track;
  const std::size_t n = t.size();
  if (n == 0) return track;
  Pass forward = runPass(t, gyr, acc, mag, options, initSamples, false);
  track.magRejected = forward.magRejected;
  if (options.smooth && n > 1) {
    const Pass backward = runPass(t, gyr, acc, mag, options, initSamples, true);
    for (std::size_t i = 0; i < n; ++i) {
      // Two-filter combination per world axis: move from the forward estimate towards the
      // backward one in proportion to the forward variance.
      const Eigen::Vector3d d = rotationVectorOf(backward.q[i] * forward.q[i].conjugate());
      const Eigen::Vector3d w = forward.var[i].cwiseQuotient(forward.var[i] + backward.var[i]);
      forward.q[i] = (rotationVector(w.cwiseProduct(d)) * forward.q[i]).normalized();
    }
  }
  track.attitude = forward.q;
  for (const auto& q : track.attitude) {
    track.headingDeg.push_back(headingDeg(q));
    track.tilt.push_back(tiltOf(q));
  }
  return track;
}

}  // namespace magcal::heading
