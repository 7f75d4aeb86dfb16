#include "core/calibration/gyro_hard_iron.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>

#include "core/common/input_error.h"

namespace magcal {
namespace {

struct Normal {
  Eigen::Matrix3d a = Eigen::Matrix3d::Zero();
  Eigen::Vector3d y = Eigen::Vector3d::Zero();
  double rhsSquared = 0.0;
  std::size_t count = 0;
  [[nodiscard]] Eigen::Vector3d solve() const { return a.ldlt().solve(y); }
  [[nodiscard]] double residualSquared(const Eigen::Vector3d& b) const {
    return std::max(0.0, rhsSquared - 2.0 * b.dot(y) + b.dot(a * b));
  }
};

class Problem {
 public:
  Problem(const std::vector<Eigen::Vector3d>& mag, const std::vector<Eigen::Vector3d>& gyro,
          const std::vector<double>& time, std::size_t span, double maxGap)
      : mag_(mag), gyro_(gyro), time_(time), span_(span) {
    // A gap (dropped samples) inside a span would make the integrated rotation wrong: skip it.
    for (std::size_t i = 0; i + span < mag.size(); ++i) {
      bool ok = true;
      for (std::size_t j = i; j < i + span && ok; ++j) ok = time[j + 1] - time[j] <= maxGap;
      if (ok) starts_.push_back(i);
    }
  }

  /// Normal equations at a lag; with `scores`, also the covariance of b by the cluster
  /// sandwich over `blocks` contiguous time blocks (model errors are correlated in time, so
  /// the formal residual covariance would be too small).
  [[nodiscard]] Normal normalAt(double lag, const Eigen::Vector3d* b = nullptr,
                                Eigen::Matrix3d* scores = nullptr, int blocks = 20) const {
    constexpr int kSteps = 2;  // sub-steps per sample interval (midpoint rule)
    // Rotation of every sample interval once; each span multiplies its intervals' rotations.
    std::vector<Eigen::Matrix3d> steps(time_.size(), Eigen::Matrix3d::Identity());
    std::vector<bool> valid(time_.size(), true);
    for (std::size_t j = 0; j + 1 < time_.size(); ++j) {
      const double h = (time_[j + 1] - time_[j]) / kSteps;
      for (int s = 0; s < kSteps && valid[j]; ++s) {
        const auto w = gyroAt(j, time_[j] + (s + 0.5) * h + lag);
        valid[j] = w.has_value();
        const double angle = valid[j] ? w->norm() * h : 0.0;
        // The body-frame field turns by -omega dt.
        if (angle > 0)
          steps[j] = Eigen::AngleAxisd(-angle, *w / w->norm()).toRotationMatrix() * steps[j];
      }
    }
    Normal n;
    Eigen::Vector3d blockScore = Eigen::Vector3d::Zero();
    std::size_t block = 0;
    if (scores) scores->setZero();
    for (std::size_t k = 0; k < starts_.size(); ++k) {
      const std::size_t i = starts_[k];
      if (scores && k * static_cast<std::size_t>(blocks) / starts_.size() != block) {
        *scores += blockScore * blockScore.transpose();
        blockScore.setZero();
        block = k * static_cast<std::size_t>(blocks) / starts_.size();
      }
      Eigen::Matrix3d phi = Eigen::Matrix3d::Identity();
      bool ok = true;
      for (std::size_t j = i; j < i + span_ && ok; ++j) {
        ok = valid[j];
        phi = steps[j] * phi;
      }
      if (!ok) continue;
      const Eigen::Matrix3d m = Eigen::Matrix3d::Identity() - phi;
      const Eigen::Vector3d rhs = mag_[i + span_] - phi * mag_[i];
      n.a += m.transpose() * m;
      n.y += m.transpose() * rhs;
      n.rhsSquared += rhs.squaredNorm();
      ++n.count;
      if (scores) blockScore += m.transpose() * (rhs - m * *b);
    }
    if (scores) *scores += blockScore * blockScore.transpose();
    return n;
  }

  [[nodiscard]] double costAt(double lag) const {
    const Normal n = normalAt(lag);
    if (n.count < 10) return HUGE_VAL;
    return n.residualSquared(n.solve()) / static_cast<double>(n.count);
  }

 private:
  // Linear interpolation of the gyroscope at time t, searched near sample i.
  [[nodiscard]] std::optional<Eigen::Vector3d> gyroAt(std::size_t i, double t) const {
    std::size_t k = i;
    while (k > 0 && time_[k] > t) --k;
    while (k + 1 < time_.size() && time_[k + 1] <= t) ++k;
    if (time_[k] > t || k + 1 >= time_.size()) return std::nullopt;
    const double f = (t - time_[k]) / (time_[k + 1] - time_[k]);
    return (1.0 - f) * gyro_[k] + f * gyro_[k + 1];
  }

  const std::vector<Eigen::Vector3d>& mag_;
  const std::vector<Eigen::Vector3d>& gyro_;
  const std::vector<double>& time_;
  std::size_t span_;
  std::vector<std::size_t> starts_;
};

void validate(const std::vector<Eigen::Vector3d>& mag, const std::vector<Eigen::Vector3d>& gyro,
              const std::vector<double>& time) {
  if (gyro.size() != mag.size())
    throw InputError("gyroscope", 0,
                     "has " + std::to_string(gyro.size()) + " samples, the magnetometer " +
                         std::to_string(mag.size()));
  if (time.size() != mag.size())
    throw InputError("time", 0,
                     "has " + std::to_string(time.size()) + " samples, the magnetometer " +
                         std::to_string(mag.size()));
  for (std::size_t i = 0; i < mag.size(); ++i) {
    if (!gyro[i].allFinite())
      throw InputError("gyroscope", static_cast<long>(i + 1), "sample is NaN or infinite");
    if (!std::isfinite(time[i]))
      throw InputError("time", static_cast<long>(i + 1), "time stamp is NaN or infinite");
    if (i > 0 && !(time[i] > time[i - 1]))
      throw InputError("time", static_cast<long>(i + 1),
                       "time stamp " + std::to_string(time[i]) + " is not after the previous one");
  }
}

}  // namespace

std::optional<GyroHardIron> estimateGyroHardIron(const std::vector<Eigen::Vector3d>& mag,
                                                 const std::vector<Eigen::Vector3d>& gyro,
                                                 const std::vector<double>& time,
                                                 const GyroHardIronOptions& options,
                                                 std::string* whyNot) {
  validate(mag, gyro, time);
  const auto refuse = [&](const std::string& why) -> std::optional<GyroHardIron> {
    if (whyNot) *whyNot = why;
    return std::nullopt;
  };
  if (mag.size() < options.minSamples + 2) return refuse("too few samples for the gyroscope");
  std::vector<double> steps(time.size() - 1);
  for (std::size_t i = 0; i + 1 < time.size(); ++i) steps[i] = time[i + 1] - time[i];
  std::nth_element(steps.begin(), steps.begin() + steps.size() / 2, steps.end());
  const double dt = steps[steps.size() / 2];
  const auto span = static_cast<std::size_t>(std::max(1.0, std::round(options.spanSeconds / dt)));
  const Problem problem(mag, gyro, time, span, 2.5 * dt);

  // Lag: grid over +-maxLagSamples in half samples, then twice a parabola through the best
  // point and neighbours (half a sample, then a tenth) instead of a fine grid: a third of the
  // cost, the same lag within 0.01 sample on BROAD 32.
  const double coarse = 0.5 * dt;
  const int half = static_cast<int>(std::round(options.maxLagSamples * dt / coarse));
  double lag = 0.0, best = HUGE_VAL;
  for (int k = -half; k <= half; ++k) {
    const double c = problem.costAt(k * coarse);
    if (c < best) {
      best = c;
      lag = k * coarse;
    }
  }
  if (!std::isfinite(best)) return refuse("too few samples for the gyroscope");
  for (const double step : {coarse, 0.1 * dt}) {
    if (half == 0) break;
    const double c0 = problem.costAt(lag - step), c2 = problem.costAt(lag + step);
    const double curvature = c0 - 2 * best + c2;
    if (!(curvature > 0)) break;
    const double shift = std::clamp(0.5 * (c0 - c2) / curvature, -1.0, 1.0) * step;
    const double c = problem.costAt(lag + shift);
    if (c <= best) {
      best = c;
      lag += shift;
    }
  }

  const Normal n = problem.normalAt(lag);
  if (n.count < options.minSamples) return refuse("too few samples for the gyroscope");
  GyroHardIron g;
  g.used = n.count;
  g.lagSeconds = lag;
  g.spanSeconds = static_cast<double>(span) * dt;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(n.a / static_cast<double>(n.count),
                                                     Eigen::EigenvaluesOnly);
  g.excitation = eig.eigenvalues()(0);
  if (g.excitation < options.minExcitation)
    return refuse("the gyroscope shows rotation about fewer than two axes (excitation " +
                  std::to_string(g.excitation).substr(0, 7) + ")");
  g.hardIron = n.solve();
  const double ss = n.residualSquared(g.hardIron);
  g.residualRms = std::sqrt(ss / static_cast<double>(n.count));
  Eigen::Matrix3d scores;
  (void)problem.normalAt(lag, &g.hardIron, &scores);
  const Eigen::Matrix3d inverse = n.a.inverse();
  g.covariance = inverse * scores * inverse;
  return g;
}

}  // namespace magcal
