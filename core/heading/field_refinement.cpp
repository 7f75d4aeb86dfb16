#include "core/heading/field_refinement.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/heading/angles.h"

namespace magcal::heading {
namespace {

constexpr int kParameters = 13;  // linear 9, offset 3, heading offset 1
/// deg^2: the smallest residual variance the prior is weighed against (a perfect fit would
/// otherwise switch the prior off).
constexpr double kMinResidualVarianceDeg2 = 1e-4;

// Gradient (deg per uT, body frame) of the tilt-compensated heading at a field whose levelled
// form is l.
Eigen::Vector3d headingGradient(const Eigen::Vector3d& l, const Eigen::Matrix3d& level) {
  const double h2 = std::max(l.x() * l.x() + l.y() * l.y(), 1e-12);
  return level.transpose() * Eigen::Vector3d(l.y(), -l.x(), 0.0) * (kDegPerRad / h2);
}

}  // namespace

FieldRefinement FieldRefinement::fit(const std::vector<Eigen::Vector3d>& field,
                                     const std::vector<Tilt>& tilt,
                                     const std::vector<double>& wantedDeg, double sampleRateHz,
                                     const FieldRefinementOptions& o) {
  const std::size_t n = field.size();
  if (n < std::size_t(kParameters) || tilt.size() != n || wantedDeg.size() != n)
    throw std::invalid_argument("field refinement: needs matching field, tilt and target samples");
  if (!(sampleRateHz > 0)) throw std::invalid_argument("field refinement: sample rate must be > 0");
  std::vector<double> magnitude(n);
  for (std::size_t i = 0; i < n; ++i) magnitude[i] = field[i].norm();
  std::nth_element(magnitude.begin(), magnitude.begin() + long(n / 2), magnitude.end());
  const double fieldScale = std::max(magnitude[n / 2], 1e-9);

  Eigen::VectorXd priorPrecision = Eigen::VectorXd::Zero(kParameters);
  priorPrecision.head<9>().setConstant(1.0 / (o.linearPriorSigma * o.linearPriorSigma));
  const double offsetSigma = o.offsetPriorFraction * fieldScale;
  priorPrecision.segment<3>(9).setConstant(1.0 / (offsetSigma * offsetSigma));
  const double sampleWeight = std::min(1.0, 1.0 / (sampleRateHz * o.correlationS));

  std::vector<Eigen::Matrix3d> level(n);
  std::vector<double> baseHeading(n);
  for (std::size_t i = 0; i < n; ++i) {
    level[i] = levellingRotation(tilt[i]);
    baseHeading[i] = magneticHeadingDeg(field[i], tilt[i]);
  }
  FieldRefinement r;
  r.empty_ = false;
  Eigen::VectorXd p = Eigen::VectorXd::Zero(kParameters);
  for (int it = 0; it < o.iterations; ++it) {
    Eigen::MatrixXd jtj = Eigen::MatrixXd::Zero(kParameters, kParameters);
    Eigen::VectorXd jtr = Eigen::VectorXd::Zero(kParameters);
    double sumSq = 0;
    Eigen::Matrix<double, kParameters, 1> row;
    for (std::size_t i = 0; i < n; ++i) {
      const Eigen::Vector3d levelled = level[i] * r.refined(field[i]);
      const double model =
          wrap180(headingOfLevelledDeg(levelled) - baseHeading[i]) + r.headingOffsetDeg_;
      const double residual = wrap180(wantedDeg[i] - model);
      const Eigen::Vector3d g = headingGradient(levelled, level[i]);
      for (int a = 0; a < 3; ++a)
        for (int c = 0; c < 3; ++c) row[3 * a + c] = g[a] * field[i][c];
      row.segment<3>(9) = g;
      row[12] = 1.0;
      jtj.selfadjointView<Eigen::Lower>().rankUpdate(row);
      jtr += row * residual;
      sumSq += residual * residual;
    }
    jtj = jtj.selfadjointView<Eigen::Lower>();
    const double variance = std::max(sumSq / double(n), kMinResidualVarianceDeg2);
    const double w = sampleWeight / variance;
    Eigen::MatrixXd lhs = w * jtj;
    lhs.diagonal() += priorPrecision;
    const Eigen::VectorXd rhs = w * jtr - priorPrecision.cwiseProduct(p);
    p += lhs.ldlt().solve(rhs);
    r = fromParameters(std::vector<double>(p.data(), p.data() + p.size()));
  }
  return r;
}

Eigen::Vector3d FieldRefinement::refined(const Eigen::Vector3d& field) const {
  return field + linear_ * field + offset_;
}

double FieldRefinement::correctionDeg(const Eigen::Vector3d& field, const Tilt& tilt) const {
  if (empty_) return 0.0;
  return wrap180(magneticHeadingDeg(refined(field), tilt) - magneticHeadingDeg(field, tilt)) +
         headingOffsetDeg_;
}

std::vector<double> FieldRefinement::parameters() const {
  std::vector<double> p;
  for (int a = 0; a < 3; ++a)
    for (int c = 0; c < 3; ++c) p.push_back(linear_(a, c));
  for (int a = 0; a < 3; ++a) p.push_back(offset_[a]);
  p.push_back(headingOffsetDeg_);
  return p;
}

FieldRefinement FieldRefinement::fromParameters(const std::vector<double>& p) {
  if (p.size() != std::size_t(kParameters))
    throw std::invalid_argument(
        "field refinement: needs 13 parameters (linear 9, offset 3, "
        "heading offset 1), got " +
        std::to_string(p.size()));
  for (double v : p)
    if (!std::isfinite(v)) throw std::invalid_argument("field refinement: parameter not finite");
  FieldRefinement r;
  r.empty_ = false;
  for (int a = 0; a < 3; ++a)
    for (int c = 0; c < 3; ++c) r.linear_(a, c) = p[std::size_t(3 * a + c)];
  for (int a = 0; a < 3; ++a) r.offset_[a] = p[std::size_t(9 + a)];
  r.headingOffsetDeg_ = p[12];
  return r;
}

}  // namespace magcal::heading
