#pragma once
// Hard iron from the gyroscope, independent of the shape and coverage of the ellipsoid.
// For a constant hard iron b the body-frame field m - b only turns with the sensor,
// d(m - b)/dt = -omega x (m - b). Integrated over a short span (about 0.15 s) with the
// rotation Phi from the gyroscope:
//   m(t2) - Phi m(t1) = (I - Phi) b,
// which is linear in b and needs rotation about two axes, not coverage of the sphere. The span
// avoids differentiating noisy samples (BROAD 32: 10 s windows agree within 0.2 uT). The
// relative latency of magnetometer and gyroscope matters at speed (BROAD 32: 0.4 sample moves
// the centre by 0.5 uT), so it is estimated as the lag that minimises the residual.
#include <Eigen/Core>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace magcal {

struct GyroHardIron {
  Eigen::Vector3d hardIron = Eigen::Vector3d::Zero();    ///< input units
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();  ///< formal, from the residuals
  double lagSeconds = 0.0;   ///< gyroscope time offset: m(t) pairs with omega(t + lag)
  double spanSeconds = 0.0;  ///< t2 - t1 of one equation
  double residualRms = 0.0;  ///< |m(t2) - b - Phi (m(t1) - b)|, input units
  double excitation = 0.0;   ///< smallest eigenvalue of the mean (I - Phi)^T (I - Phi)
  std::size_t used = 0;      ///< equations (sample pairs) used
};

struct GyroHardIronOptions {
  double spanSeconds = 0.15;     ///< rotation span of one equation (at least one sample)
  double maxLagSamples = 2.0;    ///< lag searched within +- this many sample intervals
  double minExcitation = 0.002;  ///< rotation about two axes (0.002: about 2.5 deg per span)
  std::size_t minSamples = 50;
};

/// Estimate from magnetometer samples (any unit), gyroscope (rad/s, same frame) and time
/// stamps (s, increasing). Throws InputError when the sizes differ, a value is not finite or
/// time does not increase; returns nullopt (with the reason in *whyNot) when the rotation does
/// not determine b.
std::optional<GyroHardIron> estimateGyroHardIron(const std::vector<Eigen::Vector3d>& mag,
                                                 const std::vector<Eigen::Vector3d>& gyro,
                                                 const std::vector<double>& time,
                                                 const GyroHardIronOptions& options = {},
                                                 std::string* whyNot = nullptr);

}  // namespace magcal
