#include "core/calibration/fit_quality.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>

#include "core/calibration/coverage.h"
#include "core/calibration/error_model.h"

namespace magcal {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = 180.0 / kPi;
constexpr int kHeadings = 16;
using namespace verdict_limits;

// Everything reported, as a function of theta, so one numerical Jacobian propagates the
// covariance to all of it: b(3), R, W(9, row-major), kx ky kz alpha beta gamma, heading errors.
constexpr int kOut = 3 + 1 + 9 + 6 + kHeadings;
using Outputs = Eigen::Matrix<double, kOut, 1>;

struct HeadingProbe {
  std::vector<Eigen::Vector3d> raw;  // readings of level headings under the fitted model
  std::vector<double> heading;       // their true heading, rad
};

HeadingProbe probeFor(const fit::Theta& theta, fit::Shape shape, double dipDeg) {
  HeadingProbe probe;
  const Eigen::Matrix3d winv = fit::softIronOf(theta, shape).inverse();
  const double dip = dipDeg / kDeg;
  for (int k = 0; k < kHeadings; ++k) {
    const double psi = 2 * kPi * k / kHeadings;
    // Body frame x forward, y right, z down; heading clockwise from north.
    const Eigen::Vector3d cal =
        theta(3) * Eigen::Vector3d(std::cos(dip) * std::cos(psi), -std::cos(dip) * std::sin(psi),
                                   std::sin(dip));
    probe.raw.push_back(winv * cal + theta.head<3>());
    probe.heading.push_back(psi);
  }
  return probe;
}

double wrapPi(double a) { return std::remainder(a, 2 * kPi); }

Outputs outputsOf(const fit::Theta& theta, fit::Shape shape, const HeadingProbe& probe) {
  Outputs o;
  const Eigen::Matrix3d w0 = fit::softIronOf(theta, shape);
  const double c = 1.0 / std::cbrt(w0.determinant());
  const Eigen::Matrix3d w = c * w0;
  o.head<3>() = theta.head<3>();
  o(3) = c * theta(3);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) o(4 + 3 * i + j) = w(i, j);
  const InstrumentParameters p = decomposeUpperTriangular(upperTriangularForm(w));
  o.segment<3>(13) = p.scale;
  o(16) = p.alpha;
  o(17) = p.beta;
  o(18) = p.gamma;
  for (int k = 0; k < kHeadings; ++k) {
    const Eigen::Vector3d cal = w * (probe.raw[k] - theta.head<3>());
    o(19 + k) = wrapPi(std::atan2(-cal.y(), cal.x()) - probe.heading[k]);
  }
  return o;
}

std::string fmt(double v, int precision = 3) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(precision);
  s << v;
  return s.str();
}

struct RadiusRange {
  double low, high, offsetLimit;
};
std::optional<RadiusRange> plausibleRange(const std::string& unit) {
  // MotionCal accepts 22..67 uT; ArduPilot's offset limit is 1800 mG.
  if (unit == "uT") return RadiusRange{22, 67, 180};
  if (unit == "mG" || unit == "mGauss") return RadiusRange{220, 670, 1800};
  if (unit == "G" || unit == "gauss" || unit == "Gauss") return RadiusRange{0.22, 0.67, 1.8};
  if (unit == "nT") return RadiusRange{22000, 67000, 180000};
  return std::nullopt;
}

}  // namespace

double headingDifferenceDeg(const Calibration& other, const Calibration& reference, double dipDeg) {
  const Eigen::Matrix3d winv = reference.softIron.inverse();
  const double dip = dipDeg / kDeg;
  double ss = 0;
  for (int k = 0; k < 360; ++k) {
    const double psi = 2 * kPi * k / 360;
    const Eigen::Vector3d cal(std::cos(dip) * std::cos(psi), -std::cos(dip) * std::sin(psi),
                              std::sin(dip));
    const Eigen::Vector3d raw = winv * (reference.fieldStrength * cal) + reference.hardIron;
    const Eigen::Vector3d a = other.apply(raw);
    const double e = wrapPi(std::atan2(-a.y(), a.x()) - std::atan2(-cal.y(), cal.x()));
    ss += e * e;
  }
  return std::sqrt(ss / 360) * kDeg;
}

double recordedHeadingDifferenceDeg(const Calibration& a, const Calibration& b,
                                    const std::vector<Eigen::Vector3d>& samples,
                                    const std::vector<double>& weights,
                                    const std::vector<Eigen::Vector3d>& accelerometer,
                                    double dipDeg, std::size_t maxSamples) {
  const std::size_t stride = std::max<std::size_t>(1, samples.size() / maxSamples);
  const bool gravity = accelerometer.size() == samples.size();
  const double toHeading = 1.0 / (std::sqrt(2.0) * std::cos(dipDeg / kDeg));
  double ss = 0, sw = 0;
  for (std::size_t i = 0; i < samples.size(); i += stride) {
    const double w = weights.empty() ? 1.0 : weights[i];
    const Eigen::Vector3d fa = a.apply(samples[i]), fb = b.apply(samples[i]);
    double e = 0;
    if (gravity && accelerometer[i].norm() > 0) {
      const Eigen::Vector3d n = accelerometer[i].normalized();
      const Eigen::Vector3d ha = fa - n.dot(fa) * n, hb = fb - n.dot(fb) * n;
      e = std::atan2(ha.cross(hb).dot(n), ha.dot(hb));
    } else {
      e = std::atan2(fa.cross(fb).norm(), fa.dot(fb)) * toHeading;
    }
    ss += w * e * e;
    sw += w;
  }
  return sw > 0 ? std::sqrt(ss / sw) * kDeg : 0.0;
}

std::vector<int> regionsOf(const std::vector<Eigen::Vector3d>& samples,
                           const Eigen::Vector3d& centre) {
  std::vector<int> region(samples.size());
  for (std::size_t i = 0; i < samples.size(); ++i) region[i] = coverageRegion(samples[i] - centre);
  return region;
}

std::vector<double> declusteringWeights(const std::vector<int>& region, double medianFactor) {
  std::array<int, 100> counts{};
  for (int r : region) ++counts[static_cast<std::size_t>(r)];
  std::vector<int> occupied;
  for (int c : counts)
    if (c > 0) occupied.push_back(c);
  std::nth_element(occupied.begin(), occupied.begin() + occupied.size() / 2, occupied.end());
  const double cap = medianFactor * occupied[occupied.size() / 2];
  bool any = false;
  std::vector<double> w(region.size(), 1.0);
  for (std::size_t i = 0; i < region.size(); ++i) {
    const int c = counts[static_cast<std::size_t>(region[i])];
    if (c > cap) {
      w[i] = cap / c;
      any = true;
    }
  }
  if (!any) w.clear();
  return w;
}

Observability assessObservability(const std::vector<Eigen::Vector3d>& samples,
                                  const Eigen::Vector3d& centre) {
  Observability o;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  Eigen::Matrix3d second = Eigen::Matrix3d::Zero();
  std::size_t n = 0;
  for (const auto& m : samples) {
    const Eigen::Vector3d d = m - centre;
    const double len = d.norm();
    if (!(len > 0)) continue;
    const Eigen::Vector3d u = d / len;
    mean += u;
    second += u * u.transpose();
    ++n;
  }
  if (n == 0) return o;
  mean /= static_cast<double>(n);
  second /= static_cast<double>(n);
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(second - mean * mean.transpose(),
                                                     Eigen::EigenvaluesOnly);
  o.directionSpread = eig.eigenvalues();
  o.meanDirection = mean;
  return o;
}

FitResult summarise(const std::vector<Eigen::Vector3d>& samples, const FitOptions& options,
                    FitModel model, const fit::RefineOptions& ro, const fit::Refined& refined,
                    const Observability& obs, bool withSampleStatistics,
                    const std::vector<bool>* excluded) {
  FitResult r;
  const fit::Shape shape = ro.shape;
  const int p = fit::parameterCount(shape);
  const fit::Theta& theta = refined.theta;
  r.model = model;
  r.sampleCount = samples.size();
  r.iterations = refined.iterations;
  r.terminationReason = refined.termination;
  r.outliersDownweighted = refined.downweighted;

  // Applied calibration: symmetric W with det W = 1, so R is the overall scale.
  const Eigen::Matrix3d w0 = fit::softIronOf(theta, shape);
  const double c = 1.0 / std::cbrt(w0.determinant());
  r.calibration.hardIron = theta.head<3>();
  r.calibration.softIron = c * w0;
  r.calibration.fieldStrength = c * theta(3);
  r.calibration.unit = options.unit;
  const double radius = r.calibration.fieldStrength;

  // Residual and magnitude statistics (residual in det-pinned input units).
  std::vector<Eigen::Vector3d> calibrated;
  std::vector<std::size_t> inlierIndex;  // samples judged: all but the rejected ones
  if (withSampleStatistics) {
    calibrated.reserve(samples.size());
    double sumRaw = 0, sumRaw2 = 0, sumCal = 0, sumCal2 = 0, ss = 0;
    for (std::size_t i = 0; i < samples.size(); ++i) {
      if (excluded && (*excluded)[i]) continue;
      const Eigen::Vector3d& m = samples[i];
      const Eigen::Vector3d cal = r.calibration.apply(m);
      calibrated.push_back(cal);
      inlierIndex.push_back(i);
      const double a = m.norm(), b = cal.norm();
      sumRaw += a;
      sumRaw2 += a * a;
      sumCal += b;
      sumCal2 += b * b;
      ss += (b - radius) * (b - radius);
    }
    const double n = static_cast<double>(std::max<std::size_t>(calibrated.size(), 1));
    auto stdOf = [n](double s, double s2) {
      return std::sqrt(std::max(0.0, s2 / n - (s / n) * (s / n)));
    };
    r.magnitudeSpreadBefore = stdOf(sumRaw, sumRaw2);
    r.magnitudeSpreadAfter = stdOf(sumCal, sumCal2);
    r.residualRms = std::sqrt(ss / n);
    r.residualRmsPercent = 100.0 * r.residualRms / radius;
    r.coverage = computeCoverage(calibrated, radius);
  } else {
    r.residualRms = refined.residualRms * c;
    r.residualRmsPercent = 100.0 * r.residualRms / radius;
  }

  // Covariance: the data information is rescaled by the noise the fit actually found.
  const fit::Matrix9 prior = fit::priorInformation(ro.priors, p);
  const fit::Matrix9 reported = fit::priorInformation(ro.reportedPriors.value_or(ro.priors), p);
  const double sigmaHat = std::max(refined.sigmaEstimate, 1e-12 * radius);
  const double ratio = (ro.noiseSigma * ro.noiseSigma) / (sigmaHat * sigmaHat);
  const Eigen::MatrixXd info =
      ((refined.information - prior) * ratio + reported).topLeftCorner(p, p);
  const Eigen::MatrixXd cov = info.ldlt().solve(Eigen::MatrixXd::Identity(p, p));
  r.uncertainty.covariance.topLeftCorner(p, p) = cov;

  const double dipDeg = options.expectedDipDeg.value_or(60.0);
  const HeadingProbe probe = probeFor(theta, shape, dipDeg);
  const Outputs o0 = outputsOf(theta, shape, probe);
  Eigen::Matrix<double, kOut, Eigen::Dynamic> jac(kOut, p);
  for (int j = 0; j < p; ++j) {
    const double h = (j < 4 ? 1e-6 * radius / c : 1e-6);
    fit::Theta tp = theta, tm = theta;
    tp(j) += h;
    tm(j) -= h;
    Outputs d = outputsOf(tp, shape, probe) - outputsOf(tm, shape, probe);
    for (int k = 19; k < kOut; ++k) d(k) = std::remainder(d(k), 2 * kPi);
    jac.col(j) = d / (2 * h);
  }
  const Eigen::VectorXd var = (jac * cov * jac.transpose()).diagonal().cwiseMax(0.0);
  const Eigen::VectorXd sd = var.cwiseSqrt();
  r.uncertainty.hardIron = sd.head<3>();
  r.uncertainty.fieldStrength = sd(3);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r.uncertainty.softIron(i, j) = sd(4 + 3 * i + j);
  r.physical.upperTriangular = upperTriangularForm(r.calibration.softIron);
  r.physical.rotationToSymmetric = r.physical.upperTriangular * r.calibration.softIron.inverse();
  r.physical.scale = o0.segment<3>(13);
  r.physical.alphaDeg = o0(16) * kDeg;
  r.physical.betaDeg = o0(17) * kDeg;
  r.physical.gammaDeg = o0(18) * kDeg;
  r.physical.scaleSigma = sd.segment<3>(13);
  r.physical.alphaSigmaDeg = sd(16) * kDeg;
  r.physical.betaSigmaDeg = sd(17) * kDeg;
  r.physical.gammaSigmaDeg = sd(18) * kDeg;
  r.predictedHeadingErrorDeg = std::sqrt(var.tail<kHeadings>().mean()) * kDeg;

  if (!withSampleStatistics) return r;
  // Verdict: reasons fail the calibration, warnings inform.
  Verdict& v = r.verdict;
  const std::string u = " " + options.unit;
  if (const auto range = plausibleRange(options.unit)) {
    if (radius < range->low || radius > range->high)
      v.reasons.push_back("radius out of range: field strength " + fmt(radius, 2) + u +
                          " outside " + fmt(range->low, 2) + ".." + fmt(range->high, 2) + u);
    if (r.calibration.hardIron.norm() > range->offsetLimit)
      v.reasons.push_back("offsets too large: |hard iron| " +
                          fmt(r.calibration.hardIron.norm(), 2) + u + " above " +
                          fmt(range->offsetLimit, 1) + u);
  } else if (r.calibration.hardIron.norm() > 10 * radius) {
    v.reasons.push_back("offsets too large: |hard iron| is " +
                        fmt(r.calibration.hardIron.norm() / radius, 1) + " times the field radius");
  }
  if (options.expectedFieldStrength) {
    const double e = *options.expectedFieldStrength;
    if (std::abs(radius - e) > kExpectedFieldTolerance * e)
      v.reasons.push_back("radius out of range: " + fmt(radius, 2) + u +
                          " differs from the expected " + fmt(e, 2) + u +
                          " (world magnetic model) by more than 20 %");
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> weig(r.calibration.softIron,
                                                      Eigen::EigenvaluesOnly);
  const double axisRatio = weig.eigenvalues().maxCoeff() / weig.eigenvalues().minCoeff();
  if (weig.eigenvalues().minCoeff() < 0.2 || weig.eigenvalues().maxCoeff() > 5.0)
    v.reasons.push_back("scaling implausible: soft-iron eigenvalues " + fmt(weig.eigenvalues()(0)) +
                        ".." + fmt(weig.eigenvalues()(2)) + " outside 0.2..5");
  else if (axisRatio > 1.5)
    v.warnings.push_back("strong soft iron or scale mismatch: axis ratio " + fmt(axisRatio));
  if (r.residualRmsPercent > kResidualFailPercent)
    v.reasons.push_back("residual too high: " + fmt(r.residualRmsPercent, 2) +
                        " % of the radius (limit 5 %)");
  else if (r.residualRmsPercent > kResidualWarnPercent)
    v.warnings.push_back("residual high: " + fmt(r.residualRmsPercent, 2) + " % of the radius");
  if (r.coverage.fraction < kCoverageMinFraction)
    v.reasons.push_back("coverage too low: " + fmt(100 * r.coverage.fraction, 0) +
                        " % of the 100 sphere regions hit (at least 20 % needed)");
  else if (r.coverage.gapsPercent > kGapsWarnPercent)
    v.warnings.push_back("coverage: gaps " + fmt(r.coverage.gapsPercent, 1) +
                         " % (MotionCal needs < 15 %); turn the unit through more orientations");
  const double worstB = r.uncertainty.hardIron.maxCoeff();
  if (worstB > kHardIronSigmaFailFraction * radius)
    v.reasons.push_back("hard iron not observable from these samples: 1-sigma up to " +
                        fmt(worstB, 2) + u + " (> 5 % of the radius)");
  if (obs.planar())
    v.warnings.push_back(
        "planar data: the vertical offset and the xz/yz soft-iron terms are not observable; "
        "the fit leans on priors (give the location for the WMM field strength)");
  else if (obs.narrow())
    v.warnings.push_back(
        "narrow tilt: sample directions cover only a cap of the sphere; "
        "the full ellipsoid is ill-conditioned and held by priors");
  // A calibration exists to give heading: if its own covariance says heading is unknown to
  // several degrees, passing it would only move the failure to the field.
  if (r.predictedHeadingErrorDeg > kHeadingFailDeg)
    v.reasons.push_back("heading not determined by these samples: predicted heading error " +
                        fmt(r.predictedHeadingErrorDeg, 2) + " deg (1 sigma, limit " +
                        fmt(kHeadingFailDeg, 1) + " deg); turn the unit through more orientations");
  else if (r.predictedHeadingErrorDeg > kHeadingWarnDeg)
    v.warnings.push_back("predicted heading error " + fmt(r.predictedHeadingErrorDeg, 2) +
                         " deg (1 sigma) from the fit covariance");
  if (!options.accelerometer.empty()) {
    // Constant dip: the angle between field and gravity must not change with attitude.
    double s = 0, s2 = 0;
    std::size_t k = 0;
    for (std::size_t j = 0; j < calibrated.size(); ++j) {
      const Eigen::Vector3d& a = options.accelerometer[inlierIndex[j]];
      if (!(a.norm() > 0)) continue;
      const double d =
          std::asin(std::clamp(calibrated[j].normalized().dot(-a.normalized()), -1.0, 1.0)) * kDeg;
      s += d;
      s2 += d * d;
      ++k;
    }
    if (k > 0) {
      const double mean = s / k, sd2 = std::sqrt(std::max(0.0, s2 / k - mean * mean));
      if (sd2 > 3.0)
        v.warnings.push_back("dip angle varies by " + fmt(sd2, 2) +
                             " deg (1 sigma) against the accelerometer: disturbance or motion");
      if (options.expectedDipDeg && std::abs(mean - *options.expectedDipDeg) > 5.0)
        v.warnings.push_back("mean dip " + fmt(mean, 1) + " deg differs from the expected " +
                             fmt(*options.expectedDipDeg, 1) + " deg");
    }
  }
  v.pass = v.reasons.empty();
  return r;
}

}  // namespace magcal
