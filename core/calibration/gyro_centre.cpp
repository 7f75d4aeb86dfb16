#include "core/calibration/gyro_centre.h"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <cmath>
#include <cstdio>

namespace magcal {

GyroCentre applyGyroCentrePrior(const std::vector<Eigen::Vector3d>& samples,
                                const FitOptions& options, fit::Priors& priors,
                                const EllipsoidEstimate& full, const Observability& obs) {
  GyroCentre g;
  if (options.gyroscope.empty()) return g;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(full.softIron, Eigen::EigenvaluesOnly);
  const double ratio = eig.eigenvalues().maxCoeff() / eig.eigenvalues().minCoeff();
  const Eigen::Matrix3d shape =
      obs.narrow() || !(ratio < 1.5) ? Eigen::Matrix3d::Identity() : full.softIron;
  std::string why;
  // With m' = W m and b' = W b the equation is the plain one: estimate b', map it back.
  const bool identity = shape.isIdentity(0.0);
  std::vector<Eigen::Vector3d> corrected;
  if (!identity) {
    corrected.reserve(samples.size());
    for (const auto& m : samples) corrected.push_back(shape * m);
  }
  g.estimate = estimateGyroHardIron(identity ? samples : corrected, options.gyroscope, options.time,
                                    {}, &why);
  if (!g.estimate) {
    g.note = "gyroscope not used for the hard iron: " + why;
    return g;
  }
  if (!identity) {
    const Eigen::Matrix3d inverse = shape.inverse();
    g.estimate->hardIron = inverse * g.estimate->hardIron;
    g.estimate->covariance = inverse * g.estimate->covariance * inverse.transpose();
  }
  // The two estimates are independent (rotation vs. sphere), so the centre prior simply carries
  // the gyroscope's estimate and 1-sigma; the fit weighs it against the ellipsoid's own.
  const GyroHardIron& e = *g.estimate;
  const Eigen::Vector3d sigma = e.covariance.diagonal().cwiseSqrt();
  priors.mean.head<3>() = e.hardIron;
  priors.sigma.head<3>() = sigma;
  char text[256];
  std::snprintf(text, sizeof text,
                "hard iron prior from the gyroscope: (%.3g, %.3g, %.3g) +- (%.2g, %.2g, %.2g), "
                "magnetometer %s the gyroscope by %.1f ms",
                e.hardIron.x(), e.hardIron.y(), e.hardIron.z(), sigma.x(), sigma.y(), sigma.z(),
                e.lagSeconds <= 0 ? "lags" : "leads", 1000.0 * std::abs(e.lagSeconds));
  g.note = text;
  return g;
}

}  // namespace magcal
