#include "core/calibration/coverage.h"

#include <cmath>

namespace magcal {
namespace {

constexpr double kPi = 3.14159265358979323846;
// Band edges of MotionCal's equal-area partition (quality.c): caps above 78.52 deg latitude,
// temperate bands to 42.84 deg, tropical bands to the equator.
constexpr double kCapLatitude = 1.37046;
constexpr double kTemperateLatitude = 0.74776;
// Latitudes MotionCal takes as the "ideal" centre of a temperate and a tropical region.
constexpr double kTemperateCentre = 1.05911;
constexpr double kTropicalCentre = 0.37388;

int bandIndex(double longitude, int regions) {
  const int i = static_cast<int>(std::floor(longitude * regions / (2.0 * kPi)));
  return i < 0 ? 0 : (i >= regions ? regions - 1 : i);
}

// Unit direction MotionCal compares each region's sample centroid against. MotionCal indexes the
// southern temperate band with (i - 1) instead of (i - 84), which turns those ideal centres by
// 8 of 15 regions; here every band uses its own index.
Eigen::Vector3d idealCentre(int region) {
  if (region == 0) return Eigen::Vector3d(0, 0, 1);
  if (region == 99) return Eigen::Vector3d(0, 0, -1);
  int first = 0, count = 0;
  double lat = 0;
  if (region <= 15) {
    first = 1, count = 15, lat = kTemperateCentre;
  } else if (region <= 49) {
    first = 16, count = 34, lat = kTropicalCentre;
  } else if (region <= 83) {
    first = 50, count = 34, lat = -kTropicalCentre;
  } else {
    first = 84, count = 15, lat = -kTemperateCentre;
  }
  const double lon = (region - first + 0.5) * 2.0 * kPi / count;
  // MotionCal's longitude is atan2(y, x) + pi, hence the minus signs.
  return Eigen::Vector3d(-std::cos(lon) * std::cos(lat), -std::sin(lon) * std::cos(lat),
                         std::sin(lat));
}

}  // namespace

int coverageRegion(const Eigen::Vector3d& d) {
  const double longitude = std::atan2(d.y(), d.x()) + kPi;
  const double latitude = kPi / 2.0 - std::atan2(std::hypot(d.x(), d.y()), d.z());
  if (latitude > kCapLatitude) return 0;
  if (latitude < -kCapLatitude) return 99;
  if (latitude > kTemperateLatitude) return 1 + bandIndex(longitude, 15);
  if (latitude < -kTemperateLatitude) return 84 + bandIndex(longitude, 15);
  return (latitude >= 0.0 ? 16 : 50) + bandIndex(longitude, 34);
}

CoverageReport computeCoverage(const std::vector<Eigen::Vector3d>& calibrated,
                               double fieldStrength) {
  CoverageReport report{};
  report.regionCounts.fill(0);
  std::array<Eigen::Vector3d, 100> sums;
  sums.fill(Eigen::Vector3d::Zero());
  double magnitudeSum = 0, squaredResidualSum = 0;
  const double r2 = fieldStrength * fieldStrength;
  for (const auto& m : calibrated) {
    const int region = coverageRegion(m);
    ++report.regionCounts[region];
    sums[region] += m;
    magnitudeSum += m.norm();
    const double algebraic = m.squaredNorm() - r2;  // MotionCal's algebraic sphere residual
    squaredResidualSum += algebraic * algebraic;
  }
  int hit = 0;
  double gaps = 0;
  for (int count : report.regionCounts) {
    hit += count > 0;
    gaps += count == 0 ? 1.0 : count == 1 ? 0.2 : count == 2 ? 0.01 : 0.0;
  }
  report.fraction = hit / 100.0;
  report.gapsPercent = gaps;  // 100 regions: the sum is already a percentage
  const double n = static_cast<double>(calibrated.size());
  if (calibrated.empty() || magnitudeSum <= 0.0 || fieldStrength <= 0.0) {
    report.variancePercent = report.wobblePercent = report.fitErrorPercent = 100.0;
    return report;
  }
  const double mean = magnitudeSum / n;
  double variance = 0;
  for (const auto& m : calibrated) variance += (m.norm() - mean) * (m.norm() - mean);
  report.variancePercent = std::sqrt(variance / n) / mean * 100.0;
  // Wobble: mean offset of each filled region's centroid from its ideal centre on the sphere of
  // the mean radius; a lopsided cloud (bad hard iron, one-sided coverage) shows up here.
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();
  for (int i = 0; i < 100; ++i)
    if (report.regionCounts[i] > 0)
      offset += sums[i] / report.regionCounts[i] - idealCentre(i) * mean;
  report.wobblePercent = (offset / hit).norm() / mean * 100.0;
  // Fit error as MotionCal's solvers report it: RMS algebraic residual |m|^2 - R^2 over 2 R^2.
  report.fitErrorPercent = 50.0 * std::sqrt(squaredResidualSum / n) / r2;
  return report;
}

}  // namespace magcal
