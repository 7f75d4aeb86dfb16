#include "core/calibration/dip_fit.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <complex>
#include <stdexcept>
#include <unsupported/Eigen/FFT>

namespace magcal::fit {
namespace {

// x = (b 0..2, H 3, shape 4..8, rotation increment 9..11, d 12).
constexpr int P = 13;
using Vec = Eigen::Matrix<double, P, 1>;
using Mat = Eigen::Matrix<double, P, P>;
// Cauchy constants: the robust option as geometric_fit (95 % efficiency); otherwise a mild one
// (about 98 %) that still discounts samples taken while the unit was jerked, whose tilt error
// does not show in |a|.
constexpr double kCauchyRobust = 2.385, kCauchyMild = 4.0;

struct State {
  Theta theta = Theta::Zero();  // theta(3) holds H during the fit
  Eigen::Matrix3d q = Eigen::Matrix3d::Identity();
  double d = 0.0;
};

struct Prepared {
  std::vector<Eigen::Vector3d> n;  // unit accelerometer direction (zero: unusable)
  std::vector<double> kappa;       // direction variance from | |a| - g |, rad^2
  double gravity = 0.0;
};

struct Noise {
  double v2 = 1.0, h2 = 1.0;  // residual variances
  double h = 0.0, d = 0.0;    // H and d that scale the accelerometer part (fixed per round)
  double cauchy = kCauchyMild;
  double infoV = 1.0, infoH = 1.0;  // 1 / correlation time: scales the data information
};

struct Normal {
  Mat h = Mat::Zero();
  Vec g = Vec::Zero();
  double cost = 0.0;
  double ssRadial = 0.0;
  std::size_t downweighted = 0;
};

Prepared prepare(const std::vector<Eigen::Vector3d>& acc) {
  Prepared p;
  std::vector<double> len;
  len.reserve(acc.size());
  for (const auto& a : acc)
    if (a.allFinite() && a.norm() > 0) len.push_back(a.norm());
  if (len.empty()) throw std::invalid_argument("dip fit: no usable accelerometer sample");
  auto mid = len.begin() + static_cast<long>(len.size() / 2);
  std::nth_element(len.begin(), mid, len.end());
  p.gravity = *mid;
  p.n.resize(acc.size(), Eigen::Vector3d::Zero());
  p.kappa.resize(acc.size(), 0.0);
  for (std::size_t i = 0; i < acc.size(); ++i) {
    const double l = acc[i].allFinite() ? acc[i].norm() : 0.0;
    if (!(l > 0)) continue;
    p.n[i] = acc[i] / l;
    // Dynamic acceleration tilts n; only its part along gravity shows in |a|, so the two
    // unseen perpendicular components are taken as about as large.
    const double e = (l - p.gravity) / p.gravity;
    p.kappa[i] = 2.0 * e * e;
  }
  return p;
}

// Cost of one residual; returns its robust weight (IRLS).
inline double weigh(Normal& ne, double r, double var, double sw, const Noise& nz) {
  const double c2 = nz.cauchy * nz.cauchy * var, t2 = r * r / c2;
  ne.cost += sw * 0.5 * c2 * std::log1p(t2) / var;
  return 1.0 / (1.0 + t2);
}

// h += a jv jv^T + b jh jh^T on the lower triangle in one sweep (jv(3) = jh(12) = 0).
inline void rankTwo(Normal& ne, const Vec& jv, double a, const Vec& jh, double b) {
  for (int i = 0; i < P; ++i) {
    const double av = a * jv(i), bh = b * jh(i);
    for (int k = 0; k <= i; ++k) ne.h(i, k) += av * jv(k) + bh * jh(k);
  }
}

Normal accumulate(const std::vector<Eigen::Vector3d>& samples, const Prepared& prep, const State& s,
                  const Noise& nz, const DipFitOptions& o) {
  Normal ne;
  const Eigen::Matrix3d w = softIronOf(s.theta, Shape::Full);
  const Eigen::Vector3d b = s.theta.head<3>();
  const double hLen = s.theta(3);
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const Eigen::Vector3d& n = prep.n[i];
    if (n.isZero(0.0)) continue;
    const double sw = o.weights ? (*o.weights)[i] : 1.0;
    const Eigen::Vector3d u = samples[i] - b;
    const Eigen::Vector3d y = w * u;
    const Eigen::Vector3d c = s.q * y;
    const double v = n.dot(c);
    const Eigen::Vector3d ch = c - v * n;
    const double hl = ch.norm();
    const double rv = v - s.d, rh = hl - hLen;
    const double varV = nz.v2 + nz.h * nz.h * prep.kappa[i];
    const double varH = nz.h2 + nz.d * nz.d * prep.kappa[i];
    // Shape derivatives of W u (W = [[1+s1, s3, s4], [s3, 1+s2, s5], [s4, s5, 1-s1-s2]]).
    Eigen::Matrix<double, 3, 5> du;
    du.col(0) << u.x(), 0, -u.z();
    du.col(1) << 0, u.y(), -u.z();
    du.col(2) << u.y(), u.x(), 0;
    du.col(3) << u.z(), 0, u.x();
    du.col(4) << 0, u.z(), u.y();
    auto row = [&](const Eigen::Vector3d& p, Vec& j) {
      const Eigen::Vector3d pq = s.q.transpose() * p;  // p^T Q
      j.head<3>() = -(w * pq);                         // W symmetric
      j(3) = 0;
      j.segment<5>(4) = du.transpose() * pq;
      j.segment<3>(9) = c.cross(p);  // p . (dr x c) = dr . (c x p)
      j(12) = 0;
    };
    Vec jv, jh = Vec::Zero();
    row(n, jv);
    jv(12) = -1.0;
    const double robustV = weigh(ne, rv, varV, sw, nz);
    const double av = sw * robustV / varV * nz.infoV;
    double bh = 0.0;
    if (hl > 1e-9 * (hLen + std::abs(s.d))) {
      row(ch / hl, jh);
      jh(3) = -1.0;
      bh = sw * weigh(ne, rh, varH, sw, nz) / varH * nz.infoH;
    }
    rankTwo(ne, jv, av, jh, bh);
    ne.g.noalias() += (av * rv) * jv + (bh * rh) * jh;
    const double wv = robustV * nz.v2 / varV;
    const double rr = c.norm() - std::hypot(hLen, s.d);
    ne.ssRadial += rr * rr;
    if (wv < 0.5) ++ne.downweighted;
  }
  ne.h = ne.h.selfadjointView<Eigen::Lower>();
  return ne;
}

// Residual noise of r_v and r_h: RMS of the residuals within 3 MAD-sigma (corrected for that
// truncation), so jerked samples do not inflate it and clean data give an unbiased figure.
void estimateNoise(const std::vector<Eigen::Vector3d>& samples, const Prepared& prep,
                   const State& s, Noise& nz) {
  std::vector<double> rv, rh;
  rv.reserve(samples.size());
  rh.reserve(samples.size());
  const Eigen::Matrix3d qw = s.q * softIronOf(s.theta, Shape::Full);
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const Eigen::Vector3d& n = prep.n[i];
    if (n.isZero(0.0)) continue;
    const Eigen::Vector3d c = qw * (samples[i] - s.theta.head<3>());
    const double v = n.dot(c);
    rv.push_back(v - s.d);
    rh.push_back((c - v * n).norm() - s.theta(3));
  }
  const double floor = 1e-12 * s.theta(3) * s.theta(3);
  auto variance = [floor](std::vector<double>& r) {
    std::vector<double> a(r.size());
    for (std::size_t i = 0; i < r.size(); ++i) a[i] = std::abs(r[i]);
    auto mid = a.begin() + static_cast<long>(a.size() / 2);
    std::nth_element(a.begin(), mid, a.end());
    const double limit = 3.0 * 1.4826 * *mid;
    double ss = 0, k = 0;
    for (double x : r)
      if (std::abs(x) <= limit) {
        ss += x * x;
        ++k;
      }
    // E[r^2 | |r| < 3 sigma] = 0.97334 sigma^2 for Gaussian residuals; dof about P/2 each.
    return std::max(ss / std::max(1.0, k - 0.5 * P) / 0.97334, floor);
  };
  nz.v2 = variance(rv);
  nz.h2 = variance(rh);
  nz.h = s.theta(3);
  nz.d = s.d;
}

// Priors: b and shape as geometric_fit, R on sqrt(H^2 + d^2), the rotation about zero.
void addPriors(Normal& ne, const State& s, const Eigen::Vector3d& rotationVector,
               const DipFitOptions& o) {
  auto one = [&](const Vec& j, double r, double sigma) {
    const double inv = 1.0 / (sigma * sigma);
    ne.cost += 0.5 * r * r * inv;
    ne.h.noalias() += inv * j * j.transpose();
    ne.g.noalias() += (inv * r) * j;
  };
  for (int i = 0; i < 9; ++i) {
    const double sigma = o.priors.sigma(i);
    if (!(sigma > 0)) continue;
    Vec j = Vec::Zero();
    double r;
    if (i == 3) {
      const double radius = std::hypot(s.theta(3), s.d);
      j(3) = s.theta(3) / radius;
      j(12) = s.d / radius;
      r = radius - o.priors.mean(3);
    } else {
      j(i) = 1.0;
      r = s.theta(i) - o.priors.mean(i);
    }
    one(j, r, sigma);
  }
  if (o.rotationSigma > 0)
    for (int k = 0; k < 3; ++k) {
      Vec j = Vec::Zero();
      j(9 + k) = 1.0;  // log(exp(dr) Q) ~ r + dr for small angles
      one(j, rotationVector(k), o.rotationSigma);
    }
}

// Shape terms the model does not have stay at their start (zero): unit rows in the normal matrix.
int firstFixed(Shape shape) {
  return shape == Shape::Sphere ? 4 : shape == Shape::Diagonal ? 6 : 9;
}
void fixShape(Normal& ne, Shape shape) {
  for (int i = firstFixed(shape); i < 9; ++i) {
    ne.h.row(i).setZero();
    ne.h.col(i).setZero();
    ne.h(i, i) = 1.0;
    ne.g(i) = 0.0;
  }
}

// Residuals of usable samples in sample (time) order, normalised by their variance and clipped
// at the Cauchy scale so a few jerks do not set the correlation; their correlation times.
void correlationTimes(const std::vector<Eigen::Vector3d>& samples, const Prepared& prep,
                      const State& s, const Noise& nz, double& tauV, double& tauH) {
  std::vector<double> zv, zh;
  zv.reserve(samples.size());
  zh.reserve(samples.size());
  const Eigen::Matrix3d qw = s.q * softIronOf(s.theta, Shape::Full);
  const double clip = nz.cauchy;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const Eigen::Vector3d& n = prep.n[i];
    if (n.isZero(0.0)) continue;
    const Eigen::Vector3d c = qw * (samples[i] - s.theta.head<3>());
    const double v = n.dot(c);
    const double varV = nz.v2 + nz.h * nz.h * prep.kappa[i];
    const double varH = nz.h2 + nz.d * nz.d * prep.kappa[i];
    zv.push_back(std::clamp((v - s.d) / std::sqrt(varV), -clip, clip));
    zh.push_back(std::clamp(((c - v * n).norm() - s.theta(3)) / std::sqrt(varH), -clip, clip));
  }
  tauV = integratedAutocorrelationTime(zv);
  tauH = integratedAutocorrelationTime(zh);
}

Eigen::Vector3d logOf(const Eigen::Matrix3d& q) {
  const Eigen::AngleAxisd aa(q);
  return aa.angle() * aa.axis();
}

Eigen::Matrix3d expOf(const Eigen::Vector3d& r) {
  const double a = r.norm();
  if (!(a > 0)) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(a, r / a).toRotationMatrix();
}

bool plausible(const State& s) {
  if (!s.theta.allFinite() || !(s.theta(3) > 0) || !std::isfinite(s.d)) return false;
  if (logOf(s.q).norm() > 0.5) return false;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(softIronOf(s.theta, Shape::Full),
                                                     Eigen::EigenvaluesOnly);
  return eig.eigenvalues().minCoeff() > 0.2 && eig.eigenvalues().maxCoeff() < 5.0;
}

}  // namespace

DipFitted fitWithDip(const std::vector<Eigen::Vector3d>& samples,
                     const std::vector<Eigen::Vector3d>& accelerometer, const Theta& start,
                     const DipFitOptions& o) {
  if (accelerometer.size() != samples.size())
    throw std::invalid_argument("dip fit: accelerometer and magnetometer counts differ");
  const Prepared prep = prepare(accelerometer);

  // Start: the magnetometer-only solution, no rotation, d and H from its calibrated field.
  State s;
  s.theta = start;
  for (int i = firstFixed(o.shape); i < 9; ++i) s.theta(i) = 0.0;
  s.q = o.startRotation;
  {
    const Eigen::Matrix3d w = s.q * softIronOf(s.theta, Shape::Full);
    double sv = 0, sh = 0, k = 0;
    for (std::size_t i = 0; i < samples.size(); ++i) {
      if (prep.n[i].isZero(0.0)) continue;
      const Eigen::Vector3d c = w * (samples[i] - s.theta.head<3>());
      const double v = prep.n[i].dot(c);
      sv += v;
      sh += (c - v * prep.n[i]).norm();
      ++k;
    }
    s.d = sv / k;
    s.theta(3) = sh / k;
  }

  Noise nz;
  nz.cauchy = o.robust ? kCauchyRobust : kCauchyMild;
  estimateNoise(samples, prep, s, nz);  // re-estimated after each round

  DipFitted out;
  out.gravity = prep.gravity;
  const int rounds = std::max(1, o.rounds);  // each later one starts at the last noise estimate
  int iterations = 0;
  std::string termination = "iteration limit";
  Normal current;
  for (int round = 0; round < rounds; ++round) {
    Eigen::Vector3d rvec = logOf(s.q);
    current = accumulate(samples, prep, s, nz, o);
    addPriors(current, s, rvec, o);
    fixShape(current, o.shape);
    double lambda = 1e-4;
    termination = "iteration limit";
    for (int it = 0; it < o.maxIterations; ++it) {
      if (o.cancelled && o.cancelled()) throw std::runtime_error("cancelled");
      ++iterations;
      Mat a = current.h;
      a.diagonal() += lambda * current.h.diagonal().cwiseMax(1e-12);
      const Vec step = a.ldlt().solve(-current.g);
      State trial = s;
      trial.theta.head<9>() += step.head<9>();
      trial.q = expOf(step.segment<3>(9)) * s.q;
      trial.d += step(12);
      bool accepted = false;
      if (step.allFinite() && plausible(trial)) {
        const Eigen::Vector3d trialR = logOf(trial.q);
        Normal next = accumulate(samples, prep, trial, nz, o);
        addPriors(next, trial, trialR, o);
        fixShape(next, o.shape);
        if (next.cost <= current.cost) {
          const double gain = current.cost - next.cost;
          s = trial;
          current = next;
          accepted = true;
          lambda = std::max(lambda * 0.2, 1e-12);
          if (gain <= 1e-8 * current.cost + 1e-300) {
            termination = "converged (relative cost change below 1e-8)";
            break;
          }
        }
      }
      if (!accepted) {
        lambda *= 10.0;
        if (lambda > 1e12) {
          termination = "converged (no further decrease)";
          break;
        }
      }
    }
    estimateNoise(samples, prep, s, nz);
  }
  // Information at the final point with the final noise levels; consecutive samples with
  // correlated residuals carry less information than their count says.
  if (o.covariance && o.serialCorrelation) {
    correlationTimes(samples, prep, s, nz, out.correlationVertical, out.correlationHorizontal);
    nz.infoV = 1.0 / out.correlationVertical;
    nz.infoH = 1.0 / out.correlationHorizontal;
  }
  const Eigen::Vector3d rvec = logOf(s.q);
  Normal last = accumulate(samples, prep, s, nz, o);
  addPriors(last, s, rvec, o);
  fixShape(last, o.shape);
  Mat cov = last.h.ldlt().solve(Mat::Identity());
  for (int i = firstFixed(o.shape); i < 9; ++i) {
    cov.row(i).setZero();
    cov.col(i).setZero();
  }

  const double hLen = s.theta(3), radius = std::hypot(hLen, s.d);
  Eigen::Matrix<double, 9, P> t = Eigen::Matrix<double, 9, P>::Zero();
  for (int i = 0; i < 9; ++i) t(i, i) = 1.0;
  t(3, 3) = hLen / radius;
  t(3, 12) = s.d / radius;
  out.covariance = t * cov * t.transpose();
  out.rotationCovariance = cov.block<3, 3>(9, 9);
  out.verticalSigma = std::sqrt(std::max(0.0, cov(12, 12)));
  out.horizontalSigma = std::sqrt(std::max(0.0, cov(3, 3)));
  Eigen::Matrix<double, 1, P> jd = Eigen::Matrix<double, 1, P>::Zero();
  jd(3) = -std::abs(s.d) / (radius * radius);
  jd(12) = (s.d < 0 ? -1.0 : 1.0) * hLen / (radius * radius);
  out.dipSigma = std::sqrt(std::max(0.0, (jd * cov * jd.transpose())(0, 0)));

  out.theta = s.theta;
  out.theta(3) = radius;
  out.rotation = s.q;
  out.rotationVector = rvec;
  out.vertical = s.d;
  out.horizontal = hLen;
  out.sigmaVertical = std::sqrt(nz.v2);
  out.sigmaHorizontal = std::sqrt(nz.h2);
  out.residualRms =
      std::sqrt(last.ssRadial / std::max<double>(1.0, static_cast<double>(samples.size())));
  out.downweighted = last.downweighted;
  out.iterations = iterations;
  out.termination = termination;
  return out;
}

double DipResiduals::rms() const {
  return weight > 0 ? std::sqrt((vertical + horizontal) / (2.0 * weight)) : 0.0;
}
double DipResiduals::verticalRms() const { return weight > 0 ? std::sqrt(vertical / weight) : 0.0; }
double DipResiduals::horizontalRms() const {
  return weight > 0 ? std::sqrt(horizontal / weight) : 0.0;
}

DipResiduals dipResiduals(const std::vector<Eigen::Vector3d>& samples,
                          const std::vector<Eigen::Vector3d>& accelerometer, const DipFitted& fit,
                          const std::vector<double>* weights) {
  DipResiduals out;
  const Eigen::Matrix3d qw = fit.rotation * softIronOf(fit.theta, Shape::Full);
  const Eigen::Vector3d b = fit.theta.head<3>();
  for (std::size_t i = 0; i < samples.size() && i < accelerometer.size(); ++i) {
    const double w = weights ? (*weights)[i] : 1.0;
    const double l = accelerometer[i].norm();
    if (!(w > 0) || !(l > 0) || !std::isfinite(l)) continue;
    const Eigen::Vector3d n = accelerometer[i] / l;
    const Eigen::Vector3d c = qw * (samples[i] - b);
    const double v = n.dot(c);
    const double rv = v - fit.vertical, rh = (c - v * n).norm() - fit.horizontal;
    out.vertical += w * rv * rv;
    out.horizontal += w * rh * rh;
    out.weight += w;
  }
  return out;
}

double integratedAutocorrelationTime(const std::vector<double>& series) {
  const std::size_t n = series.size();
  if (n < 16) return 1.0;
  double mean = 0;
  for (double x : series) mean += x;
  mean /= static_cast<double>(n);
  std::size_t m = 1;
  while (m < 2 * n) m <<= 1;  // zero padding: the circular correlation is the linear one
  std::vector<double> padded(m, 0.0);
  for (std::size_t i = 0; i < n; ++i) padded[i] = series[i] - mean;
  Eigen::FFT<double> fft;
  std::vector<std::complex<double>> spectrum;
  fft.fwd(spectrum, padded);
  for (auto& c : spectrum) c = std::norm(c);
  std::vector<double> acov;
  fft.inv(acov, spectrum);
  if (!(acov[0] > 0)) return 1.0;
  double tau = 1.0;
  for (std::size_t k = 1; k < n / 2; ++k) {
    tau += 2.0 * acov[k] / acov[0];
    if (static_cast<double>(k) >= 5.0 * tau) break;
  }
  return std::max(1.0, tau);
}

}  // namespace magcal::fit
