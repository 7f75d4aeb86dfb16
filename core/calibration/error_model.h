#pragma once
// The paper's sensor error model, G' = C' G0 + O' + n with C' = C_a C_d C_k C_b and O' = O + B_H,
// and the decomposition of a fitted correction into its physical parameters and back.
// An ellipsoid fixes the correction W only up to a rotation: the symmetric W is what is applied
// (it does not turn the sensor frame); the upper-triangular U = Q W is the paper's K^-1, from which
// kx, ky, kz, alpha, beta, gamma follow uniquely.
#include <Eigen/Core>

#include "core/calibration/calibration.h"

namespace magcal {

struct ErrorModel {
  Eigen::Vector3d misalignment = Eigen::Vector3d::Zero();   ///< ax, ay, az, rad (small angles)
  double alpha = 0.0, beta = 0.0, gamma = 0.0;              ///< non-orthogonality, rad
  Eigen::Vector3d scale = Eigen::Vector3d::Ones();          ///< kx, ky, kz
  Eigen::Matrix3d softIron = Eigen::Matrix3d::Identity();   ///< C_b
  Eigen::Vector3d zeroBias = Eigen::Vector3d::Zero();       ///< O
  Eigen::Vector3d hardIronField = Eigen::Vector3d::Zero();  ///< B_H
  double noiseSigma = 0.0;                                  ///< per axis, reading units

  [[nodiscard]] Eigen::Matrix3d misalignmentMatrix() const;      ///< C_a
  [[nodiscard]] Eigen::Matrix3d nonOrthogonalityMatrix() const;  ///< C_d
  [[nodiscard]] Eigen::Matrix3d distortion() const;              ///< C' = C_a C_d C_k C_b
  [[nodiscard]] Eigen::Vector3d offset() const { return zeroBias + hardIronField; }

  /// True field (sensor frame) to reading, without noise.
  [[nodiscard]] Eigen::Vector3d forward(const Eigen::Vector3d& trueField) const;
  /// Reading to true field: C'^-1 (reading - O').
  [[nodiscard]] Eigen::Vector3d inverse(const Eigen::Vector3d& reading) const;
  /// The observable part: symmetric W and b with |W (raw - b)| = |G0|, fieldStrength as given.
  [[nodiscard]] Calibration calibration(double fieldStrength, const std::string& unit = "uT") const;
};

/// Symmetric positive-definite square root of a symmetric positive-definite matrix.
Eigen::Matrix3d symmetricSqrt(const Eigen::Matrix3d& spd);

/// The symmetric correction with the same ellipsoid as W (W^T W = S^2).
Eigen::Matrix3d symmetricForm(const Eigen::Matrix3d& correction);

/// Upper-triangular correction U with U^T U = W^T W and a positive diagonal (Cholesky form).
Eigen::Matrix3d upperTriangularForm(const Eigen::Matrix3d& correction);

/// kx, ky, kz, alpha, beta, gamma of K = U^-1 = C_k C_d written out (angles in rad).
struct InstrumentParameters {
  Eigen::Vector3d scale = Eigen::Vector3d::Ones();
  double alpha = 0.0, beta = 0.0, gamma = 0.0;
};
InstrumentParameters decomposeUpperTriangular(const Eigen::Matrix3d& upperCorrection);
/// The inverse of decomposeUpperTriangular: U = (C_d C_k)^-1 in the written-out upper form.
Eigen::Matrix3d composeUpperTriangular(const InstrumentParameters& parameters);

}  // namespace magcal
