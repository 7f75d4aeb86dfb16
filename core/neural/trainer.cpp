#include "core/neural/trainer.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>
#include <stdexcept>
#include <vector>

namespace magcal::neural {
namespace {

double mse(const Mlp& net, const Eigen::MatrixXd& x, const Eigen::MatrixXd& t) {
  if (x.cols() == 0) return std::numeric_limits<double>::quiet_NaN();
  return (net.forward(x) - t).squaredNorm() / double(x.cols());
}

bool cancelled(const TrainOptions& o) {
  return o.cancel && o.cancel->load(std::memory_order_relaxed);
}

// Early stopping bookkeeping shared by both trainers: remembers the best parameters by validation.
class EarlyStopping {
 public:
  EarlyStopping(const TrainOptions& o, bool haveValidation)
      : patience_(o.patience), minImprovement_(o.minImprovement), active_(haveValidation) {}
  // Returns true when training should stop.
  bool observe(const Mlp& net, double validationMse) {
    if (!active_) return false;
    if (validationMse < best_ * (1.0 - minImprovement_) || best_ == kInf) {
      best_ = validationMse;
      bestParams_ = net.parameters();
      waited_ = 0;
      return false;
    }
    if (validationMse < best_) {  // small improvement: keep it but keep counting
      best_ = validationMse;
      bestParams_ = net.parameters();
    }
    return ++waited_ >= patience_;
  }
  void restore(Mlp& net) const {
    if (active_ && bestParams_.size() == net.parameterCount()) net.setParameters(bestParams_);
  }

 private:
  static constexpr double kInf = std::numeric_limits<double>::infinity();
  int patience_;
  double minImprovement_;
  bool active_;
  double best_ = kInf;
  int waited_ = 0;
  Eigen::VectorXd bestParams_;
};

void finish(Mlp& net, const EarlyStopping& stop, const Eigen::MatrixXd& x, const Eigen::MatrixXd& t,
            const Eigen::MatrixXd& xv, const Eigen::MatrixXd& tv, TrainReport& r) {
  stop.restore(net);
  r.trainMse = mse(net, x, t);
  r.validationMse = mse(net, xv, tv);
}

TrainReport trainLm(Mlp& net, const Eigen::MatrixXd& x, const Eigen::MatrixXd& t,
                    const Eigen::MatrixXd& xv, const Eigen::MatrixXd& tv, const TrainOptions& o) {
  TrainReport r;
  EarlyStopping stop(o, xv.cols() > 0);
  const double n = double(x.cols());
  const Eigen::VectorXd mask = net.weightMask();
  const int p = net.parameterCount();
  double mu = o.mu;
  Eigen::MatrixXd y, jac;
  auto objective = [&](const Mlp& m) {
    const Eigen::VectorXd th = m.parameters();
    return (m.forward(x) - t).squaredNorm() / n +
           o.weightDecay * (th.array() * mask.array()).square().sum();
  };
  double e = objective(net);
  r.stopReason = "max epochs";
  for (int epoch = 1; epoch <= o.maxEpochs; ++epoch) {
    if (cancelled(o)) {
      r.cancelled = true;
      r.stopReason = "cancelled";
      break;
    }
    net.jacobian(x, y, jac);
    Eigen::VectorXd residual = (y - t).reshaped();
    Eigen::MatrixXd a = Eigen::MatrixXd::Zero(p, p);
    a.selfadjointView<Eigen::Lower>().rankUpdate(jac.transpose(), 1.0 / n);
    a = a.selfadjointView<Eigen::Lower>();
    a.diagonal() += o.weightDecay * mask;
    const Eigen::VectorXd g = jac.transpose() * residual / n +
                              o.weightDecay * (mask.array() * net.parameters().array()).matrix();
    const Eigen::VectorXd theta = net.parameters();
    bool accepted = false;
    double eNew = e;
    while (mu < 1e10) {
      Eigen::MatrixXd damped = a;
      damped.diagonal().array() += mu;
      const Eigen::VectorXd step = damped.ldlt().solve(-g);
      net.setParameters(theta + step);
      eNew = objective(net);
      if (std::isfinite(eNew) && eNew < e) {
        accepted = true;
        mu = std::max(mu * 0.1, 1e-12);
        break;
      }
      mu *= 10.0;
    }
    r.epochs = epoch;
    if (!accepted) {
      net.setParameters(theta);
      r.stopReason = "converged";
      break;
    }
    const double decrease = (e - eNew) / std::max(e, 1e-300);
    e = eNew;
    const double val = mse(net, xv, tv);
    if (o.progress) {
      // The objective minus the penalty is the training MSE: no extra pass over the data.
      const double penalty =
          o.weightDecay * (net.parameters().array() * mask.array()).square().sum();
      o.progress({epoch, e - penalty, val});
    }
    if (stop.observe(net, val)) {
      r.stopReason = "early stopping";
      break;
    }
    if (decrease < 1e-10) {
      r.stopReason = "converged";
      break;
    }
  }
  finish(net, stop, x, t, xv, tv, r);
  return r;
}

TrainReport trainAdam(Mlp& net, const Eigen::MatrixXd& x, const Eigen::MatrixXd& t,
                      const Eigen::MatrixXd& xv, const Eigen::MatrixXd& tv, const TrainOptions& o) {
  TrainReport r;
  EarlyStopping stop(o, xv.cols() > 0);
  const Eigen::VectorXd mask = net.weightMask();
  const long n = x.cols();
  const int batch = std::max(1, std::min<int>(o.batchSize, int(n)));
  std::mt19937_64 rng(o.seed);
  std::vector<Eigen::Index> order(n);
  std::iota(order.begin(), order.end(), 0);
  Eigen::VectorXd m = Eigen::VectorXd::Zero(net.parameterCount()), v = m, grad;
  const double b1 = 0.9, b2 = 0.999, eps = 1e-8;
  long step = 0;
  r.stopReason = "max epochs";
  for (int epoch = 1; epoch <= o.maxEpochs; ++epoch) {
    std::shuffle(order.begin(), order.end(), rng);
    for (long start = 0; start < n; start += batch) {
      if (cancelled(o)) break;
      const long count = std::min<long>(batch, n - start);
      const std::vector<Eigen::Index> idx(order.begin() + start, order.begin() + start + count);
      net.gradient(x(Eigen::all, idx), t(Eigen::all, idx), grad);
      Eigen::VectorXd theta = net.parameters();
      grad = grad / double(count) + o.weightDecay * (mask.array() * theta.array()).matrix();
      ++step;
      m = b1 * m + (1 - b1) * grad;
      v = b2 * v + (1 - b2) * grad.cwiseProduct(grad);
      const double c1 = 1 - std::pow(b1, double(step)), c2 = 1 - std::pow(b2, double(step));
      theta.array() -= o.learningRate * (m.array() / c1) / ((v.array() / c2).sqrt() + eps);
      net.setParameters(theta);
    }
    r.epochs = epoch;
    if (cancelled(o)) {
      r.cancelled = true;
      r.stopReason = "cancelled";
      break;
    }
    const double val = mse(net, xv, tv);
    if (o.progress) o.progress({epoch, mse(net, x, t), val});
    if (stop.observe(net, val)) {
      r.stopReason = "early stopping";
      break;
    }
  }
  finish(net, stop, x, t, xv, tv, r);
  return r;
}

}  // namespace

Trainer parseTrainer(const std::string& name) {
  if (name == "lm") return Trainer::kLevenbergMarquardt;
  if (name == "adam") return Trainer::kAdam;
  throw std::invalid_argument("unknown trainer '" + name + "' (expected lm or adam)");
}

std::string toString(Trainer t) { return t == Trainer::kAdam ? "adam" : "lm"; }

TrainReport train(Mlp& net, const Eigen::MatrixXd& x, const Eigen::MatrixXd& target,
                  const Eigen::MatrixXd& xVal, const Eigen::MatrixXd& targetVal,
                  const TrainOptions& options) {
  if (x.rows() != net.inputs() || target.rows() != net.outputs() || x.cols() != target.cols())
    throw std::invalid_argument("training data does not match the network's inputs/outputs");
  if (xVal.cols() != targetVal.cols())
    throw std::invalid_argument("validation inputs and targets differ in count");
  if (x.cols() == 0) throw std::invalid_argument("no training samples");
  return options.trainer == Trainer::kAdam ? trainAdam(net, x, target, xVal, targetVal, options)
                                           : trainLm(net, x, target, xVal, targetVal, options);
}

}  // namespace magcal::neural
