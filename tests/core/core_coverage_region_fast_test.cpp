// coverageRegion() finds MotionCal's region without atan2 (band by z^2 against the squared sines
// of the band edges, sector by a diamond angle); it must give exactly the region of the
// definition (latitude and longitude by atan2, quality.c) for every direction, edges included.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/calibration/coverage.h"

namespace {

constexpr double kPi = 3.14159265358979323846;

int bandIndex(double longitude, int regions) {
  const int i = static_cast<int>(std::floor(longitude * regions / (2.0 * kPi)));
  return i < 0 ? 0 : (i >= regions ? regions - 1 : i);
}

// MotionCal's definition, written out independently of the library.
int definition(const Eigen::Vector3d& d) {
  const double longitude = std::atan2(d.y(), d.x()) + kPi;
  const double latitude = kPi / 2.0 - std::atan2(std::hypot(d.x(), d.y()), d.z());
  if (latitude > 1.37046) return 0;
  if (latitude < -1.37046) return 99;
  if (latitude > 0.74776) return 1 + bandIndex(longitude, 15);
  if (latitude < -0.74776) return 84 + bandIndex(longitude, 15);
  return (latitude >= 0.0 ? 16 : 50) + bandIndex(longitude, 34);
}

Eigen::Vector3d direction(double latitude, double longitude, double radius = 1.0) {
  // longitude = atan2(y, x) + pi
  const double a = longitude - kPi;
  return radius * Eigen::Vector3d(std::cos(latitude) * std::cos(a),
                                  std::cos(latitude) * std::sin(a), std::sin(latitude));
}

}  // namespace

TEST(CoverageRegionFast, MatchesTheDefinitionOnRandomDirections) {
  std::mt19937 rng(42);
  std::normal_distribution<double> gauss;
  std::uniform_real_distribution<double> logScale(-8, 8);
  int mismatches = 0;
  for (int i = 0; i < 1000000; ++i) {
    const Eigen::Vector3d d =
        Eigen::Vector3d(gauss(rng), gauss(rng), gauss(rng)) * std::pow(10.0, logScale(rng));
    if (magcal::coverageRegion(d) != definition(d) && ++mismatches < 5)
      ADD_FAILURE() << d.transpose();
  }
  EXPECT_EQ(mismatches, 0);
}

TEST(CoverageRegionFast, MatchesTheDefinitionAtEveryEdge) {
  // Directions on and next to every band edge and sector edge, at several distances from it
  // (down to rounding), and the axes with both signs of zero.
  const double latitudes[] = {1.37046, 0.74776, 0.0, -0.74776, -1.37046, 0.3, -1.0, 1.5};
  const double offsets[] = {0,     1e-17,  -1e-17, 1e-16,  -1e-16, 3e-16, -3e-16, 1e-15, -1e-15,
                            1e-13, -1e-13, 1e-11,  -1e-11, 1e-9,   -1e-9, 1e-6,   -1e-6};
  int checked = 0;
  for (const int n : {15, 34})
    for (int k = 0; k <= n; ++k)
      for (const double lat : latitudes)
        for (const double dlat : offsets)
          for (const double dlon : offsets)
            for (const double radius : {1.0, 50.0, 1e-3, 3e4}) {
              const Eigen::Vector3d d = direction(lat + dlat, 2 * kPi * k / n + dlon, radius);
              ASSERT_EQ(magcal::coverageRegion(d), definition(d))
                  << "lat " << lat << "+" << dlat << " sector edge " << k << "/" << n << "+" << dlon
                  << " radius " << radius;
              ++checked;
            }
  EXPECT_GT(checked, 100000);
  for (const double a : {0.0, -0.0, 1.0, -1.0})
    for (const double b : {0.0, -0.0, 1.0, -1.0})
      for (const double c : {0.0, -0.0, 1.0, -1.0, 1e-300, -1e-300}) {
        const Eigen::Vector3d d(a, b, c);
        EXPECT_EQ(magcal::coverageRegion(d), definition(d)) << d.transpose();
      }
}
