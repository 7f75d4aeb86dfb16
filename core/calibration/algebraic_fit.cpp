#include "core/calibration/algebraic_fit.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <cmath>

#include "core/calibration/error_model.h"

namespace magcal {
namespace {

// Quadric coefficients (a, b, c, f, g, h, p, q, r, d) of
// a x^2 + b y^2 + c z^2 + 2f yz + 2g xz + 2h xy + 2p x + 2q y + 2r z + d = 0 to an ellipsoid
// in raw units; nullopt when the quadric is not an ellipsoid.
std::optional<EllipsoidEstimate> fromQuadric(const Eigen::Matrix<double, 10, 1>& v,
                                             const Normalisation& n) {
  Eigen::Matrix3d a;
  a << v(0), v(5), v(4), v(5), v(1), v(3), v(4), v(3), v(2);
  if (a.trace() < 0) {
    a = -a;
  }
  const double sign = (v(0) + v(1) + v(2)) < 0 ? -1.0 : 1.0;
  const Eigen::Vector3d lin = sign * v.segment<3>(6);
  const double d = sign * v(9);
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(a);
  if (eig.eigenvalues().minCoeff() <= 0) return std::nullopt;
  const Eigen::Vector3d centre = -a.ldlt().solve(lin);
  const double k = centre.dot(a * centre) - d;
  if (!(k > 0)) return std::nullopt;
  // (p - c)^T (A / k) (p - c) = 1, so W^T W / R^2 = A / k; pick R so that det W = 1.
  const Eigen::Matrix3d shape = symmetricSqrt(a / k);
  const double radius = 1.0 / std::cbrt(shape.determinant());
  EllipsoidEstimate e;
  e.softIron = shape * radius;
  e.fieldStrength = radius * n.scale;
  e.hardIron = n.centre + n.scale * centre;
  if (!e.hardIron.allFinite() || !e.softIron.allFinite() || !std::isfinite(e.fieldStrength))
    return std::nullopt;
  return e;
}

}  // namespace

Normalisation normalisationOf(const std::vector<Eigen::Vector3d>& samples) {
  Normalisation n;
  if (samples.empty()) return n;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const auto& m : samples) sum += m;
  n.centre = sum / static_cast<double>(samples.size());
  double ss = 0;
  for (const auto& m : samples) ss += (m - n.centre).squaredNorm();
  n.scale = std::sqrt(ss / static_cast<double>(samples.size()));
  if (!(n.scale > 0)) n.scale = 1.0;
  return n;
}

Scatter scatterOf(const std::vector<Eigen::Vector3d>& samples, const Normalisation& n,
                  const std::vector<double>* weights) {
  Scatter s = Scatter::Zero();
  const double inv = 1.0 / n.scale;
  Eigen::Matrix<double, 10, 1> v;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const Eigen::Vector3d p = (samples[i] - n.centre) * inv;
    v << p.x() * p.x(), p.y() * p.y(), p.z() * p.z(), 2 * p.y() * p.z(), 2 * p.x() * p.z(),
        2 * p.x() * p.y(), 2 * p.x(), 2 * p.y(), 2 * p.z(), 1.0;
    const double w = weights ? (*weights)[i] : 1.0;
    for (int a = 0; a < 10; ++a) {  // lower triangle; plain loops beat rankUpdate at 10x10
      const double wa = w * v(a);
      for (int b = 0; b <= a; ++b) s(a, b) += wa * v(b);
    }
  }
  return s.selfadjointView<Eigen::Lower>();
}

std::optional<EllipsoidEstimate> sphereFromScatter(const Scatter& s, const Normalisation& n) {
  // x^2 + y^2 + z^2 + 2p x + 2q y + 2r z + d = 0, linear least squares in (p, q, r, d).
  const Eigen::Matrix4d sll = s.block<4, 4>(6, 6);
  const Eigen::Vector4d slt = s.block<4, 1>(6, 0) + s.block<4, 1>(6, 1) + s.block<4, 1>(6, 2);
  const Eigen::Vector4d x = sll.ldlt().solve(-slt);
  Eigen::Matrix<double, 10, 1> v;
  v << 1, 1, 1, 0, 0, 0, x(0), x(1), x(2), x(3);
  return fromQuadric(v, n);
}

std::optional<EllipsoidEstimate> diagonalFromScatter(const Scatter& s, const Normalisation& n) {
  // x^2 + b y^2 + c z^2 + 2p x + 2q y + 2r z + d = 0, linear in (b, c, p, q, r, d).
  const int idx[6] = {1, 2, 6, 7, 8, 9};
  Eigen::Matrix<double, 6, 6> sll;
  Eigen::Matrix<double, 6, 1> slt;
  for (int i = 0; i < 6; ++i) {
    slt(i) = s(idx[i], 0);
    for (int j = 0; j < 6; ++j) sll(i, j) = s(idx[i], idx[j]);
  }
  const Eigen::Matrix<double, 6, 1> x = sll.ldlt().solve(-slt);
  Eigen::Matrix<double, 10, 1> v;
  v << 1, x(0), x(1), 0, 0, 0, x(2), x(3), x(4), x(5);
  return fromQuadric(v, n);
}

std::optional<EllipsoidEstimate> ellipsoidFromScatter(const Scatter& s, const Normalisation& n) {
  using M6 = Eigen::Matrix<double, 6, 6>;
  using M64 = Eigen::Matrix<double, 6, 4>;
  const M6 s11 = s.block<6, 6>(0, 0);
  const M64 s12 = s.block<6, 4>(0, 6);
  const Eigen::Matrix4d s22 = s.block<4, 4>(6, 6);
  const auto s22ldlt = s22.ldlt();
  const M64 s22invS21t = s22ldlt.solve(s12.transpose()).transpose();
  const M6 reduced = s11 - s22invS21t * s12.transpose();
  // Constraint matrix for k = 4: quadratic part of 4J - I^2 on (a, b, c, f, g, h), with the
  // quadric written as 2f yz etc. (the factor 2 is already in the design vector).
  M6 c = M6::Zero();
  c.block<3, 3>(0, 0) << -1, 1, 1, 1, -1, 1, 1, 1, -1;
  c(3, 3) = c(4, 4) = c(5, 5) = -4;
  const M6 cinv = c.inverse();
  Eigen::EigenSolver<M6> eig(cinv * reduced);
  int best = -1;
  double bestValue = 0;
  for (int i = 0; i < 6; ++i) {
    const auto lambda = eig.eigenvalues()(i);
    if (std::abs(lambda.imag()) > 1e-12 * std::abs(lambda.real())) continue;
    if (lambda.real() > 0 && (best < 0 || lambda.real() > bestValue)) {
      best = i;
      bestValue = lambda.real();
    }
  }
  if (best < 0) return std::nullopt;
  const Eigen::Matrix<double, 6, 1> v1 = eig.eigenvectors().col(best).real();
  const Eigen::Vector4d v2 = -s22ldlt.solve(s12.transpose() * v1);
  Eigen::Matrix<double, 10, 1> v;
  v << v1, v2;
  return fromQuadric(v, n);
}

std::optional<EllipsoidEstimate> motionCal10Eig(const std::vector<Eigen::Vector3d>& samples,
                                                double typicalField,
                                                const std::vector<double>* weights) {
  if (samples.size() < 10 || !(typicalField > 0)) return std::nullopt;
  const Eigen::Vector3d offset = samples.front();
  const double scaling = 1.0 / typicalField;
  Scatter s = Scatter::Zero();
  Eigen::Matrix<double, 10, 1> v;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const Eigen::Vector3d p = (samples[i] - offset) * scaling;
    v << p.x() * p.x(), 2 * p.x() * p.y(), 2 * p.x() * p.z(), p.y() * p.y(), 2 * p.y() * p.z(),
        p.z() * p.z(), p.x(), p.y(), p.z(), 1.0;
    s.selfadjointView<Eigen::Lower>().rankUpdate(v, weights ? (*weights)[i] : 1.0);
  }
  s = s.selfadjointView<Eigen::Lower>();
  Eigen::SelfAdjointEigenSolver<Scatter> eig(s);
  Eigen::Matrix<double, 10, 1> q = eig.eigenvectors().col(0);  // smallest eigenvalue first
  Eigen::Matrix3d a;
  a << q(0), q(1), q(2), q(1), q(3), q(4), q(2), q(4), q(5);
  double det = a.determinant();
  if (det < 0) {
    a = -a;
    q.tail<4>() = -q.tail<4>();
    det = -det;
  }
  if (!(det > 0)) return std::nullopt;
  const Eigen::Vector3d centre = -0.5 * a.inverse() * q.segment<3>(6);
  const double b2 = centre.dot(a * centre) - q(9);
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> shapeEig(a);
  if (!(shapeEig.eigenvalues().minCoeff() > 0) || !(b2 > 0)) return std::nullopt;
  const Eigen::Matrix3d an = a / std::cbrt(det);
  EllipsoidEstimate e;
  e.hardIron = centre * typicalField + offset;
  e.fieldStrength = std::sqrt(b2) * typicalField * std::pow(det, -1.0 / 6.0);
  e.softIron = symmetricSqrt(an);
  if (!e.hardIron.allFinite() || !e.softIron.allFinite() || !std::isfinite(e.fieldStrength))
    return std::nullopt;
  return e;
}

}  // namespace magcal
