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

constexpr int kBlock = 32;  // samples per block: the Jacobian rows of a block stay in L1

// Residuals, IRLS weights and Jacobian rows of one block of samples, then its contribution to
// the normal equations: one dot product of two Jacobian rows per entry of h.
template <int P>
struct BlockKernel {
  alignas(64) double jac[P][kBlock];  // row k: d r / d theta_k of every sample of the block
  alignas(64) double jw[P][kBlock];   // the same rows times the sample's total weight
  alignas(64) double res[kBlock], wt[kBlock];

  void add(const SampleColumns& c, std::size_t begin, int n, const Eigen::Matrix3d& w,
           const Theta& theta, const Loss& loss, Normal<P>& ne) {
    const double* __restrict x = c.x.data() + begin;
    const double* __restrict y = c.y.data() + begin;
    const double* __restrict z = c.z.data() + begin;
    const double* __restrict sw = c.weight.data() + begin;
    const double b0 = theta(0), b1 = theta(1), b2 = theta(2), radius = theta(3);
    const double w00 = w(0, 0), w01 = w(0, 1), w02 = w(0, 2), w11 = w(1, 1), w12 = w(1, 2),
                 w22 = w(2, 2);
    // W is symmetric, so W e takes the same six coefficients as W u. The square roots go
    // through Eigen (no errno), so both loops vectorise; the second recomputes W u rather than
    // storing it.
    for (int i = 0; i < n; ++i) {
      const double ux = x[i] - b0, uy = y[i] - b1, uz = z[i] - b2;
      const double yx = w00 * ux + w01 * uy + w02 * uz;
      const double yy = w01 * ux + w11 * uy + w12 * uz;
      const double yz = w02 * ux + w12 * uy + w22 * uz;
      res[i] = yx * yx + yy * yy + yz * yz;
    }
    Eigen::Map<Eigen::ArrayXd> norms(res, n);
    norms = norms.sqrt();
    for (int i = 0; i < n; ++i) {
      const double ux = x[i] - b0, uy = y[i] - b1, uz = z[i] - b2;
      const double yx = w00 * ux + w01 * uy + w02 * uz;
      const double yy = w01 * ux + w11 * uy + w12 * uz;
      const double yz = w02 * ux + w12 * uy + w22 * uz;
      const double inv = 1.0 / res[i];
      const double ex = yx * inv, ey = yy * inv, ez = yz * inv;
      res[i] -= radius;
      jac[0][i] = -(w00 * ex + w01 * ey + w02 * ez);
      jac[1][i] = -(w01 * ex + w11 * ey + w12 * ez);
      jac[2][i] = -(w02 * ex + w12 * ey + w22 * ez);
      jac[3][i] = -1.0;
      if constexpr (P >= 6) {
        jac[4][i] = ex * ux - ez * uz;
        jac[5][i] = ey * uy - ez * uz;
      }
      if constexpr (P >= 9) {
        jac[6][i] = ex * uy + ey * ux;
        jac[7][i] = ex * uz + ez * ux;
        jac[8][i] = ey * uz + ez * uy;
      }
    }
    double cost = 0, ss = 0, wss = 0, wsum = 0;
    if (!loss.robust) {
      for (int i = 0; i < n; ++i) {
        const double r2 = res[i] * res[i];
        ss += r2;
        wss += sw[i] * r2;
        wsum += sw[i];
        wt[i] = sw[i] * loss.invSigma2;
      }
      cost = 0.5 * wss * loss.invSigma2;
    } else {
      for (int i = 0; i < n; ++i) {
        double rho, lw;
        const double r = res[i];
        loss.eval(r, rho, lw);
        cost += sw[i] * rho;
        ss += r * r;
        wss += sw[i] * lw * r * r;
        wsum += sw[i] * lw;
        ne.downweighted += lw < 0.5;
        wt[i] = sw[i] * lw * loss.invSigma2;
      }
    }
    ne.cost += cost;
    ne.ss += ss;
    ne.wss += wss;
    ne.wsum += wsum;
    for (int i = n; i < kBlock; ++i) {  // a short last block: the rest adds exact zeros
      res[i] = wt[i] = 0.0;
      for (int k = 0; k < P; ++k) jac[k][i] = 0.0;
    }
    for (int k = 0; k < P; ++k)
      for (int i = 0; i < kBlock; ++i) jw[k][i] = jac[k][i] * wt[i];
    using Row = Eigen::Map<const Eigen::Matrix<double, kBlock, 1>, Eigen::Aligned64>;
    const Row r(res);
    for (int a = 0; a < P; ++a) {
      const Row ja(jw[a]);
      for (int b = 0; b <= a; ++b) ne.h(a, b) += ja.dot(Row(jac[b]));
      ne.g(a) += ja.dot(r);
    }
  }
};

// Normal equations over [begin, end) of the columns (lower triangle of h).
template <int P>
void accumulateRange(const SampleColumns& c, std::size_t begin, std::size_t end,
                     const Eigen::Matrix3d& w, const Theta& theta, const Loss& loss,
                     BlockKernel<P>& kernel, Normal<P>& ne) {
  for (std::size_t s = begin; s < end; s += kBlock)
    kernel.add(c, s, static_cast<int>(std::min<std::size_t>(kBlock, end - s)), w, theta, loss, ne);
}

template <int P>
Normal<P> accumulate(const SampleColumns& c, const Theta& theta, const RefineOptions& o,
                     const Loss& loss, std::vector<Normal<P>>* perFold = nullptr) {
  Normal<P> ne;
  BlockKernel<P> kernel;
  const Eigen::Matrix3d w = softIronOf(theta, o.shape);
  const int folds = c.foldCount();
  if (folds > 1 && perFold) {
    perFold->assign(static_cast<std::size_t>(folds), Normal<P>{});
    for (int k = 0; k < folds; ++k) {
      auto& f = (*perFold)[static_cast<std::size_t>(k)];
      accumulateRange<P>(c, c.foldBegin[k], c.foldBegin[k + 1], w, theta, loss, kernel, f);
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
  accumulateRange<P>(c, 0, c.size(), w, theta, loss, kernel, ne);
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

// |residual| of every sample at theta (vectorisable).
void absResiduals(const SampleColumns& c, std::size_t begin, std::size_t end, const Theta& theta,
                  Shape shape, double* out) {
  const Eigen::Matrix3d w = softIronOf(theta, shape);
  const double b0 = theta(0), b1 = theta(1), b2 = theta(2), radius = theta(3);
  const double w00 = w(0, 0), w01 = w(0, 1), w02 = w(0, 2), w11 = w(1, 1), w12 = w(1, 2),
               w22 = w(2, 2);
  const double* __restrict x = c.x.data();
  const double* __restrict y = c.y.data();
  const double* __restrict z = c.z.data();
  for (std::size_t i = begin; i < end; ++i) {
    const double ux = x[i] - b0, uy = y[i] - b1, uz = z[i] - b2;
    const double yx = w00 * ux + w01 * uy + w02 * uz;
    const double yy = w01 * ux + w11 * uy + w12 * uz;
    const double yz = w02 * ux + w12 * uy + w22 * uz;
    out[i] = yx * yx + yy * yy + yz * yz;
  }
  Eigen::Map<Eigen::ArrayXd> r(out + begin, static_cast<Eigen::Index>(end - begin));
  r = (r.sqrt() - radius).abs();  // Eigen's sqrt vectorises (no errno)
}

double robustSigma(const SampleColumns& c, const Theta& theta, Shape shape) {
  std::vector<double> r(c.size());
  absResiduals(c, 0, c.size(), theta, shape, r.data());
  auto mid = r.begin() + static_cast<long>(r.size() / 2);
  std::nth_element(r.begin(), mid, r.end());
  return 1.4826 * *mid;
}

template <int P>
Refined refineP(const SampleColumns& samples, Theta theta, const RefineOptions& options) {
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
CrossValidation crossValidateP(const SampleColumns& c, const Refined& fit,
                               const RefineOptions& options) {
  const int foldCount = c.foldCount();
  Loss loss;
  loss.invSigma2 = 1.0 / (options.noiseSigma * options.noiseSigma);
  if (options.robust) {
    loss.robust = true;
    loss.scale = kCauchy * fit.robustScale;
  }
  std::vector<Normal<P>> perFold(static_cast<std::size_t>(foldCount));
  if (fit.foldInformation.size() == perFold.size()) {
    // The last LM pass kept them (same point, same loss).
    for (int k = 0; k < foldCount; ++k) {
      perFold[k].h = fit.foldInformation[k].topLeftCorner<P, P>();
      perFold[k].g = fit.foldGradient[k].head<P>();
    }
  } else {
    const Eigen::Matrix3d w = softIronOf(fit.theta, options.shape);
    BlockKernel<P> kernel;
    for (int k = 0; k < foldCount; ++k)
      accumulateRange<P>(c, c.foldBegin[k], c.foldBegin[k + 1], w, fit.theta, loss, kernel,
                         perFold[k]);
  }
  const Eigen::Matrix<double, P, P> total = fit.information.topLeftCorner<P, P>();
  // Held-out residuals; a robust fit clips them at 3 sigma so outliers do not pick the model.
  const double clip = options.robust ? 3.0 * fit.robustScale : INFINITY;
  std::vector<double> held(c.size()), train(c.size());
  absResiduals(c, 0, c.size(), fit.theta, options.shape, train.data());
  std::vector<Theta> leaveFoldOut;
  for (int k = 0; k < foldCount; ++k) {
    const Eigen::Matrix<double, P, P> hk = perFold[k].h.template selfadjointView<Eigen::Lower>();
    const Eigen::Matrix<double, P, P> rest = total - hk;
    Theta theta = fit.theta;
    theta.head<P>() += rest.ldlt().solve(perFold[k].g);
    absResiduals(c, c.foldBegin[k], c.foldBegin[k + 1], theta, options.shape, held.data());
    leaveFoldOut.push_back(theta);
  }
  using Column = Eigen::Map<const Eigen::ArrayXd>;
  const auto n = static_cast<Eigen::Index>(c.size());
  const Column heldR(held.data(), n), trainR(train.data(), n), sw(c.weight.data(), n);
  const double wsum = sw.sum();
  std::vector<double> foldMse;
  for (int k = 0; k < foldCount; ++k) {
    const auto b = static_cast<Eigen::Index>(c.foldBegin[k]);
    const auto m = static_cast<Eigen::Index>(c.foldBegin[k + 1]) - b;
    const double wk = sw.segment(b, m).sum();
    foldMse.push_back(
        wk > 0 ? (sw.segment(b, m) * heldR.segment(b, m).min(clip).square()).sum() / wk : 0.0);
  }
  return {std::sqrt((sw * heldR.min(clip).square()).sum() / wsum),
          std::sqrt((sw * trainR.min(clip).square()).sum() / wsum), std::move(leaveFoldOut),
          std::move(foldMse)};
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

SampleColumns columnsOf(const std::vector<Eigen::Vector3d>& samples,
                        const std::vector<std::uint8_t>* folds, int foldCount,
                        const std::vector<double>* weights) {
  const int count = folds ? std::max(foldCount, 1) : 1;
  SampleColumns c;
  c.foldBegin.assign(static_cast<std::size_t>(count) + 1, 0);
  if (folds)
    for (std::uint8_t k : *folds) ++c.foldBegin[static_cast<std::size_t>(k) + 1];
  else
    c.foldBegin[1] = samples.size();
  for (int k = 0; k < count; ++k) c.foldBegin[k + 1] += c.foldBegin[k];
  const auto n = static_cast<Eigen::Index>(samples.size());
  c.x.resize(n);
  c.y.resize(n);
  c.z.resize(n);
  c.weight.resize(n);
  std::vector<std::size_t> next(c.foldBegin.begin(), c.foldBegin.end() - 1);
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const auto j = static_cast<Eigen::Index>(folds ? next[(*folds)[i]]++ : i);
    c.x(j) = samples[i].x();
    c.y(j) = samples[i].y();
    c.z(j) = samples[i].z();
    c.weight(j) = weights ? (*weights)[i] : 1.0;
  }
  return c;
}

Refined refine(const SampleColumns& columns, const Theta& start, const RefineOptions& options) {
  switch (options.shape) {
    case Shape::Sphere:
      return refineP<4>(columns, start, options);
    case Shape::Diagonal:
      return refineP<6>(columns, start, options);
    case Shape::Full:
      return refineP<9>(columns, start, options);
  }
  throw std::logic_error("unknown shape");
}

Refined refine(const std::vector<Eigen::Vector3d>& samples, const Theta& start,
               const RefineOptions& options) {
  return refine(columnsOf(samples, options.folds, options.foldCount, options.weights), start,
                options);
}

CrossValidation crossValidate(const SampleColumns& columns, const Refined& fit,
                              const RefineOptions& options) {
  switch (options.shape) {
    case Shape::Sphere:
      return crossValidateP<4>(columns, fit, options);
    case Shape::Diagonal:
      return crossValidateP<6>(columns, fit, options);
    case Shape::Full:
      return crossValidateP<9>(columns, fit, options);
  }
  throw std::logic_error("unknown shape");
}

CrossValidation crossValidate(const std::vector<Eigen::Vector3d>& samples,
                              const std::vector<std::uint8_t>& folds, int foldCount,
                              const Refined& fit, const RefineOptions& options) {
  return crossValidate(columnsOf(samples, &folds, foldCount, options.weights), fit, options);
}

}  // namespace magcal::fit
