#include "core/heading/velocity_aided_tilt.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/heading/attitude_steps.h"

namespace magcal::heading {
namespace {

constexpr double kMaxStepS = 1.0;  ///< longer gaps are not integrated
using Vec = VelocityAidedTiltFilter::Vec;
using Mat = VelocityAidedTiltFilter::Mat;

Eigen::Vector3d mixedDown(const Eigen::Vector3d& down, const Tilt& base, double weight) {
  return (weight * down + (1 - weight) * downInBody(base)).normalized();
}

}  // namespace

VelocityAidedTiltFilter::VelocityAidedTiltFilter(const VelocityAidedTiltOptions& o,
                                                 double angleRandomWalk)
    : o_(o), angleRandomWalk_(angleRandomWalk) {
  const double s2 = o.velocityStdMps * o.velocityStdMps;
  for (int k = 0; k < 2; ++k) {
    P_(k, k) = s2, P_(2 + k, 2 + k) = s2, P_(k, 2 + k) = P_(2 + k, k) = -s2;  // D(0) = -v(0)
    P_(4 + k, 4 + k) = o.initialTiltStdRad * o.initialTiltStdRad;
  }
  for (int k = 6; k < 9; ++k) P_(k, k) = o.initialBiasStdRadS * o.initialBiasStdRadS;
}

void VelocityAidedTiltFilter::update(double t, const Eigen::Vector3d& stepRate,
                                     const Eigen::Vector3d& acc, const Tilt& baseTilt,
                                     const Eigen::Vector3d& baseBias) {
  step_.F.setIdentity();
  if (!started_) {
    q_ = fromEuler(0.0, baseTilt.pitchRad, baseTilt.rollRad);
    started_ = true;
  } else {
    double dt = t - lastT_;
    if (!(dt > 0 && dt < kMaxStepS)) dt = 0;
    const Eigen::Vector3d w = (stepRate - baseBias - fedBias_) * dt;
    const double headingStep = (q_ * w).z();  // rotation about the frame's down over the step
    const double a = w.norm();
    if (a > 0) q_ = (q_ * Eigen::Quaterniond(Eigen::AngleAxisd(a, w / a))).normalized();
    V_ += dt * (q_ * acc).head<2>();
    const double s2 = o_.velocityStdMps * o_.velocityStdMps;
    const double decay = std::exp(-dt / o_.velocityCorrelationS);
    // The velocity keeps its direction relative to the heading (a walker or a vehicle turning
    // carries its velocity round with it): rotate it by the heading increment of the step.
    const double dpsi = o_.velocityTurnsWithHeading ? headingStep : 0.0;
    Mat& A = step_.F;
    A.block<2, 2>(0, 0) << decay * std::cos(dpsi), -decay * std::sin(dpsi), decay * std::sin(dpsi),
        decay * std::cos(dpsi);
    A(2, 5) = -o_.gravity * dt;                                     // D_x' = -g phi_y
    A(3, 4) = o_.gravity * dt;                                      // D_y' = g phi_x
    A.block<2, 3>(4, 6) = dt * q_.toRotationMatrix().topRows<2>();  // phi' = R db
    Mat Q = Mat::Zero();
    Q(0, 0) = Q(1, 1) = s2 * (1 - decay * decay);
    Q(4, 4) = Q(5, 5) = angleRandomWalk_ * angleRandomWalk_ * dt;
    for (int k = 6; k < 9; ++k) Q(k, k) = o_.biasRandomWalk * o_.biasRandomWalk * dt;
    x_ = A * x_;
    P_ = A * P_ * A.transpose() + Q;
  }
  lastT_ = t;
  step_.xp = x_, step_.Pp = P_;
  // Measurement: the integrated specific force V = v + D + noise.
  Eigen::Matrix<double, 2, kStates> H = Eigen::Matrix<double, 2, kStates>::Zero();
  H.block<2, 2>(0, 0).setIdentity();
  H.block<2, 2>(0, 2).setIdentity();
  const Eigen::Matrix2d Rm =
      Eigen::Matrix2d::Identity() * o_.velocityNoiseMps * o_.velocityNoiseMps;
  const Eigen::Vector2d innovation = V_ - H * x_;
  const Eigen::Matrix2d S = H * P_ * H.transpose() + Rm;
  logLikelihood_ -= 0.5 * (std::log(S.determinant()) + innovation.dot(S.ldlt().solve(innovation)));
  const Eigen::Matrix<double, kStates, 2> K = P_ * H.transpose() * S.inverse();
  x_ += K * innovation;
  P_ = (Mat::Identity() - K * H) * P_;
  P_ = 0.5 * (P_ + P_.transpose());
  step_.injected.setZero();
  if (o_.feedback) {
    // The true down in the frame is z + phi x z: turn the frame by -phi (about the frame's axes)
    // so that its down is that, and take the residual bias into the integration.
    const Eigen::Vector3d phi(x_(4), x_(5), 0.0);
    const double a = phi.norm();
    if (a > 0) q_ = (Eigen::Quaterniond(Eigen::AngleAxisd(-a, phi / a)) * q_).normalized();
    fedBias_ += x_.segment<3>(6);
    step_.injected.tail<5>() = x_.tail<5>();
    x_.tail<5>().setZero();
  }
  step_.xf = x_, step_.Pf = P_, step_.frame = q_;
}

namespace {

/// The filter over a whole recording; with `keep` every step is stored for the smoother.
struct ForwardPass {
  std::vector<VelocityAidedTiltFilter::Step> steps;
  double logLikelihood = 0;  ///< of the measurements, up to a constant
};

ForwardPass forwardPass(const std::vector<double>& t, const std::vector<Eigen::Vector3d>& step,
                        const std::vector<Eigen::Vector3d>& acc, const TiltTrack& base,
                        double angleRandomWalk, const VelocityAidedTiltOptions& o, bool keep) {
  VelocityAidedTiltFilter filter(o, angleRandomWalk);
  ForwardPass pass;
  if (keep) pass.steps.reserve(t.size());
  for (std::size_t i = 0; i < t.size(); ++i) {
    filter.update(t[i], step[i], acc[i], base.tilt[0], base.gyroBias[i]);
    if (keep) pass.steps.push_back(filter.lastStep());
  }
  pass.logLikelihood = filter.logLikelihood();
  return pass;
}

/// Rauch-Tung-Striebel: the smoothed error means (the covariances are not needed). With feedback
/// each sample's states are relative to its frame after the reset, while the prediction of the
/// next sample is relative to that sample's frame before its reset: the smoothed error there is
/// put back into that frame (+ injected) before it is compared with the prediction.
std::vector<Vec> smoothedStates(const std::vector<VelocityAidedTiltFilter::Step>& s) {
  const std::size_t n = s.size();
  std::vector<Vec> xs(n);
  xs[n - 1] = s[n - 1].xf;
  for (std::size_t k = n - 1; k-- > 0;) {  // xs = xf + C (xs' - xp') with C = Pf F'^T Pp'^-1
    const Vec gap = xs[k + 1] + s[k + 1].injected - s[k + 1].xp;
    xs[k] = s[k].xf + s[k].Pf * (s[k + 1].F.transpose() * s[k + 1].Pp.ldlt().solve(gap));
  }
  return xs;
}

std::vector<double> walksOf(const VelocityAidedTiltOptions& o) {
  return o.angleRandomWalkCandidates.empty() ? std::vector<double>{o.angleRandomWalk}
                                             : o.angleRandomWalkCandidates;
}

/// The angle random walk under which the integrated specific force is most likely.
double likeliestAngleRandomWalk(const std::vector<double>& t,
                                const std::vector<Eigen::Vector3d>& step,
                                const std::vector<Eigen::Vector3d>& acc, const TiltTrack& base,
                                const VelocityAidedTiltOptions& o) {
  const std::vector<double> walks = walksOf(o);
  if (walks.size() == 1) return walks.front();
  double best = walks.front();
  double bestLikelihood = -std::numeric_limits<double>::infinity();
  for (double walk : walks) {
    const double l = forwardPass(t, step, acc, base, walk, o, false).logLikelihood;
    if (l > bestLikelihood) best = walk, bestLikelihood = l;
  }
  return best;
}

void checkLengths(const std::vector<double>& t, const std::vector<Eigen::Vector3d>& gyr,
                  const std::vector<Eigen::Vector3d>& acc, const TiltTrack& base) {
  const std::size_t n = t.size();
  if (gyr.size() != n || acc.size() != n || base.tilt.size() != n || base.gyroBias.size() != n)
    throw std::invalid_argument("velocityAidedTilt: inputs differ in length");
}

}  // namespace

TiltTrack velocityAidedTilt(const std::vector<double>& t, const std::vector<Eigen::Vector3d>& gyr,
                            const std::vector<Eigen::Vector3d>& acc, const TiltTrack& base,
                            const VelocityAidedTiltOptions& o) {
  checkLengths(t, gyr, acc, base);
  TiltTrack out = base;
  const std::size_t n = t.size();
  if (n < 2) return out;
  const std::vector<Eigen::Vector3d> step = o.twoSampleIntegration ? stepRates(gyr) : gyr;
  const double walk = likeliestAngleRandomWalk(t, step, acc, base, o);
  const ForwardPass pass = forwardPass(t, step, acc, base, walk, o, true);
  const std::vector<Vec> xs = smoothedStates(pass.steps);
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d phi(xs[i](4), xs[i](5), 0.0);
    const Eigen::Vector3d downInFrame =
        Eigen::Vector3d::UnitZ() + phi.cross(Eigen::Vector3d::UnitZ());
    const Eigen::Vector3d down = (pass.steps[i].frame.conjugate() * downInFrame).normalized();
    out.tilt[i] = tiltFromAccelerometer(-mixedDown(down, base.tilt[i], o.weight));
  }
  return out;
}

}  // namespace magcal::heading
