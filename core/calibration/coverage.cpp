#include "core/calibration/coverage.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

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

// The definition: MotionCal's latitude and longitude by atan2. Used near band and sector edges,
// where the fast path below could round the other way.
int regionByAngles(const Eigen::Vector3d& d) {
  const double longitude = std::atan2(d.y(), d.x()) + kPi;
  const double latitude = kPi / 2.0 - std::atan2(std::hypot(d.x(), d.y()), d.z());
  if (latitude > kCapLatitude) return 0;
  if (latitude < -kCapLatitude) return 99;
  if (latitude > kTemperateLatitude) return 1 + bandIndex(longitude, 15);
  if (latitude < -kTemperateLatitude) return 84 + bandIndex(longitude, 15);
  return (latitude >= 0.0 ? 16 : 50) + bandIndex(longitude, 34);
}

// Monotone stand-in for the angle of (x, y) in [0, 2 pi): the "diamond angle" in [0, 4), one
// division instead of an atan2, and the quadrant from tables instead of branches (random
// directions would mispredict them half the time).
double diamondAngle(double x, double y) {
  static constexpr double kBase[4] = {0.0, 4.0, 2.0, 2.0};  // by (x < 0, y < 0)
  static constexpr double kSign[4] = {1.0, -1.0, -1.0, 1.0};
  const double ax = std::abs(x), ay = std::abs(y);
  const int quadrant = (x < 0 ? 2 : 0) + (y < 0 ? 1 : 0);
  return kBase[quadrant] + kSign[quadrant] * (ay / (ax + ay));
}

// Sector edges of a band of n regions as diamond angles, and a lookup on a fine grid of the
// diamond angle (at most one edge per cell) so a direction's sector takes one comparison.
struct Band {
  static constexpr int kCells = 256;
  int n = 0;
  std::array<double, 36> edge{};  // edge[k] = diamond angle of longitude 2 pi k / n, k = 0..n
  std::array<std::uint8_t, kCells> first{};  // sector at the start of each cell
  explicit Band(int regions) : n(regions) {
    for (int k = 0; k <= n; ++k) {
      const double a = 2.0 * kPi * k / n;
      edge[k] = k == n ? 4.0 : diamondAngle(std::cos(a), std::sin(a));
    }
    int k = 0;
    for (int c = 0; c < kCells; ++c) {
      while (k + 1 < n && edge[k + 1] <= 4.0 * c / kCells) ++k;
      first[c] = static_cast<std::uint8_t>(k);
    }
  }
  // Sector of diamond angle p, or -1 when p lies within `margin` of an edge.
  int sector(double p, double margin) const {
    int k = first[std::min(kCells - 1, static_cast<int>(p * (kCells / 4.0)))];
    k += p >= edge[k + 1];  // edge[n] = 4 is never passed
    if (p - edge[k] < margin || edge[k + 1] - p < margin) return -1;
    return k;
  }
};

struct Tables {
  Band temperate{15}, tropical{34};
  // sin^2 of the band edges: latitude > edge exactly when z > 0 and z^2 > sin^2(edge) |d|^2.
  double sin2Cap = std::sin(kCapLatitude) * std::sin(kCapLatitude);
  double sin2Temperate = std::sin(kTemperateLatitude) * std::sin(kTemperateLatitude);
};
// Relative distance to an edge below which the definition decides (far above rounding).
constexpr double kMargin = 1e-12;

}  // namespace

int coverageRegion(const Eigen::Vector3d& d) {
  // Same regions as regionByAngles without its three transcendental calls: band by comparing
  // z^2 with the squared sines of the band edges, sector by the diamond angle against the
  // edges' diamond angles. Directions near an edge (and zero, huge or non-finite ones) are
  // left to the definition, so the result is identical.
  static const Tables t;
  const double x = d.x(), y = d.y(), z = d.z();
  const double z2 = z * z, r2 = x * x + y * y + z2;
  if (!(r2 > 1e-200 && r2 < 1e200)) return regionByAngles(d);
  const double cap = z2 - t.sin2Cap * r2, mid = z2 - t.sin2Temperate * r2;
  if (std::abs(cap) < kMargin * r2 || std::abs(mid) < kMargin * r2 || z2 < kMargin * r2)
    return regionByAngles(d);
  if (cap > 0) return z > 0 ? 0 : 99;
  // Longitude atan2(y, x) + pi is the angle of (-x, -y).
  static constexpr int kFirst[4] = {50, 16, 84, 1};  // by (temperate, north)
  const bool temperateBand = mid > 0;
  const int k = (temperateBand ? t.temperate : t.tropical).sector(diamondAngle(-x, -y), kMargin);
  if (k < 0) return regionByAngles(d);
  return kFirst[(temperateBand ? 2 : 0) + (z > 0 ? 1 : 0)] + k;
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
  for (const auto& m : calibrated) {
    const double deviation = m.norm() - mean;
    variance += deviation * deviation;
  }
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
