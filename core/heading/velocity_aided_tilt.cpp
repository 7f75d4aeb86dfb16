#include "core/heading/velocity_aided_tilt.h"

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/heading/attitude_steps.h"

namespace magcal::heading {
namespace {

constexpr int kN = 9;  // v (2), leaked velocity D (2), tilt error phi (2), residual bias (3)
using Vec = Eigen::Matrix<double, kN, 1>;
using Mat = Eigen::Matrix<double, kN, kN>;
constexpr double kMaxStepS = 1.0;  ///< longer gaps are not integrated

/// The inputs of the filter, shared by every pass.
struct Inputs {
  const std::vector<double>& t;
  const std::vector<Eigen::Vector3d>& step;  ///< the rate each step turns by
  const std::vector<Eigen::Vector3d>& acc;
  const TiltTrack& base;
};

/// One forward pass. The frame (almost inertial: heading free, started from the base tilt) is
/// integrated from the gyro; with `feedback` the filtered tilt error and residual bias are put
/// into the frame after every update and their states reset (an error-state filter), so the frame
/// never departs far from the truth, whatever the gyro's integration errors (BROAD's 28.57 Hz
/// files are picked from 285.7 Hz without an anti-alias filter; fast motion then turns the
/// integrated frame by tens of degrees, and without feedback the linear error model breaks).
/// Without feedback the frame is the gyro alone and the states hold the whole error.
struct ForwardPass {
  std::vector<Eigen::Quaterniond> q;  ///< the frame (after feedback at each sample)
  std::vector<Vec> xf, xp;            ///< filtered (after the reset) and predicted errors
  std::vector<Vec> injected;          ///< what the reset at each sample moved into the frame
  std::vector<Mat> Pf, Pp, F;
  double logLikelihood = 0;  ///< of the measurements, up to a constant
};

ForwardPass forwardPass(const Inputs& in, double angleRandomWalk, const VelocityAidedTiltOptions& o,
                        bool keep) {
  const std::size_t n = in.t.size();
  const double s2 = o.velocityStdMps * o.velocityStdMps;
  Vec x = Vec::Zero();
  Mat P = Mat::Zero();
  for (int k = 0; k < 2; ++k) {
    P(k, k) = s2, P(2 + k, 2 + k) = s2, P(k, 2 + k) = P(2 + k, k) = -s2;  // D(0) = -v(0)
    P(4 + k, 4 + k) = o.initialTiltStdRad * o.initialTiltStdRad;
  }
  for (int k = 6; k < 9; ++k) P(k, k) = o.initialBiasStdRadS * o.initialBiasStdRadS;
  Eigen::Matrix<double, 2, kN> H = Eigen::Matrix<double, 2, kN>::Zero();
  H.block<2, 2>(0, 0).setIdentity();
  H.block<2, 2>(0, 2).setIdentity();
  const Eigen::Matrix2d Rm = Eigen::Matrix2d::Identity() * o.velocityNoiseMps * o.velocityNoiseMps;
  ForwardPass pass;
  if (keep)
    pass.q.resize(n), pass.xf.resize(n), pass.xp.resize(n), pass.Pf.resize(n), pass.Pp.resize(n),
        pass.F.resize(n), pass.injected.assign(n, Vec::Zero());
  Eigen::Quaterniond q = fromEuler(0.0, in.base.tilt[0].pitchRad, in.base.tilt[0].rollRad);
  Eigen::Vector2d V = Eigen::Vector2d::Zero();  // integrated horizontal specific force, m/s
  Eigen::Vector3d fedBias = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    if (i > 0) {
      double dt = in.t[i] - in.t[i - 1];
      if (!(dt > 0 && dt < kMaxStepS)) dt = 0;
      const Eigen::Vector3d w = (in.step[i] - in.base.gyroBias[i] - fedBias) * dt;
      const double headingStep = (q * w).z();  // rotation about the frame's down over the step
      const double a = w.norm();
      if (a > 0) q = (q * Eigen::Quaterniond(Eigen::AngleAxisd(a, w / a))).normalized();
      V += dt * (q * in.acc[i]).head<2>();
      Mat A = Mat::Identity();
      const double decay = std::exp(-dt / o.velocityCorrelationS);
      // The velocity keeps its direction relative to the heading (a walker or a vehicle turning
      // carries its velocity round with it): rotate it by the heading increment of the step.
      const double dpsi = o.velocityTurnsWithHeading ? headingStep : 0.0;
      A.block<2, 2>(0, 0) << decay * std::cos(dpsi), -decay * std::sin(dpsi),
          decay * std::sin(dpsi), decay * std::cos(dpsi);
      A(2, 5) = -o.gravity * dt;                                     // D_x' = -g phi_y
      A(3, 4) = o.gravity * dt;                                      // D_y' = g phi_x
      A.block<2, 3>(4, 6) = dt * q.toRotationMatrix().topRows<2>();  // phi' = R db
      Mat Q = Mat::Zero();
      Q(0, 0) = Q(1, 1) = s2 * (1 - decay * decay);
      Q(4, 4) = Q(5, 5) = angleRandomWalk * angleRandomWalk * dt;
      for (int k = 6; k < 9; ++k) Q(k, k) = o.biasRandomWalk * o.biasRandomWalk * dt;
      x = A * x;
      P = A * P * A.transpose() + Q;
      if (keep) pass.F[i] = A;
    }
    if (keep) pass.xp[i] = x, pass.Pp[i] = P;
    const Eigen::Vector2d innovation = V - H * x;
    const Eigen::Matrix2d S = H * P * H.transpose() + Rm;
    pass.logLikelihood -=
        0.5 * (std::log(S.determinant()) + innovation.dot(S.ldlt().solve(innovation)));
    const Eigen::Matrix<double, kN, 2> K = P * H.transpose() * S.inverse();
    x += K * innovation;
    P = (Mat::Identity() - K * H) * P;
    P = 0.5 * (P + P.transpose());
    if (o.feedback) {
      // The true down in the frame is z + phi x z: turn the frame by -phi (about the frame's
      // axes) so that its down is that, and take the residual bias into the integration.
      const Eigen::Vector3d phi(x(4), x(5), 0.0);
      const double a = phi.norm();
      if (a > 0) q = (Eigen::Quaterniond(Eigen::AngleAxisd(-a, phi / a)) * q).normalized();
      fedBias += x.segment<3>(6);
      if (keep) pass.injected[i].segment<5>(4) = x.segment<5>(4);
      x.segment<2>(4).setZero();
      x.segment<3>(6).setZero();
    }
    if (keep) pass.q[i] = q, pass.xf[i] = x, pass.Pf[i] = P;
  }
  return pass;
}

/// Rauch-Tung-Striebel: the smoothed error means (the covariances are not needed). With feedback
/// each sample's states are relative to its frame after the reset, while the prediction of the
/// next sample is relative to that sample's frame before its reset: the smoothed error there is
/// put back into that frame (+ injected) before it is compared with the prediction.
std::vector<Vec> smoothedStates(const ForwardPass& p) {
  const std::size_t n = p.xf.size();
  std::vector<Vec> xs(n);
  xs[n - 1] = p.xf[n - 1];
  for (std::size_t k = n - 1; k-- > 0;)  // xs = xf + C (xs' - xp') with C = Pf F'^T Pp'^-1
    xs[k] =
        p.xf[k] + p.Pf[k] * (p.F[k + 1].transpose() *
                             p.Pp[k + 1].ldlt().solve(xs[k + 1] + p.injected[k + 1] - p.xp[k + 1]));
  return xs;
}

/// The angle random walk under which the integrated specific force is most likely.
double likeliestAngleRandomWalk(const Inputs& in, const VelocityAidedTiltOptions& o) {
  if (o.angleRandomWalkCandidates.empty()) return o.angleRandomWalk;
  double best = o.angleRandomWalkCandidates.front();
  double bestLikelihood = -std::numeric_limits<double>::infinity();
  for (double walk : o.angleRandomWalkCandidates) {
    const double l = forwardPass(in, walk, o, false).logLikelihood;
    if (l > bestLikelihood) best = walk, bestLikelihood = l;
  }
  return best;
}

}  // namespace

TiltTrack velocityAidedTilt(const std::vector<double>& t, const std::vector<Eigen::Vector3d>& gyr,
                            const std::vector<Eigen::Vector3d>& acc, const TiltTrack& base,
                            const VelocityAidedTiltOptions& o) {
  const std::size_t n = t.size();
  if (gyr.size() != n || acc.size() != n || base.tilt.size() != n || base.gyroBias.size() != n)
    throw std::invalid_argument("velocityAidedTilt: inputs differ in length");
  TiltTrack out = base;
  if (n < 2) return out;
  const std::vector<Eigen::Vector3d> step = o.twoSampleIntegration ? stepRates(gyr) : gyr;
  const Inputs in{t, step, acc, base};
  const ForwardPass pass = forwardPass(in, likeliestAngleRandomWalk(in, o), o, true);
  const std::vector<Vec> xs = smoothedStates(pass);
  const double w = o.weight;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d phi(xs[i](4), xs[i](5), 0.0);
    const Eigen::Vector3d downInFrame =
        Eigen::Vector3d::UnitZ() + phi.cross(Eigen::Vector3d::UnitZ());
    const Eigen::Vector3d down = (pass.q[i].conjugate() * downInFrame).normalized();
    const Eigen::Vector3d mixed = (w * down + (1 - w) * downInBody(base.tilt[i])).normalized();
    out.tilt[i] = tiltFromAccelerometer(-mixed);
  }
  return out;
}

}  // namespace magcal::heading
