// Sample thinning for live collection: clustered input must not dominate what is kept.
#include <gtest/gtest.h>

#include <random>

#include "core/calibration/coverage.h"
#include "core/calibration/sample_acceptance.h"

using magcal::SampleAcceptance;

namespace {

Eigen::Vector3d randomDirection(std::mt19937& rng) {
  std::normal_distribution<double> g;
  return Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
}

}  // namespace

TEST(SampleAcceptanceTest, ClusteredSamplesAreThinnedToAnEvenSpread) {
  const Eigen::Vector3d hardIron(30, -12, 45);
  const double radius = 48.0;
  std::mt19937 rng(1);
  std::normal_distribution<double> noise(0.0, 0.3);
  SampleAcceptance acceptance(300, radius);
  // 20000 readings with the sensor lingering near +z for 80 % of them.
  std::size_t offered = 0;
  for (int i = 0; i < 20000; ++i) {
    Eigen::Vector3d d = randomDirection(rng);
    if (i % 5 != 0) d = (Eigen::Vector3d(0, 0, 1) + 0.1 * d).normalized();
    acceptance.offer(hardIron + radius * d + Eigen::Vector3d(noise(rng), noise(rng), noise(rng)));
    ++offered;
  }
  const auto& kept = acceptance.accepted();
  EXPECT_GE(kept.size(), 300u);
  EXPECT_LE(kept.size(), 600u);
  // Centred on the true hard iron the kept samples spread evenly: no region holds more than a
  // few times its share, although 80 % of the input sat in region 0.
  std::vector<Eigen::Vector3d> centred;
  for (const auto& k : kept) centred.push_back(k - hardIron);
  const auto coverage = magcal::computeCoverage(centred, radius);
  const int perRegion = static_cast<int>(kept.size() / 100);
  EXPECT_LE(coverage.regionCounts[0], 3 * perRegion + 3);
  EXPECT_GT(coverage.fraction, 0.95);
  // Every pair is at least the minimum spacing apart.
  const double spacing = acceptance.minimumSpacing();
  for (std::size_t i = 0; i < kept.size(); ++i)
    for (std::size_t j = i + 1; j < kept.size(); ++j)
      ASSERT_GE((kept[i] - kept[j]).norm(), spacing);
}

TEST(SampleAcceptanceTest, EstimatesTheRadiusWhenNoneIsGiven) {
  std::mt19937 rng(2);
  SampleAcceptance acceptance(240);
  const Eigen::Vector3d hardIron(-200, 50, 10);  // raw counts, radius 400 counts
  for (int i = 0; i < 20000; ++i) acceptance.offer(hardIron + 400.0 * randomDirection(rng));
  EXPECT_NEAR(acceptance.radius(), 400.0, 20.0);
  EXPECT_TRUE(acceptance.complete());
  // The radius estimate may grow up to 25 % between two thinning passes.
  const double spacing = acceptance.minimumSpacing() / 1.25;
  const auto& kept = acceptance.accepted();
  for (std::size_t i = 0; i < kept.size(); ++i)
    for (std::size_t j = i + 1; j < kept.size(); ++j)
      ASSERT_GE((kept[i] - kept[j]).norm(), spacing);
}

TEST(SampleAcceptanceTest, RejectsRepeatsAndNonFiniteReadings) {
  SampleAcceptance acceptance(100, 50.0);
  EXPECT_TRUE(acceptance.offer({50, 0, 0}));
  EXPECT_FALSE(acceptance.offer({50, 0, 0}));
  EXPECT_FALSE(acceptance.offer({50.1, 0, 0}));
  EXPECT_FALSE(acceptance.offer({std::nan(""), 0, 0}));
  EXPECT_FALSE(acceptance.offer({INFINITY, 0, 0}));
  EXPECT_TRUE(acceptance.offer({0, 50, 0}));
  EXPECT_EQ(acceptance.accepted().size(), 2u);
  acceptance.reset();
  EXPECT_TRUE(acceptance.accepted().empty());
}
