#include "core/calibration/error_model.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>

namespace magcal {

Eigen::Matrix3d ErrorModel::misalignmentMatrix() const {
  Eigen::Matrix3d m;
  m << 1, 0, 0, -misalignment.z(), 1, 0, misalignment.y(), -misalignment.x(), 1;
  return m;
}

Eigen::Matrix3d ErrorModel::nonOrthogonalityMatrix() const {
  Eigen::Matrix3d m;
  m << std::cos(alpha) * std::cos(gamma), std::sin(alpha) * std::cos(beta), std::sin(gamma), 0,
      std::cos(beta), std::sin(beta), 0, 0, 1;
  return m;
}

Eigen::Matrix3d ErrorModel::distortion() const {
  return misalignmentMatrix() * nonOrthogonalityMatrix() * scale.asDiagonal() * softIron;
}

Eigen::Vector3d ErrorModel::forward(const Eigen::Vector3d& trueField) const {
  return distortion() * trueField + offset();
}

Eigen::Vector3d ErrorModel::inverse(const Eigen::Vector3d& reading) const {
  return distortion().inverse() * (reading - offset());
}

Calibration ErrorModel::calibration(double fieldStrength, const std::string& unit) const {
  Calibration c;
  c.hardIron = offset();
  c.softIron = symmetricForm(distortion().inverse());
  c.fieldStrength = fieldStrength;
  c.unit = unit;
  return c;
}

Eigen::Matrix3d symmetricSqrt(const Eigen::Matrix3d& spd) {
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(0.5 * (spd + spd.transpose()));
  const Eigen::Vector3d roots = eig.eigenvalues().cwiseMax(0.0).cwiseSqrt();
  return eig.eigenvectors() * roots.asDiagonal() * eig.eigenvectors().transpose();
}

Eigen::Matrix3d symmetricForm(const Eigen::Matrix3d& correction) {
  return symmetricSqrt(correction.transpose() * correction);
}

Eigen::Matrix3d upperTriangularForm(const Eigen::Matrix3d& correction) {
  const Eigen::Matrix3d a = correction.transpose() * correction;
  // Eigen's LLT gives lower L with A = L L^T; we want upper U with A = U^T U, so U = L^T.
  Eigen::Matrix3d u = a.llt().matrixU();
  for (int i = 0; i < 3; ++i)
    if (u(i, i) < 0) u.row(i) *= -1.0;
  return u;
}

InstrumentParameters decomposeUpperTriangular(const Eigen::Matrix3d& upperCorrection) {
  const Eigen::Matrix3d k = upperCorrection.inverse();  // K = C_k C_d, upper triangular
  InstrumentParameters p;
  p.scale.z() = k(2, 2);
  p.scale.y() = std::hypot(k(1, 1), k(1, 2));
  p.beta = std::atan2(k(1, 2), k(1, 1));
  // Row 0 is kx (cos a cos g, sin a cos b, sin g). With t = kx^2 the identity cos^2 a + sin^2 a = 1
  // reads K00^2 / (t - K02^2) + K01^2 / (t cos^2 b) = 1, monotone in t: bisect.
  const double c00 = k(0, 0) * k(0, 0), c01 = k(0, 1) * k(0, 1) / std::pow(std::cos(p.beta), 2);
  const double c02 = k(0, 2) * k(0, 2);
  double lo = c02, hi = c02 + c00 + c01 + 1e-300;
  for (int iter = 0; iter < 200 && hi - lo > 1e-16 * hi; ++iter) {
    const double t = 0.5 * (lo + hi);
    const double f = c00 / (t - c02) + c01 / t - 1.0;
    (f > 0 ? lo : hi) = t;
  }
  const double kx = std::sqrt(0.5 * (lo + hi));
  p.gamma = std::asin(std::clamp(k(0, 2) / kx, -1.0, 1.0));
  p.alpha = std::atan2(k(0, 1) / (kx * std::cos(p.beta)), k(0, 0) / std::sqrt(kx * kx - c02));
  p.scale.x() = kx;
  return p;
}

Eigen::Matrix3d composeUpperTriangular(const InstrumentParameters& p) {
  Eigen::Matrix3d k;
  k << p.scale.x() * std::cos(p.alpha) * std::cos(p.gamma),
      p.scale.x() * std::sin(p.alpha) * std::cos(p.beta), p.scale.x() * std::sin(p.gamma), 0,
      p.scale.y() * std::cos(p.beta), p.scale.y() * std::sin(p.beta), 0, 0, p.scale.z();
  return k.inverse();
}

}  // namespace magcal
