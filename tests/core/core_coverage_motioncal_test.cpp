// Coverage figures against what MotionCal's definitions give on data with a known answer.
#include <gtest/gtest.h>

#include <random>

#include "core/calibration/coverage.h"

using magcal::computeCoverage;
using magcal::coverageRegion;

namespace {

std::vector<Eigen::Vector3d> sphere(std::size_t n, double radius, double noise, unsigned seed,
                                    double maxTiltDeg = 180.0) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> gauss;
  std::vector<Eigen::Vector3d> out;
  const double minZ = std::cos(maxTiltDeg * M_PI / 180.0);
  while (out.size() < n) {
    Eigen::Vector3d d(gauss(rng), gauss(rng), gauss(rng));
    d.normalize();
    if (d.z() < minZ) continue;
    out.push_back(d * radius + noise * Eigen::Vector3d(gauss(rng), gauss(rng), gauss(rng)));
  }
  return out;
}

}  // namespace

TEST(CoverageTest, RegionsFollowMotionCalsNumbering) {
  EXPECT_EQ(coverageRegion({0, 0, 1}), 0);
  EXPECT_EQ(coverageRegion({0, 0, -1}), 99);
  EXPECT_EQ(coverageRegion({0, 0, 0}), 0);
  // Longitude is atan2(y, x) + pi: +x is half way round, -x at the wrap (clamped to the last).
  EXPECT_EQ(coverageRegion({1, 0, 0.1}), 16 + 17);
  EXPECT_EQ(coverageRegion({1, 0, -0.1}), 50 + 17);
  EXPECT_EQ(coverageRegion({-1, -1e-9, 0.1}), 16);
  EXPECT_EQ(coverageRegion({1, 0, 1.5}), 1 + 7);    // 56 deg latitude: temperate
  EXPECT_EQ(coverageRegion({1, 0, -1.5}), 84 + 7);  // southern temperate
  EXPECT_EQ(coverageRegion({0.1, 0, 1}), 0);        // 84 deg: polar cap
}

TEST(CoverageTest, RegionsHaveEqualArea) {
  const auto points = sphere(200000, 1.0, 0.0, 7);
  const auto report = computeCoverage(points, 1.0);
  for (int i = 0; i < 100; ++i) {
    SCOPED_TRACE(i);
    EXPECT_NEAR(report.regionCounts[i], 2000, 200);  // 1 % each, +-4.5 binomial sigma
  }
}

TEST(CoverageTest, GapsCountEmptyAndSparseRegions) {
  auto empty = computeCoverage({}, 50.0);
  EXPECT_DOUBLE_EQ(empty.gapsPercent, 100.0);
  EXPECT_DOUBLE_EQ(empty.fraction, 0.0);
  // One sample at every ideal region centre: each region counts 0.2, i.e. 20 %.
  std::vector<Eigen::Vector3d> one, three;
  const auto dense = sphere(50000, 50.0, 0.0, 3);
  std::array<bool, 100> seen{};
  for (const auto& p : dense)
    if (!seen[coverageRegion(p)]) {
      seen[coverageRegion(p)] = true;
      one.push_back(p);
    }
  ASSERT_EQ(one.size(), 100u);
  auto r1 = computeCoverage(one, 50.0);
  EXPECT_NEAR(r1.gapsPercent, 20.0, 1e-9);
  EXPECT_DOUBLE_EQ(r1.fraction, 1.0);
  auto two = one;
  two.insert(two.end(), one.begin(), one.end());
  EXPECT_NEAR(computeCoverage(two, 50.0).gapsPercent, 1.0, 1e-9);
  three = two;
  three.insert(three.end(), one.begin(), one.end());
  EXPECT_NEAR(computeCoverage(three, 50.0).gapsPercent, 0.0, 1e-9);
}

TEST(CoverageTest, VarianceAndFitErrorMeasureRadialNoise) {
  // Per-axis noise sigma on a 50 uT sphere: radial spread sigma, i.e. 1 % at sigma = 0.5.
  const auto points = sphere(20000, 50.0, 0.5, 11);
  const auto report = computeCoverage(points, 50.0);
  EXPECT_NEAR(report.variancePercent, 1.0, 0.05);
  EXPECT_NEAR(report.fitErrorPercent, 1.0, 0.05);
  EXPECT_LT(report.wobblePercent, 0.5);
  EXPECT_LT(report.gapsPercent, 0.1);
  // A wrong radius shows up in the fit error, not in the variance.
  EXPECT_GT(computeCoverage(points, 45.0).fitErrorPercent, 10.0);
}

TEST(CoverageTest, WobbleSeesAnOffCentreSphere) {
  auto points = sphere(20000, 50.0, 0.2, 5);
  for (auto& p : points) p += Eigen::Vector3d(2.5, 0, 0);  // residual hard iron, 5 % of R
  const auto centred = computeCoverage(sphere(20000, 50.0, 0.2, 5), 50.0);
  const auto report = computeCoverage(points, 50.0);
  // Samples re-bin by their direction from the origin, so the figure is smaller than the offset
  // itself (about 1.8 % for a 5 % offset) but far above a centred sphere's.
  EXPECT_GT(report.wobblePercent, 1.2);
  EXPECT_LT(report.wobblePercent, 5.0);
  EXPECT_GT(report.wobblePercent, 5.0 * centred.wobblePercent);
}

TEST(CoverageTest, LimitedTiltLeavesMostOfTheSphereEmpty) {
  const auto cap = computeCoverage(sphere(1000, 50.0, 0.5, 9, 30.0), 50.0);
  EXPECT_LT(cap.fraction, 0.2);
  EXPECT_GT(cap.gapsPercent, 80.0);
  const auto full = computeCoverage(sphere(1000, 50.0, 0.5, 9), 50.0);
  EXPECT_GT(full.fraction, 0.99);
  EXPECT_LT(full.gapsPercent, 5.0);  // MotionCal's "Send Cal" threshold is 15 %
}
