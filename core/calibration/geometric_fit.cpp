#include "core/calibration/geometric_fit.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace magcal::fit {
namespace {

constexpr double kCauchy = 2.385;  // 95 % efficiency at the normal distribution

struct Loss {
  bool robust = false;
  double scale = 1.0;  // c * s for Cauchy
  double invSigma2 = 1.0;
  // rho(r) / sigma^2 and the IRLS weight
  void eval(double r, double& rho, double& w) const {
    if (!robust) {
      rho = 0.5 * r * r * invSigma2;
      w = 1.0;
      return;
    }
    const double t = r / scale;
    rho = 0.5 * scale * scale * std::log1p(t * t) * invSigma2;
    w = 1.0 / (1.0 + t * t);
  }
};

template <int P>
struct Normal {
  Eigen::Matrix<double, P, P> h = Eigen::Matrix<double, P, P>::Zero();
  Eigen::Matrix<double, P, 1> g = Eigen::Matrix<double, P, 1>::Zero();
  double cost = 0.0;
  // Residual statistics at the same point, so no separate pass is needed for them.
  double ss = 0.0, wss = 0.0, wsum = 0.0;
  std::size_t downweighted = 0;
};

// Jacobian of r = |W(m - b)| - R with respect to the first P entries of theta.
template <int P>
inline double residualAndJacobian(const Eigen::Matrix3d& w, const Theta& theta,
                                  const Eigen::Vector3d& m, Eigen::Matrix<double, P, 1>& j) {
  const Eigen::Vector3d u = m - theta.head<3>();
  const Eigen::Vector3d y = w * u;
  const double n = y.norm();
  const Eigen::Vector3d e = y / n;
  j.template head<3>() = -(w * e);
  j(3) = -1.0;
  if constexpr (P >= 6) {
    j(4) = e.x() * u.x() - e.z() * u.z();
    j(5) = e.y() * u.y() - e.z() * u.z();
  }
  if constexpr (P >= 9) {
    j(6) = e.x() * u.y() + e.y() * u.x();
    j(7) = e.x() * u.z() + e.z() * u.x();
    j(8) = e.y() * u.z() + e.z() * u.y();
  }
  return n - theta(3);
}

// h += w j j^T on the lower triangle; plain loops beat Eigen's rankUpdate at these sizes.
template <int P>
inline void rankOne(Eigen::Matrix<double, P, P>& h, const Eigen::Matrix<double, P, 1>& j,
                    double w) {
  for (int a = 0; a < P; ++a) {
    const double wa = w * j(a);
    for (int b = 0; b <= a; ++b) h(a, b) += wa * j(b);
  }
}

// Adds sample i to the normal equations.
template <int P>
inline void addSample(Normal<P>& ne, const Eigen::Matrix3d& w, const Theta& theta,
                      const std::vector<Eigen::Vector3d>& samples, std::size_t i,
                      const RefineOptions& o, const Loss& loss) {
  Eigen::Matrix<double, P, 1> j;
  double rho, wt;
  const double r = residualAndJacobian<P>(w, theta, samples[i], j);
  loss.eval(r, rho, wt);
  const double sw = o.weights ? (*o.weights)[i] : 1.0;
  ne.cost += sw * rho;
  ne.ss += r * r;
  ne.wss += sw * wt * r * r;
  ne.wsum += sw * wt;
  if (wt < 0.5) ++ne.downweighted;
  const double ws = sw * wt * loss.invSigma2;
  rankOne<P>(ne.h, j, ws);
  ne.g.noalias() += (ws * r) * j;
}

template <int P>
Normal<P> accumulate(const std::vector<Eigen::Vector3d>& samples, const Theta& theta,
                     const RefineOptions& o, const Loss& loss,
                     std::vector<Normal<P>>* perFold = nullptr) {
  Normal<P> ne;
  const Eigen::Matrix3d w = softIronOf(theta, o.shape);
  if (o.folds && perFold) {
    perFold->assign(static_cast<std::size_t>(o.foldCount), Normal<P>{});
    for (std::size_t i = 0; i < samples.size(); ++i)
      addSample<P>((*perFold)[(*o.folds)[i]], w, theta, samples, i, o, loss);
    for (auto& f : *perFold) {
      f.h = f.h.template selfadjointView<Eigen::Lower>();
      ne.h += f.h;
      ne.g += f.g;
      ne.cost += f.cost;
      ne.ss += f.ss;
      ne.wss += f.wss;
      ne.wsum += f.wsum;
      ne.downweighted += f.downweighted;
    }
    return ne;
  }
  for (std::size_t i = 0; i < samples.size(); ++i) addSample<P>(ne, w, theta, samples, i, o, loss);
  ne.h = ne.h.template selfadjointView<Eigen::Lower>();
  return ne;
}

template <int P>
void addPriors(Normal<P>& ne, const Theta& theta, const Priors& priors) {
  for (int i = 0; i < P; ++i) {
    const double sigma = priors.sigma(i);
    if (!(sigma > 0)) continue;
    const double inv = 1.0 / (sigma * sigma);
    const double d = theta(i) - priors.mean(i);
    ne.cost += 0.5 * d * d * inv;
    ne.g(i) += d * inv;
    ne.h(i, i) += inv;
  }
}

bool plausible(const Theta& theta, Shape shape) {
  if (!theta.allFinite() || !(theta(3) > 0)) return false;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(softIronOf(theta, shape),
                                                     Eigen::EigenvaluesOnly);
  return eig.eigenvalues().minCoeff() > 0.2 && eig.eigenvalues().maxCoeff() < 5.0;
}

double robustSigma(const std::vector<Eigen::Vector3d>& samples, const Theta& theta, Shape shape) {
  std::vector<double> r(samples.size());
  const Eigen::Matrix3d w = softIronOf(theta, shape);
  for (std::size_t i = 0; i < samples.size(); ++i)
    r[i] = std::abs((w * (samples[i] - theta.head<3>())).norm() - theta(3));
  auto mid = r.begin() + static_cast<long>(r.size() / 2);
  std::nth_element(r.begin(), mid, r.end());
  return 1.4826 * *mid;
}

template <int P>
Refined refineP(const std::vector<Eigen::Vector3d>& samples, Theta theta,
                const RefineOptions& options) {
  Refined out;
  Loss loss;
  loss.invSigma2 = 1.0 / (options.noiseSigma * options.noiseSigma);
  const int rounds = options.robust ? 4 : 1;
  int totalIterations = 0;
  std::string termination = "iteration limit";
  Normal<P> last;
  for (int round = 0; round < rounds; ++round) {
    if (options.robust) {
      out.robustScale = std::max(robustSigma(samples, theta, options.shape), 1e-9 * theta(3));
      loss.robust = true;
      loss.scale = kCauchy * out.robustScale;
    }
    std::vector<Normal<P>> currentFolds, trialFolds;
    auto current = accumulate<P>(samples, theta, options, loss, &currentFolds);
    addPriors<P>(current, theta, options.priors);
    double lambda = 1e-4;
    termination = "iteration limit";
    for (int it = 0; it < options.maxIterations; ++it) {
      if (options.cancelled && options.cancelled()) throw std::runtime_error("cancelled");
      ++totalIterations;
      Eigen::Matrix<double, P, P> a = current.h;
      a.diagonal() += lambda * current.h.diagonal().cwiseMax(1e-12);
      const Eigen::Matrix<double, P, 1> step = a.ldlt().solve(-current.g);
      Theta trial = theta;
      trial.head<P>() += step;
      bool accepted = false;
      if (step.allFinite() && plausible(trial, options.shape)) {
        auto next = accumulate<P>(samples, trial, options, loss, &trialFolds);
        addPriors<P>(next, trial, options.priors);
        if (next.cost <= current.cost) {
          const double gain = current.cost - next.cost;
          theta = trial;
          current = next;
          currentFolds.swap(trialFolds);
          accepted = true;
          lambda = std::max(lambda * 0.2, 1e-12);
          if (gain <= 1e-8 * current.cost + 1e-300 ||
              step.norm() <= 1e-12 * (1.0 + theta.head<P>().norm())) {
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
    out.information.setZero();
    out.information.topLeftCorner<P, P>() = current.h;
    last = current;
    out.foldInformation.assign(currentFolds.size(), Matrix9::Zero());
    out.foldGradient.assign(currentFolds.size(), Theta::Zero());
    for (std::size_t k = 0; k < currentFolds.size(); ++k) {
      out.foldInformation[k].topLeftCorner<P, P>() = currentFolds[k].h;
      out.foldGradient[k].head<P>() = currentFolds[k].g;
    }
  }
  // Final statistics (unweighted RMS, weighted sigma, count of down-weighted samples) come
  // from the last accumulation, which is at the final theta.
  const double ss = last.ss, wss = last.wss, wsum = last.wsum;
  out.downweighted = last.downweighted;
  const double n = static_cast<double>(samples.size());
  out.residualRms = std::sqrt(ss / n);
  out.sigmaEstimate = std::sqrt(wss / std::max(1.0, wsum - P));
  out.theta = theta;
  out.iterations = totalIterations;
  out.termination = termination;
  return out;
}

template <int P>
CrossValidation crossValidateP(const std::vector<Eigen::Vector3d>& samples,
                               const std::vector<std::uint8_t>& folds, int foldCount,
                               const Refined& fit, const RefineOptions& options) {
  Loss loss;
  loss.invSigma2 = 1.0 / (options.noiseSigma * options.noiseSigma);
  if (options.robust) {
    loss.robust = true;
    loss.scale = kCauchy * fit.robustScale;
  }
  std::vector<Normal<P>> perFold(static_cast<std::size_t>(foldCount));
  const Eigen::Matrix3d w = softIronOf(fit.theta, options.shape);
  if (fit.foldInformation.size() == perFold.size()) {
    // The last LM pass kept them (same point, same loss).
    for (int k = 0; k < foldCount; ++k) {
      perFold[k].h = fit.foldInformation[k].topLeftCorner<P, P>();
      perFold[k].g = fit.foldGradient[k].head<P>();
    }
  } else {
    for (std::size_t i = 0; i < samples.size(); ++i)
      addSample<P>(perFold[folds[i]], w, fit.theta, samples, i, options, loss);
  }
  const Eigen::Matrix<double, P, P> total = fit.information.topLeftCorner<P, P>();
  std::vector<Theta> thetas(static_cast<std::size_t>(foldCount), fit.theta);
  std::vector<Eigen::Matrix3d> ws(static_cast<std::size_t>(foldCount));
  for (int k = 0; k < foldCount; ++k) {
    const Eigen::Matrix<double, P, P> hk = perFold[k].h.template selfadjointView<Eigen::Lower>();
    const Eigen::Matrix<double, P, P> train = total - hk;
    thetas[k].head<P>() += train.ldlt().solve(perFold[k].g);
    ws[k] = softIronOf(thetas[k], options.shape);
  }
  // Held-out residuals; a robust fit clips them at 3 sigma so outliers do not pick the model.
  const double clip = options.robust ? 3.0 * fit.robustScale : INFINITY;
  double held = 0, train = 0, wsum = 0;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const int k = folds[i];
    const Eigen::Vector3d& m = samples[i];
    const double r =
        std::min(std::abs((ws[k] * (m - thetas[k].head<3>())).norm() - thetas[k](3)), clip);
    const double r0 =
        std::min(std::abs((w * (m - fit.theta.head<3>())).norm() - fit.theta(3)), clip);
    const double sw = options.weights ? (*options.weights)[i] : 1.0;
    held += sw * r * r;
    train += sw * r0 * r0;
    wsum += sw;
  }
  return {std::sqrt(held / wsum), std::sqrt(train / wsum)};
}

}  // namespace

Matrix9 priorInformation(const Priors& priors, int p) {
  Matrix9 m = Matrix9::Zero();
  for (int i = 0; i < p; ++i)
    if (priors.sigma(i) > 0) m(i, i) = 1.0 / (priors.sigma(i) * priors.sigma(i));
  return m;
}

int parameterCount(Shape shape) {
  switch (shape) {
    case Shape::Sphere:
      return 4;
    case Shape::Diagonal:
      return 6;
    case Shape::Full:
      return 9;
  }
  return 9;
}

Eigen::Matrix3d softIronOf(const Theta& t, Shape shape) {
  Eigen::Matrix3d w = Eigen::Matrix3d::Identity();
  if (shape == Shape::Sphere) return w;
  w(0, 0) = 1 + t(4);
  w(1, 1) = 1 + t(5);
  w(2, 2) = 1 - t(4) - t(5);
  if (shape == Shape::Full) {
    w(0, 1) = w(1, 0) = t(6);
    w(0, 2) = w(2, 0) = t(7);
    w(1, 2) = w(2, 1) = t(8);
  }
  return w;
}

Theta thetaFrom(const EllipsoidEstimate& start, Shape shape) {
  Theta t = Theta::Zero();
  const double s = 3.0 / start.softIron.trace();
  const Eigen::Matrix3d w = start.softIron * s;
  t.head<3>() = start.hardIron;
  t(3) = start.fieldStrength * s;
  if (shape != Shape::Sphere) {
    t(4) = w(0, 0) - 1;
    t(5) = w(1, 1) - 1;
  }
  if (shape == Shape::Full) {
    t(6) = 0.5 * (w(0, 1) + w(1, 0));
    t(7) = 0.5 * (w(0, 2) + w(2, 0));
    t(8) = 0.5 * (w(1, 2) + w(2, 1));
  }
  if (shape == Shape::Sphere) t(3) = start.fieldStrength * std::cbrt(1.0);
  return t;
}

double residualOf(const Theta& theta, Shape shape, const Eigen::Vector3d& m) {
  return (softIronOf(theta, shape) * (m - theta.head<3>())).norm() - theta(3);
}

Refined refine(const std::vector<Eigen::Vector3d>& samples, const Theta& start,
               const RefineOptions& options) {
  switch (options.shape) {
    case Shape::Sphere:
      return refineP<4>(samples, start, options);
    case Shape::Diagonal:
      return refineP<6>(samples, start, options);
    case Shape::Full:
      return refineP<9>(samples, start, options);
  }
  throw std::logic_error("unknown shape");
}

CrossValidation crossValidate(const std::vector<Eigen::Vector3d>& samples,
                              const std::vector<std::uint8_t>& folds, int foldCount,
                              const Refined& fit, const RefineOptions& options) {
  switch (options.shape) {
    case Shape::Sphere:
      return crossValidateP<4>(samples, folds, foldCount, fit, options);
    case Shape::Diagonal:
      return crossValidateP<6>(samples, folds, foldCount, fit, options);
    case Shape::Full:
      return crossValidateP<9>(samples, folds, foldCount, fit, options);
  }
  throw std::logic_error("unknown shape");
}

}  // namespace magcal::fit
