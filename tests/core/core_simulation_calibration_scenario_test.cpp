// Calibration scenarios: the readings follow the stated error model, the motions cover what they
// claim (full sphere, a cap, a plane), outliers are where the flags say, and seeds reproduce.
#include <gtest/gtest.h>

#include <cmath>

#include "core/simulation/calibration_scenario.h"

namespace magcal::sim {
namespace {

double maxTiltDeg(const SimulatedData& d) {
  double worst = 0;
  for (const auto& q : d.bodyToNed) {
    const double c = (q * Eigen::Vector3d::UnitZ()).z();
    worst = std::max(worst, std::acos(std::clamp(c, -1.0, 1.0)) * 180 / M_PI);
  }
  return worst;
}

TEST(CalibrationScenario, NoiseFreeReadingsLieOnTheTruthSphere) {
  ScenarioOptions o;
  o.noise = 0.0;
  o.accelNoise = 0.0;
  const auto d = simulate(o);
  ASSERT_EQ(d.mag.size(), 1000u);
  for (const auto& m : d.mag) EXPECT_NEAR(d.truth.apply(m).norm(), 50.0, 1e-9);
  // The accelerometer reads -g along body z when level and is always 9.81 long.
  for (const auto& a : d.accelerometer) EXPECT_NEAR(a.norm(), 9.80665, 1e-9);
}

TEST(CalibrationScenario, AccelerometerNoiseHasTheStatedSizeAndLeavesTheMagnetometerAlone) {
  ScenarioOptions o;  // accelNoise 0.02 m/s^2 per axis by default
  const auto noisy = simulate(o);
  o.accelNoise = 0.0;
  const auto clean = simulate(o);
  double ss = 0;
  for (std::size_t i = 0; i < clean.mag.size(); ++i) {
    EXPECT_EQ(noisy.mag[i], clean.mag[i]);
    ss += (noisy.accelerometer[i] - clean.accelerometer[i]).squaredNorm();
  }
  EXPECT_NEAR(std::sqrt(ss / (3.0 * clean.mag.size())), 0.02, 0.002);
}

TEST(CalibrationScenario, MotionsCoverWhatTheyClaim) {
  ScenarioOptions o;
  EXPECT_GT(maxTiltDeg(simulate(o)), 170.0);
  o.scenario = Scenario::Tilt30;
  const auto cap = simulate(o);
  EXPECT_LE(maxTiltDeg(cap), 30.0 + 1e-9);
  EXPECT_GT(maxTiltDeg(cap), 25.0);
  o.scenario = Scenario::Planar;
  EXPECT_LT(maxTiltDeg(simulate(o)), 1e-6);
}

TEST(CalibrationScenario, NoiseHasTheRequestedSize) {
  ScenarioOptions o;
  o.noise = 0.5;
  o.samples = 4000;
  const auto d = simulate(o);
  ScenarioOptions clean = o;
  clean.noise = 0.0;
  const auto c = simulate(clean);
  // Same seed and model, so the difference is the noise (attitudes are drawn identically
  // only when the random stream matches; compare magnitudes on the truth sphere instead).
  double ss = 0;
  for (const auto& m : d.mag) {
    const double r = d.truth.apply(m).norm() - 50.0;
    ss += r * r;
  }
  const double radial = std::sqrt(ss / d.mag.size());
  EXPECT_NEAR(radial, 0.5, 0.05);  // radial noise of an isotropic 0.5 uT per-axis noise
  EXPECT_EQ(c.mag.size(), d.mag.size());
}

TEST(CalibrationScenario, OutliersAreFlaggedAndSeedsReproduce) {
  ScenarioOptions o;
  o.outlierFraction = 0.05;
  const auto a = simulate(o);
  const auto b = simulate(o);
  std::size_t flagged = 0;
  for (std::size_t i = 0; i < a.mag.size(); ++i) {
    EXPECT_EQ(a.mag[i], b.mag[i]);
    if (a.outlier[i]) {
      ++flagged;
      EXPECT_GT(std::abs(a.truth.apply(a.mag[i]).norm() - 50.0), 0.0);
    }
  }
  EXPECT_NEAR(static_cast<double>(flagged), 50.0, 20.0);
  o.seed = 2;
  EXPECT_NE(simulate(o).mag[0], a.mag[0]);
}

TEST(CalibrationScenario, UnitsScaleReadingsAndTruth) {
  ScenarioOptions o;
  o.noise = 0.0;
  o.unitsPerMicrotesla = 10.0;
  o.unit = "mG";
  const auto d = simulate(o);
  ScenarioOptions ut = o;
  ut.unitsPerMicrotesla = 1.0;
  const auto u = simulate(ut);
  EXPECT_LT((d.mag[3] - 10.0 * u.mag[3]).norm(), 1e-9);
  EXPECT_LT((d.truth.hardIron - 10.0 * u.truth.hardIron).norm(), 1e-9);
  EXPECT_NEAR(d.truth.apply(d.mag[3]).norm(), 50.0, 1e-9);  // truth maps to uT
}

TEST(CalibrationScenario, ScenarioNamesParse) {
  EXPECT_EQ(scenarioFromString("tilt30"), Scenario::Tilt30);
  EXPECT_EQ(toString(Scenario::Planar), "planar");
  EXPECT_THROW(scenarioFromString("spin"), std::invalid_argument);
}

}  // namespace
}  // namespace magcal::sim
