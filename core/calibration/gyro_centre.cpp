#include "core/calibration/gyro_centre.h"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdio>

namespace magcal {

GyroCentre applyGyroCentrePrior(const std::vector<Eigen::Vector3d>& samples,
                                const FitOptions& options, fit::Priors& priors,
                                const EllipsoidEstimate& full) {
  GyroCentre g;
  if (options.gyroscope.empty()) return g;
  char text[256];
  // The equation is taken in the raw frame: it holds for W (m - b), and 5 % soft iron ignored
  // biases b by 1.4 uT. Taking it in the ellipsoid's symmetric frame made BROAD 01/04 worse
  // (1.84 -> 1.97, 1.74 -> 2.05 deg): that frame is not the gyroscope's. So it is only used
  // where the algebraic ellipsoid is near a sphere (BROAD 1.03..1.04).
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(full.softIron, Eigen::EigenvaluesOnly);
  const double ratio = eig.eigenvalues().maxCoeff() / eig.eigenvalues().minCoeff();
  if (!(ratio < kGyroCentreMaxAxisRatio)) {
    std::snprintf(text, sizeof text,
                  "gyroscope not used for the hard iron: the ellipsoid's axis ratio %.3f is above "
                  "%.2f, soft iron would bias the rotation equation",
                  ratio, kGyroCentreMaxAxisRatio);
    g.note = text;
    return g;
  }
  std::string why;
  g.estimate = estimateGyroHardIron(samples, options.gyroscope, options.time, {}, &why);
  if (!g.estimate) {
    g.note = "gyroscope not used for the hard iron: " + why;
    return g;
  }
  // The two estimates are independent (rotation vs. sphere), so the centre prior simply carries
  // the gyroscope's estimate and 1-sigma; the fit weighs it against the ellipsoid's own.
  const GyroHardIron& e = *g.estimate;
  const Eigen::Vector3d sigma = e.covariance.diagonal().cwiseSqrt();
  priors.mean.head<3>() = e.hardIron;
  priors.sigma.head<3>() = sigma;
  std::snprintf(text, sizeof text,
                "hard iron prior from the gyroscope: (%.3g, %.3g, %.3g) +- (%.2g, %.2g, %.2g), "
                "magnetometer %s the gyroscope by %.1f ms",
                e.hardIron.x(), e.hardIron.y(), e.hardIron.z(), sigma.x(), sigma.y(), sigma.z(),
                e.lagSeconds <= 0 ? "lags" : "leads", 1000.0 * std::abs(e.lagSeconds));
  g.note = text;
  return g;
}

}  // namespace magcal
