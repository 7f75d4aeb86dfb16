#include "core/calibration/gyro_heading.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "core/common/time_series.h"

namespace magcal {
namespace {

constexpr std::size_t kLags = std::size(kGyroHeadingLagsS);
/// Pair starts per lag at most: every sample up to this, then a stride (cost, not accuracy:
/// the pairs of one lag a fraction of a second apart share their motion).
constexpr std::size_t kMaxPairsPerLag = 4000;
constexpr double kDegPerRad = 180.0 / M_PI;

bool finite(const Eigen::Vector3d& v) { return v.allFinite(); }

// Signed angle (deg) from u to v about the unit axis d, of their parts perpendicular to d.
double angleAboutDeg(const Eigen::Vector3d& u, const Eigen::Vector3d& v, const Eigen::Vector3d& d) {
  const Eigen::Vector3d uh = u - u.dot(d) * d, vh = v - v.dot(d) * d;
  return std::atan2(d.dot(uh.cross(vh)), uh.dot(vh)) * kDegPerRad;
}

// Angle (deg) by which a small turn e (rad) of u, u -> u + e x u, moves u about d:
// d.(uh x (e x u)) / |uh|^2 = e.(u x (d x uh)) / |uh|^2 (the angle from u to v drops by it).
Eigen::RowVector3d angleGradient(const Eigen::Vector3d& u, const Eigen::Vector3d& d) {
  const Eigen::Vector3d uh = u - u.dot(d) * d;
  const double h2 = std::max(uh.squaredNorm(), 1e-300);
  return u.cross(d.cross(uh)).transpose() * (kDegPerRad / h2);
}

}  // namespace

std::optional<GyroHeadingCheck> GyroHeadingCheck::build(
    const std::vector<Eigen::Vector3d>& mag, const std::vector<Eigen::Vector3d>& gyroscope,
    const std::vector<Eigen::Vector3d>& accelerometer, const std::vector<double>& time,
    const std::vector<bool>* excluded, const Calibration* bootstrap) {
  const std::size_t n = mag.size();
  if (n < 2 || gyroscope.size() != n || accelerometer.size() != n || time.size() != n)
    return std::nullopt;
  if (excluded && excluded->size() != n) return std::nullopt;
  auto check = integrate(mag, gyroscope, accelerometer, time, excluded);
  if (!check || !bootstrap) return check;
  // Whether this gyroscope's response error is worth its 9 parameters: decided on held-out
  // blocks, as the ellipsoid's model is (a large scale error needs them; a small one only
  // costs power).
  check->response_ = check->responseImprovesHeldOutBlocks(*bootstrap);
  // The regression is linear in the gyroscope's errors, its turn of the carried field is not:
  // 0.05 rad/s over a 4 s pair is 11 deg. One correction of the gyroscope by the errors the
  // bootstrap calibration sees, then integrated again, leaves the regression a small remainder.
  const GyroErrors e = check->gyroErrors(*bootstrap);
  std::vector<Eigen::Vector3d> corrected(n);
  for (std::size_t k = 0; k < n; ++k)
    corrected[k] = gyroscope[k] - e.bias - e.response * gyroscope[k];
  auto again = integrate(mag, corrected, accelerometer, time, excluded);
  if (!again) return check;
  again->response_ = check->response_;
  return again;
}

std::optional<GyroHeadingCheck> GyroHeadingCheck::integrate(
    const std::vector<Eigen::Vector3d>& mag, const std::vector<Eigen::Vector3d>& gyroscope,
    const std::vector<Eigen::Vector3d>& accelerometer, const std::vector<double>& time,
    const std::vector<bool>* excluded) {
  const std::size_t n = mag.size();
  const double step = medianInterval(time);
  if (!(step > 0)) return std::nullopt;
  const double maxStep = kGyroHeadingMaxStepIntervals * step;

  // Orientation integrated once (body to a frame fixed at the first sample) and the integral
  // of down; a pair's turn and bias regressor are differences of these. A broken step starts a
  // new segment, and pairs stay inside one.
  std::vector<Eigen::Quaterniond> q(n, Eigen::Quaterniond::Identity());
  std::vector<Eigen::Matrix3d> rotationIntegral(n, Eigen::Matrix3d::Zero());
  std::vector<Eigen::Matrix<double, 3, 9>> responseIntegral(n, Eigen::Matrix<double, 3, 9>::Zero());
  std::vector<std::size_t> segment(n, 0);
  for (std::size_t k = 0; k + 1 < n; ++k) {
    const double dt = time[k + 1] - time[k];
    const Eigen::Vector3d& w = gyroscope[k];
    const double a = accelerometer[k].norm();
    const bool ok = dt > 0 && dt <= maxStep && finite(w) && std::isfinite(a) && a > 0;
    segment[k + 1] = segment[k] + (ok ? 0 : 1);
    if (!ok) continue;
    const double angle = w.norm() * dt;
    const Eigen::Quaterniond turn = angle > 0
                                        ? Eigen::Quaterniond(Eigen::AngleAxisd(angle, w / w.norm()))
                                        : Eigen::Quaterniond::Identity();
    q[k + 1] = (q[k] * turn).normalized();
    const Eigen::Matrix3d r = q[k].toRotationMatrix();
    rotationIntegral[k + 1] = rotationIntegral[k] + r * dt;
    Eigen::Matrix<double, 3, 9> perResponse;  // R (omega^T kron I): E omega = that times vec(E)
    for (int c = 0; c < 3; ++c)
      for (int e = 0; e < 3; ++e) perResponse.col(3 * c + e) = r.col(c) * w[e];
    responseIntegral[k + 1] = responseIntegral[k] + perResponse * dt;
  }

  GyroHeadingCheck check;
  check.mag_ = mag;
  const auto usable = [&](std::size_t k) {
    return (!excluded || !(*excluded)[k]) && finite(mag[k]) && finite(accelerometer[k]) &&
           accelerometer[k].norm() > 0;
  };
  const std::size_t stride = std::max<std::size_t>(1, (n + kMaxPairsPerLag - 1) / kMaxPairsPerLag);
  check.pairs_.reserve(kLags * (n / stride + 1));
  for (std::size_t lag = 0; lag < kLags; ++lag) {
    const double span = kGyroHeadingLagsS[lag];
    std::size_t j = 0;
    for (std::size_t i = 0; i < n; i += stride) {
      j = std::max(j, i + 1);
      while (j < n && time[j] - time[i] < span) ++j;
      if (j >= n) break;
      if (segment[j] != segment[i] || time[j] - time[i] > span + maxStep) continue;
      if (!usable(i) || !usable(j)) continue;
      Pair p;
      p.i = i;
      p.j = j;
      p.lag = lag;
      p.block = static_cast<std::size_t>(std::floor((time[i] - time[0]) / kGyroHeadingBlockS));
      p.turn = q[j].conjugate() * q[i];
      p.down = -accelerometer[j].normalized();
      p.rateI = p.turn * gyroscope[i];
      p.rateJ = gyroscope[j];
      const Eigen::Matrix3d toJ = q[j].toRotationMatrix().transpose();
      p.biasMap = toJ * (rotationIntegral[j] - rotationIntegral[i]);
      p.responseMap = toJ * (responseIntegral[j] - responseIntegral[i]);
      check.blocks_ = std::max(check.blocks_, p.block + 1);
      check.pairs_.push_back(p);
    }
  }
  if (check.pairs_.size() < kGyroHeadingMinPairs) return std::nullopt;
  std::vector<bool> filled(check.blocks_, false);
  for (const auto& p : check.pairs_) filled[p.block] = true;
  if (std::size_t(std::count(filled.begin(), filled.end(), true)) < kGyroHeadingMinBlocks)
    return std::nullopt;
  return check;
}

GyroHeadingCheck::Regression GyroHeadingCheck::regress(const Calibration& calibration) const {
  // Residual of every pair, then the least-squares removal of one constant per lag and of the
  // gyroscope's bias (3) and response error (9) through their turn of the carried field.
  Regression r;
  r.y.resize(Eigen::Index(pairs_.size()));
  r.rows.setZero(Eigen::Index(pairs_.size()), kUnknowns);
  for (std::size_t k = 0; k < pairs_.size(); ++k) {
    const Pair& p = pairs_[k];
    const Eigen::Vector3d u = p.turn * calibration.apply(mag_[p.i]);
    const Eigen::Vector3d v = calibration.apply(mag_[p.j]);
    r.y[Eigen::Index(k)] = angleAboutDeg(u, v, p.down);
    const Eigen::RowVector3d g = angleGradient(u, p.down);
    auto a = r.rows.row(Eigen::Index(k));
    a[int(p.lag)] = 1.0;
    a.segment<3>(int(kLags)) = g * p.biasMap;
    a.segment<9>(int(kLags) + 3) = g * p.responseMap;
    // Read tau late, each end's field is turned back by tau omega: v by -tau omega_j (the angle
    // drops by g(v) omega_j tau), u likewise by -tau omega_i (the angle grows by g(u) omega_i tau).
    a[kUnknowns - 1] = g.dot(p.rateI) - angleGradient(v, p.down).dot(p.rateJ);
  }
  // One product for the normal equations (a per-pair rank update is several times slower).
  r.x = solve(r.rows.transpose() * r.rows, r.rows.transpose() * r.y);
  return r;
}

GyroHeadingCheck::Unknowns GyroHeadingCheck::solve(Normal ata, Unknowns aty) const {
  if (!response_)
    for (int c = int(kLags) + 3; c < int(kLags) + 12; ++c) {
      ata.row(c).setZero();
      ata.col(c).setZero();
      ata(c, c) = 1.0;
      aty[c] = 0.0;
    }
  return ata.ldlt().solve(aty);
}

bool GyroHeadingCheck::responseImprovesHeldOutBlocks(const Calibration& calibration) {
  const Regression r = regress(calibration);
  std::vector<Normal> blockAta(blocks_, Normal::Zero());
  std::vector<Unknowns> blockAty(blocks_, Unknowns::Zero());
  std::vector<double> blockYy(blocks_, 0.0);
  Normal ata = Normal::Zero();
  Unknowns aty = Unknowns::Zero();
  for (std::size_t k = 0; k < pairs_.size(); ++k) {
    const Unknowns a = r.rows.row(Eigen::Index(k)).transpose();
    const double y = r.y[Eigen::Index(k)];
    const std::size_t b = pairs_[k].block;
    blockAta[b] += a * a.transpose();
    blockAty[b] += a * y;
    blockYy[b] += y * y;
  }
  for (std::size_t b = 0; b < blocks_; ++b) ata += blockAta[b], aty += blockAty[b];
  double heldOut[2] = {0, 0};  // without, with the response
  for (int with = 0; with < 2; ++with) {
    response_ = with == 1;
    for (std::size_t b = 0; b < blocks_; ++b) {
      if (blockYy[b] == 0) continue;
      const Unknowns x = solve(ata - blockAta[b], aty - blockAty[b]);
      heldOut[with] += blockYy[b] - 2 * x.dot(blockAty[b]) + x.dot(blockAta[b] * x);
    }
  }
  return heldOut[1] < heldOut[0];
}

GyroHeadingCheck::GyroErrors GyroHeadingCheck::gyroErrors(const Calibration& calibration) const {
  // The integrated error e = map * error turns the carried field back, u' = u - e x u, and the
  // angle from u' to v grows by what u turns back: the coefficients are the errors themselves.
  const Regression r = regress(calibration);
  GyroErrors e;
  e.bias = r.x.segment<3>(int(kLags));
  for (int c = 0; c < 3; ++c)
    for (int k = 0; k < 3; ++k) e.response(c, k) = r.x[int(kLags) + 3 + 3 * c + k];
  return e;
}

GyroHeadingScore GyroHeadingCheck::score(const Calibration& calibration) const {
  const Regression r = regress(calibration);
  GyroHeadingScore s;
  std::vector<double> sum(blocks_, 0.0);
  std::vector<std::size_t> count(blocks_, 0);
  double total = 0;
  for (std::size_t k = 0; k < pairs_.size(); ++k) {
    const double e = r.y[Eigen::Index(k)] - r.rows.row(Eigen::Index(k)).dot(r.x);
    sum[pairs_[k].block] += e * e;
    ++count[pairs_[k].block];
    total += e * e;
  }
  s.rmsDeg = std::sqrt(total / double(pairs_.size()));
  s.blockMeanSq.resize(blocks_);
  for (std::size_t b = 0; b < blocks_; ++b)
    s.blockMeanSq[b] =
        count[b] ? sum[b] / double(count[b]) : std::numeric_limits<double>::quiet_NaN();
  return s;
}

double gyroHeadingT(const GyroHeadingScore& a, const GyroHeadingScore& b) {
  std::vector<double> d;
  for (std::size_t k = 0; k < std::min(a.blockMeanSq.size(), b.blockMeanSq.size()); ++k)
    if (std::isfinite(a.blockMeanSq[k]) && std::isfinite(b.blockMeanSq[k]))
      d.push_back(b.blockMeanSq[k] - a.blockMeanSq[k]);
  if (d.size() < kGyroHeadingMinBlocks) return 0.0;
  double mean = 0;
  for (double x : d) mean += x;
  mean /= double(d.size());
  double var = 0;
  for (double x : d) var += (x - mean) * (x - mean);
  var /= double(d.size() - 1);
  double level = 0;
  for (double x : a.blockMeanSq)
    if (std::isfinite(x)) level += x;
  // Rounding, not data, below this: equal calibrations (or a scaled copy) give t = 0.
  const double se = std::max(std::sqrt(var / double(d.size())), 1e-9 * level);
  if (!(se > 0))
    return mean > 0   ? std::numeric_limits<double>::infinity()
           : mean < 0 ? -std::numeric_limits<double>::infinity()
                      : 0.0;
  return mean / se;
}

}  // namespace magcal
