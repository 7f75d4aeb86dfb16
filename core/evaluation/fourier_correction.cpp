#include "core/evaluation/fourier_correction.h"

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <cmath>
#include <stdexcept>

#include "core/heading/angles.h"

namespace magcal::evaluation {
namespace {

Eigen::VectorXd basis(double headingDeg, int order) {
  Eigen::VectorXd b(1 + 2 * order);
  const double h = headingDeg * heading::kRadPerDeg;
  b[0] = 1.0;
  for (int k = 1; k <= order; ++k) b[2 * k - 1] = std::sin(k * h), b[2 * k] = std::cos(k * h);
  return b;
}

}  // namespace

FourierCorrection FourierCorrection::fit(const std::vector<double>& h, const std::vector<double>& d,
                                         int order, double ridge) {
  if (order < 0) throw std::invalid_argument("Fourier order must be >= 0");
  const int p = 1 + 2 * order;
  if (h.size() != d.size() || long(h.size()) < p)
    throw std::invalid_argument("Fourier fit: need at least " + std::to_string(p) + " samples");
  Eigen::MatrixXd ata = Eigen::MatrixXd::Zero(p, p);
  Eigen::VectorXd atb = Eigen::VectorXd::Zero(p);
  for (std::size_t i = 0; i < h.size(); ++i) {
    const Eigen::VectorXd b = basis(h[i], order);
    ata.selfadjointView<Eigen::Lower>().rankUpdate(b);
    atb += b * d[i];
  }
  ata = ata.selfadjointView<Eigen::Lower>();
  ata.diagonal().tail(p - 1).array() += ridge * double(h.size());
  FourierCorrection f;
  f.order_ = order;
  const Eigen::VectorXd c = ata.ldlt().solve(atb);
  f.coef_.assign(c.data(), c.data() + c.size());
  return f;
}

double FourierCorrection::correctionDeg(double headingDeg) const {
  const Eigen::VectorXd b = basis(headingDeg, order_);
  double s = 0;
  for (int i = 0; i < b.size(); ++i) s += b[i] * coef_[i];
  return s;
}

nlohmann::json FourierCorrection::toJson() const {
  return {
      {"order", order_},
      {"coefficients", coef_},
      {"form", "A + sum_k B_k sin(k h) + C_k cos(k h), coefficients A, B_1, C_1, B_2, C_2, ..."}};
}

FourierCorrection FourierCorrection::fromJson(const nlohmann::json& j) {
  if (!j.contains("order") || !j.contains("coefficients"))
    throw std::invalid_argument("Fourier correction: needs 'order' and 'coefficients'");
  // Far above the orders fitted (the deviation table is order 2, the Fourier baseline a few):
  // checked as a double first, because converting 1e300 to int is undefined behaviour.
  constexpr int kMaxOrder = 64;
  const auto& order = j.at("order");
  const double d = order.is_number() ? order.get<double>() : -1.0;
  if (!(d >= 0 && d <= kMaxOrder) || d != std::floor(d))
    throw std::invalid_argument("Fourier correction: 'order' must be a whole number from 0 to " +
                                std::to_string(kMaxOrder));
  FourierCorrection f;
  f.order_ = static_cast<int>(d);
  f.coef_ = j.at("coefficients").get<std::vector<double>>();
  if (long(f.coef_.size()) != 1 + 2 * f.order_)
    throw std::invalid_argument("Fourier correction: order and coefficient count disagree");
  for (double c : f.coef_)
    if (!std::isfinite(c))
      throw std::invalid_argument("Fourier correction: coefficient not finite");
  return f;
}

}  // namespace magcal::evaluation
