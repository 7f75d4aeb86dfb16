#pragma once
// Closed-form (linear) fits of a quadric to the samples, from one pass that accumulates the 10x10
// scatter matrix of [x^2, y^2, z^2, 2yz, 2xz, 2xy, 2x, 2y, 2z, 1]. They give the starting point
// for the geometric refinement. Samples are centred and scaled first so that raw counts and large
// offsets do not ruin the conditioning.
#include <Eigen/Core>
#include <optional>
#include <vector>

namespace magcal {

/// calibrated = softIron (raw - hardIron), |calibrated| = fieldStrength, det(softIron) = 1.
struct EllipsoidEstimate {
  Eigen::Vector3d hardIron = Eigen::Vector3d::Zero();
  Eigen::Matrix3d softIron = Eigen::Matrix3d::Identity();
  double fieldStrength = 1.0;
};

/// Normalisation shared by all algebraic fits: p = (raw - centre) / scale.
struct Normalisation {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double scale = 1.0;
};
Normalisation normalisationOf(const std::vector<Eigen::Vector3d>& samples);

using Scatter = Eigen::Matrix<double, 10, 10>;
/// Sum of w v v^T over the normalised samples (weights optional, one per sample).
Scatter scatterOf(const std::vector<Eigen::Vector3d>& samples, const Normalisation& n,
                  const std::vector<double>* weights = nullptr);

/// Hard iron and radius only (W = I).
std::optional<EllipsoidEstimate> sphereFromScatter(const Scatter& s, const Normalisation& n);
/// Axis-aligned ellipsoid (MATLAB 'diag').
std::optional<EllipsoidEstimate> diagonalFromScatter(const Scatter& s, const Normalisation& n);
/// Li & Griffiths (2004) ellipsoid-specific fit, constraint 4J - I^2 = 1 (k = 4).
std::optional<EllipsoidEstimate> ellipsoidFromScatter(const Scatter& s, const Normalisation& n);

/// MotionCal's 10-element eigen fit (fUpdateCalibration10EIG), kept as a reference to compare
/// against: samples offset by the first one and divided by `typicalField` (MotionCal: 50 uT),
/// quadric vector [x^2, 2xy, 2xz, y^2, 2yz, z^2, x, y, z, 1] as the unit-norm eigenvector of the
/// smallest eigenvalue of the scatter matrix (no ellipsoid constraint), W = sqrt(A) at det 1.
/// In double rather than MotionCal's float; optional per-sample weights (MotionCal: none).
/// nullopt when the quadric is not an ellipsoid.
std::optional<EllipsoidEstimate> motionCal10Eig(const std::vector<Eigen::Vector3d>& samples,
                                                double typicalField = 50.0,
                                                const std::vector<double>* weights = nullptr);

}  // namespace magcal
