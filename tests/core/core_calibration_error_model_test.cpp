// The paper's error model: forward and inverse agree, the symmetric and upper-triangular forms
// describe the same ellipsoid, and the decomposition recovers kx, ky, kz, alpha, beta, gamma.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <cmath>

#include "core/calibration/error_model.h"

namespace magcal {
namespace {

constexpr double kRad = M_PI / 180.0;

ErrorModel instrumentOnly() {
  ErrorModel m;
  m.alpha = 1.2 * kRad;
  m.beta = -0.7 * kRad;
  m.gamma = 2.0 * kRad;
  m.scale = Eigen::Vector3d(1.05, 0.96, 1.02);
  m.zeroBias = Eigen::Vector3d(3, -4, 5);
  m.hardIronField = Eigen::Vector3d(10, 20, -30);
  return m;
}

TEST(ErrorModel, ForwardAndInverseRoundTrip) {
  ErrorModel m = instrumentOnly();
  m.misalignment = Eigen::Vector3d(0.01, -0.02, 0.015);
  m.softIron << 1.0, 0.03, 0.0, 0.02, 0.98, -0.01, 0.0, 0.01, 1.01;
  const Eigen::Vector3d g0(20, -5, 40);
  const Eigen::Vector3d reading = m.forward(g0);
  EXPECT_LT((m.inverse(reading) - g0).norm(), 1e-12);
  EXPECT_LT((reading - (m.distortion() * g0 + Eigen::Vector3d(13, 16, -25))).norm(), 1e-12);
}

TEST(ErrorModel, ObservableCalibrationMapsReadingsOntoTheSphere) {
  ErrorModel m = instrumentOnly();
  m.softIron << 1.0, 0.03, 0.01, 0.03, 0.98, -0.01, 0.01, -0.01, 1.01;
  const Calibration c = m.calibration(50.0);
  EXPECT_LT((c.softIron - c.softIron.transpose()).norm(), 1e-12);
  for (int k = 0; k < 20; ++k) {
    const Eigen::Vector3d g0 =
        50.0 * Eigen::Vector3d(std::cos(k), std::sin(k * 1.7), std::cos(k * 0.3)).normalized();
    EXPECT_NEAR(c.apply(m.forward(g0)).norm(), 50.0, 1e-9);
  }
}

TEST(ErrorModel, UpperTriangularFormRecoversPhysicalParameters) {
  const ErrorModel m = instrumentOnly();
  // The instrument-only K = C_d C_k... the paper writes K = C_k C_d out as an upper triangle.
  InstrumentParameters truth;
  truth.scale = m.scale;
  truth.alpha = m.alpha;
  truth.beta = m.beta;
  truth.gamma = m.gamma;
  const Eigen::Matrix3d u = composeUpperTriangular(truth);
  // Any rotation of the correction describes the same ellipsoid.
  const Eigen::Matrix3d rotation =
      Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  const Eigen::Matrix3d symmetric = symmetricForm(rotation * u);
  EXPECT_LT((symmetric - symmetric.transpose()).norm(), 1e-12);
  const Eigen::Matrix3d back = upperTriangularForm(symmetric);
  EXPECT_LT((back - u).norm(), 1e-12);
  const InstrumentParameters p = decomposeUpperTriangular(back);
  EXPECT_LT((p.scale - truth.scale).norm(), 1e-10);
  EXPECT_NEAR(p.alpha, truth.alpha, 1e-10);
  EXPECT_NEAR(p.beta, truth.beta, 1e-10);
  EXPECT_NEAR(p.gamma, truth.gamma, 1e-10);
  // K written out is upper triangular with the paper's entries.
  const Eigen::Matrix3d k = u.inverse();
  EXPECT_NEAR(k(0, 0), 1.05 * std::cos(m.alpha) * std::cos(m.gamma), 1e-12);
  EXPECT_NEAR(k(1, 2), 0.96 * std::sin(m.beta), 1e-12);
  EXPECT_NEAR(k(1, 0), 0.0, 1e-15);
}

TEST(ErrorModel, SymmetricSqrtSquaresBack) {
  Eigen::Matrix3d a;
  a << 4, 1, 0.5, 1, 3, 0.2, 0.5, 0.2, 2;
  const Eigen::Matrix3d s = symmetricSqrt(a);
  EXPECT_LT((s * s - a).norm(), 1e-12);
}

}  // namespace
}  // namespace magcal
