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

/// The gyro alone integrated from the base tilt at the first sample, heading 0.
struct InertialFrame {
  std::vector<Eigen::Quaterniond> q;
  std::vector<Eigen::Vector2d> V;  ///< integrated horizontal specific force, m/s
  std::vector<double> dts, headingStep;
};

InertialFrame integrateFrame(const std::vector<double>& t, const std::vector<Eigen::Vector3d>& gyr,
                             const std::vector<Eigen::Vector3d>& acc, const TiltTrack& base,
                             const VelocityAidedTiltOptions& o) {
  const std::size_t n = t.size();
  const std::vector<Eigen::Vector3d> step = o.twoSampleIntegration ? stepRates(gyr) : gyr;
  InertialFrame f;
  f.q.resize(n), f.V.resize(n), f.dts.assign(n, 0.0), f.headingStep.assign(n, 0.0);
  f.q[0] = fromEuler(0.0, base.tilt[0].pitchRad, base.tilt[0].rollRad);
  f.V[0].setZero();
  for (std::size_t i = 1; i < n; ++i) {
    double dt = t[i] - t[i - 1];
    if (!(dt > 0 && dt < kMaxStepS)) dt = 0;
    f.dts[i] = dt;
    const Eigen::Vector3d w = (step[i] - base.gyroBias[i]) * dt;
    const double a = w.norm();
    f.q[i] = a > 0 ? (f.q[i - 1] * Eigen::Quaterniond(Eigen::AngleAxisd(a, w / a))).normalized()
                   : f.q[i - 1];
    f.V[i] = f.V[i - 1] + dt * (f.q[i] * acc[i]).head<2>();
    f.headingStep[i] = (f.q[i - 1] * w).z();  // rotation about the frame's down over the step
  }
  return f;
}

struct ForwardPass {
  std::vector<Vec> xf, xp;
  std::vector<Mat> Pf, Pp, F;
  double logLikelihood = 0;  ///< of the measurements, up to a constant
};

/// The Kalman filter over the frame's velocity, measurement V = v + D + noise. With `keep` false
/// only the likelihood is computed (nothing stored per sample).
ForwardPass forwardPass(const InertialFrame& frame, double angleRandomWalk,
                        const VelocityAidedTiltOptions& o, bool keep) {
  const std::vector<Eigen::Vector2d>& V = frame.V;
  const std::vector<double>& dts = frame.dts;
  const std::vector<double>& headingStep = frame.headingStep;
  const std::vector<Eigen::Quaterniond>& q = frame.q;
  const std::size_t n = V.size();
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
    pass.xf.resize(n), pass.xp.resize(n), pass.Pf.resize(n), pass.Pp.resize(n), pass.F.resize(n);
  auto transition = [&](std::size_t i) {
    const double dt = dts[i];
    Mat A = Mat::Identity();
    const double decay = std::exp(-dt / o.velocityCorrelationS);
    // The velocity keeps its direction relative to the heading (a walker or a vehicle turning
    // carries its velocity round with it): rotate it by the heading increment of the step.
    const double dpsi = o.velocityTurnsWithHeading ? headingStep[i] : 0.0;
    A.block<2, 2>(0, 0) << decay * std::cos(dpsi), -decay * std::sin(dpsi), decay * std::sin(dpsi),
        decay * std::cos(dpsi);
    A(2, 5) = -o.gravity * dt;                                        // D_x' = -g phi_y
    A(3, 4) = o.gravity * dt;                                         // D_y' = g phi_x
    A.block<2, 3>(4, 6) = dt * q[i].toRotationMatrix().topRows<2>();  // phi' = R db
    Mat Q = Mat::Zero();
    Q(0, 0) = Q(1, 1) = s2 * (1 - decay * decay);
    Q(4, 4) = Q(5, 5) = angleRandomWalk * angleRandomWalk * dt;
    for (int k = 6; k < 9; ++k) Q(k, k) = o.biasRandomWalk * o.biasRandomWalk * dt;
    return std::make_pair(A, Q);
  };
  for (std::size_t i = 0; i < n; ++i) {
    if (i > 0) {
      const auto [A, Q] = transition(i);
      if (keep) pass.F[i] = A;
      x = A * x;
      P = A * P * A.transpose() + Q;
    }
    if (keep) pass.xp[i] = x, pass.Pp[i] = P;
    const Eigen::Vector2d innovation = V[i] - H * x;
    const Eigen::Matrix2d S = H * P * H.transpose() + Rm;
    pass.logLikelihood -=
        0.5 * (std::log(S.determinant()) + innovation.dot(S.ldlt().solve(innovation)));
    const Eigen::Matrix<double, kN, 2> K = P * H.transpose() * S.inverse();
    x += K * innovation;
    P = (Mat::Identity() - K * H) * P;
    P = 0.5 * (P + P.transpose());
    if (keep) pass.xf[i] = x, pass.Pf[i] = P;
  }
  return pass;
}

/// Rauch-Tung-Striebel: the smoothed state means (the covariances are not needed).
std::vector<Vec> smoothedStates(const ForwardPass& p) {
  const std::size_t n = p.xf.size();
  std::vector<Vec> xs(n);
  xs[n - 1] = p.xf[n - 1];
  for (std::size_t k = n - 1; k-- > 0;)  // xs = xf + C (xs' - xp') with C = Pf F'^T Pp'^-1
    xs[k] = p.xf[k] +
            p.Pf[k] * (p.F[k + 1].transpose() * p.Pp[k + 1].ldlt().solve(xs[k + 1] - p.xp[k + 1]));
  return xs;
}

/// The angle random walk under which the integrated specific force is most likely.
double likeliestAngleRandomWalk(const InertialFrame& frame, const VelocityAidedTiltOptions& o) {
  if (o.angleRandomWalkCandidates.empty()) return o.angleRandomWalk;
  double best = o.angleRandomWalkCandidates.front();
  double bestLikelihood = -std::numeric_limits<double>::infinity();
  for (double walk : o.angleRandomWalkCandidates) {
    const double l = forwardPass(frame, walk, o, false).logLikelihood;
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
  const InertialFrame frame = integrateFrame(t, gyr, acc, base, o);
  const std::vector<Vec> xsAll =
      smoothedStates(forwardPass(frame, likeliestAngleRandomWalk(frame, o), o, true));
  const double w = o.weight;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d phi(xsAll[i](4), xsAll[i](5), 0.0);
    const Eigen::Vector3d downInertial =
        Eigen::Vector3d::UnitZ() + phi.cross(Eigen::Vector3d::UnitZ());
    const Eigen::Vector3d down = (frame.q[i].conjugate() * downInertial).normalized();
    const Eigen::Vector3d mixed = (w * down + (1 - w) * downInBody(base.tilt[i])).normalized();
    out.tilt[i] = tiltFromAccelerometer(-mixed);
  }
  return out;
}

}  // namespace magcal::heading
