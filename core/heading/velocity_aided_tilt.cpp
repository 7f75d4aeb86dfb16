#include "core/heading/velocity_aided_tilt.h"

#include <Eigen/Geometry>
#include <cmath>
#include <stdexcept>

#include "core/heading/attitude_steps.h"

namespace magcal::heading {
namespace {

constexpr int kN = 9;  // v (2), leaked velocity D (2), tilt error phi (2), residual bias (3)
using Vec = Eigen::Matrix<double, kN, 1>;
using Mat = Eigen::Matrix<double, kN, kN>;
constexpr double kMaxStepS = 1.0;  ///< longer gaps are not integrated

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
  // Almost-inertial frame: the gyro alone from the base tilt at the first sample, heading 0.
  std::vector<Eigen::Quaterniond> q(n);
  std::vector<Eigen::Vector2d> V(n);  // integrated horizontal specific force, m/s
  std::vector<double> dts(n, 0.0), headingStep(n, 0.0);
  q[0] = fromEuler(0.0, base.tilt[0].pitchRad, base.tilt[0].rollRad);
  V[0].setZero();
  for (std::size_t i = 1; i < n; ++i) {
    double dt = t[i] - t[i - 1];
    if (!(dt > 0 && dt < kMaxStepS)) dt = 0;
    dts[i] = dt;
    const Eigen::Vector3d w = (step[i] - base.gyroBias[i]) * dt;
    const double a = w.norm();
    q[i] = a > 0 ? (q[i - 1] * Eigen::Quaterniond(Eigen::AngleAxisd(a, w / a))).normalized()
                 : q[i - 1];
    const Eigen::Vector3d f = q[i] * acc[i];
    V[i] = V[i - 1] + dt * f.head<2>();
    headingStep[i] = (q[i - 1] * w).z();  // rotation about the frame's down over the step
  }
  // Forward Kalman filter, measurement V = v + D + noise.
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
  std::vector<Vec> xf(n), xp(n);
  std::vector<Mat> Pf(n), Pp(n), F(n);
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
    Q(4, 4) = Q(5, 5) = o.angleRandomWalk * o.angleRandomWalk * dt;
    for (int k = 6; k < 9; ++k) Q(k, k) = o.biasRandomWalk * o.biasRandomWalk * dt;
    return std::make_pair(A, Q);
  };
  for (std::size_t i = 0; i < n; ++i) {
    if (i > 0) {
      const auto [A, Q] = transition(i);
      F[i] = A;
      x = A * x;
      P = A * P * A.transpose() + Q;
    }
    xp[i] = x, Pp[i] = P;
    const Eigen::Vector2d innovation = V[i] - H * x;
    const Eigen::Matrix2d S = H * P * H.transpose() + Rm;
    const Eigen::Matrix<double, kN, 2> K = P * H.transpose() * S.inverse();
    x += K * innovation;
    P = (Mat::Identity() - K * H) * P;
    P = 0.5 * (P + P.transpose());
    xf[i] = x, Pf[i] = P;
  }
  // Rauch-Tung-Striebel smoother.
  Vec xs = xf[n - 1];
  Mat Ps = Pf[n - 1];
  std::vector<Vec> xsAll(n);
  xsAll[n - 1] = xs;
  for (std::size_t k = n - 1; k-- > 0;) {
    const Mat C = Pf[k] * F[k + 1].transpose() * Pp[k + 1].inverse();
    xs = xf[k] + C * (xs - xp[k + 1]);
    Ps = Pf[k] + C * (Ps - Pp[k + 1]) * C.transpose();
    xsAll[k] = xs;
  }
  const double w = o.weight;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d phi(xsAll[i](4), xsAll[i](5), 0.0);
    const Eigen::Vector3d downInertial =
        Eigen::Vector3d::UnitZ() + phi.cross(Eigen::Vector3d::UnitZ());
    const Eigen::Vector3d down = (q[i].conjugate() * downInertial).normalized();
    const Eigen::Vector3d mixed = (w * down + (1 - w) * downInBody(base.tilt[i])).normalized();
    out.tilt[i] = tiltFromAccelerometer(-mixed);
  }
  return out;
}

}  // namespace magcal::heading
