#include "core/calibration/dip_calibration.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "core/calibration/dip_fit.h"

namespace magcal {
namespace {
constexpr double kDeg = 180.0 / 3.14159265358979323846;

// De-clustering for the dip fit: only regions holding more than `factor` times the median count
// of the occupied regions (a unit resting in one pose) share that count's weight. A cap of
// directions fills its few edge regions partly, so the fit's 2x rule would down-weight evenly
// spread samples there and throw information away (tilt30 N=650: 0.206 vs 0.178 deg).
std::vector<double> restWeights(const std::vector<Eigen::Vector3d>& samples,
                                const Eigen::Vector3d& centre, double factor) {
  const std::vector<int> region = regionsOf(samples, centre);
  std::array<int, 100> counts{};
  for (int r : region) ++counts[static_cast<std::size_t>(r)];
  std::vector<int> occupied;
  for (int c : counts)
    if (c > 0) occupied.push_back(c);
  std::nth_element(occupied.begin(), occupied.begin() + occupied.size() / 2, occupied.end());
  const double cap = factor * occupied[occupied.size() / 2];
  std::vector<double> w(samples.size(), 1.0);
  bool any = false;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const int c = counts[static_cast<std::size_t>(region[i])];
    if (c > cap) {
      w[i] = cap / c;
      any = true;
    }
  }
  if (!any) w.clear();
  return w;
}
}  // namespace

std::optional<FitResult> fitNarrowWithDip(const std::vector<Eigen::Vector3d>& samples,
                                          const FitOptions& options,
                                          const fit::RefineOptions& fullOptions,
                                          const fit::Refined& fullFit,
                                          const Observability& observability, std::string& why) {
  fit::DipFitOptions o;
  // Only real priors (plausible shape, weak centre, WMM strength): no anchor from the same data.
  o.priors = fullOptions.reportedPriors.value_or(fullOptions.priors);
  const std::vector<double> weights = restWeights(samples, fullFit.theta.head<3>(), 4.0);
  o.weights = weights.empty() ? nullptr : &weights;
  o.robust = options.robust;
  o.cancelled = options.cancelled;
  fit::DipFitted dip;
  try {
    dip = fit::fitWithDip(samples, options.accelerometer, fullFit.theta, o);
  } catch (const std::invalid_argument& e) {
    why = e.what();
    return std::nullopt;
  }
  // An accelerometer that does not see gravity (motion, wrong time alignment) scatters the
  // vertical component far beyond the magnetometer noise (and beyond 0.5 % of R, so noise-free
  // data are not judged by rounding): do not trust it then.
  const double magSigma = std::max(fullFit.sigmaEstimate, 1e-9 * dip.theta(3));
  if (dip.sigmaVertical > std::max(4.0 * magSigma, 0.005 * dip.theta(3))) {
    std::ostringstream s;
    s.precision(3);
    s << "accelerometer not used for the dip fit: the field's vertical component scatters by "
      << dip.sigmaVertical << " " << options.unit << " (magnetometer noise " << magSigma << ")";
    why = s.str();
    return std::nullopt;
  }

  // Hand summarise() the marginal information of (b, R, shape) with no priors to subtract.
  fit::Refined refined;
  refined.theta = dip.theta;
  refined.information = dip.covariance.ldlt().solve(fit::Matrix9::Identity());
  refined.information = 0.5 * (refined.information + refined.information.transpose()).eval();
  refined.residualRms = dip.residualRms;
  refined.sigmaEstimate = 1.0;
  refined.iterations = dip.iterations;
  refined.termination = "joint dip fit, " + dip.termination;
  refined.downweighted = options.robust ? dip.downweighted : 0;
  fit::RefineOptions ro = fullOptions;
  ro.shape = fit::Shape::Full;
  ro.noiseSigma = 1.0;
  ro.priors.sigma.setZero();
  ro.reportedPriors.reset();
  FitResult r = summarise(samples, options, FitModel::Full, ro, refined, observability);

  AccelerometerAlignment& a = r.accelerometerAlignment;
  a.used = true;
  a.rotation = dip.rotation;
  a.rotationDeg = dip.rotationVector * kDeg;
  a.rotationSigmaDeg = dip.rotationCovariance.diagonal().cwiseMax(0.0).cwiseSqrt() * kDeg;
  a.dipDeg = std::atan2(std::abs(dip.vertical), dip.horizontal) * kDeg;
  a.dipSigmaDeg = dip.dipSigma * kDeg;
  const double scale = r.calibration.fieldStrength / dip.theta(3);  // det-pinned units
  a.verticalComponent = dip.vertical * scale;
  a.gravity = dip.gravity;
  a.downweighted = dip.downweighted;
  a.verticalSigma = dip.sigmaVertical * scale;
  a.horizontalSigma = dip.sigmaHorizontal * scale;
  for (auto& w : r.verdict.warnings)
    if (w.rfind("narrow tilt", 0) == 0) {
      std::ostringstream s;
      s.setf(std::ios::fixed);
      s.precision(2);
      s << "narrow tilt: sample directions cover only a cap of the sphere; fitted jointly with "
           "the accelerometer's constant dip ("
        << a.dipDeg << " +- " << a.dipSigmaDeg << " deg); the applied W is symmetric, the "
        << "magnetometer-to-accelerometer rotation Q (" << dip.rotationVector.norm() * kDeg
        << " deg) is reported beside it";
      w = s.str();
    }
  if (!options.robust && dip.downweighted > 0)
    r.verdict.warnings.push_back(std::to_string(dip.downweighted) +
                                 " samples down-weighted in the dip fit (accelerometer off "
                                 "gravity: motion or jerks)");
  return r;
}

}  // namespace magcal
