// Field uniformity (core/calibration/field_uniformity.h): the dip against the accelerometer is
// constant for any sensor-fixed error, so clean simulated data on held-out seeds are never
// refused by it, while a disturbance fixed in the world, which the unit passes while it turns,
// is refused with the reason and where in the recording the dip departs.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <string>

#include "core/calibration/field_uniformity.h"
#include "core/calibration/fit.h"
#include "core/simulation/calibration_scenario.h"

namespace magcal {
namespace {

bool refusedForUniformity(const FitResult& r) {
  for (const auto& reason : r.verdict.reasons)
    if (reason.find("field not uniform") != std::string::npos) return true;
  return false;
}

FitOptions withImu(const sim::SimulatedData& d) {
  FitOptions o;
  o.accelerometer = d.accelerometer;
  for (std::size_t i = 0; i < d.mag.size(); ++i) o.time.push_back(0.05 * static_cast<double>(i));
  return o;
}

// Seeds 101-120 played no part in choosing kDipSpreadFailDeg (BROAD did).
TEST(FieldUniformity, CleanSimulatedFamiliesAreNeverRefused) {
  for (auto scenario : {sim::Scenario::Tumble, sim::Scenario::Tilt30}) {
    double worst = 0;
    for (unsigned seed = 101; seed <= 120; ++seed) {
      sim::ScenarioOptions so;
      so.scenario = scenario;
      so.seed = seed;
      so.accelNoise = 0.2;  // ten times a MEMS part at rest
      const auto d = sim::simulate(so);
      const FitOptions o = withImu(d);
      const FitResult r = fitCalibration(d.mag, o);
      const DipConstancy c = dipConstancyWithoutMotion(r.calibration, d.mag, o, nullptr);
      worst = std::max(worst, c.spreadDeg);
      EXPECT_TRUE(c.judged);
      EXPECT_FALSE(refusedForUniformity(r)) << r.report();
    }
    std::printf("%s: largest dip spread over seeds 101-120 %.2f deg (limit %.1f)\n",
                sim::toString(scenario).c_str(), worst, kDipSpreadFailDeg);
    EXPECT_LT(worst, kDipSpreadFailDeg / 4);
  }
}

// Gross outliers (5 %, 30 uT) are rejected before the dip is judged: still PASS.
TEST(FieldUniformity, FivePercentOutliersWithAccelerometerStillPass) {
  for (unsigned seed = 101; seed <= 110; ++seed) {
    sim::ScenarioOptions so;
    so.seed = seed;
    so.outlierFraction = 0.05;
    const auto d = sim::simulate(so);
    const FitResult r = fitCalibration(d.mag, withImu(d));
    EXPECT_FALSE(refusedForUniformity(r)) << r.report();
    EXPECT_TRUE(r.verdict.pass) << r.report();
  }
}

// A large sensor-fixed hard iron moves the sphere, not the dip: not refused.
TEST(FieldUniformity, SensorFixedHardIronIsNotRefused) {
  sim::ScenarioOptions so;
  so.seed = 103;
  auto d = sim::simulate(so);
  for (auto& m : d.mag) m += Eigen::Vector3d(40, -25, 60);
  const FitResult r = fitCalibration(d.mag, withImu(d));
  EXPECT_FALSE(refusedForUniformity(r)) << r.report();
  EXPECT_TRUE(r.verdict.pass) << r.report();
}

// A field fixed in the world that the unit moves through (a magnet near the rig: it rises and
// falls as the unit passes) changes the dip with position, which a sensor-fixed error cannot.
// Measured limit of the criterion: a 30 uT pass raises the dip spread 4-6x, to about 4 deg, far
// below kDipSpreadFailDeg (set by BROAD 06's fast-rotation lag): only gross non-uniformity such
// as BROAD 28 (18 deg, core_calibration_broad_trials_test) is refused by it; these seeds fail
// on other criteria (rejected share 20-26 %, residual).
TEST(FieldUniformity, WorldFixedDisturbanceRaisesTheDipSpread) {
  constexpr double kPeakUt = 30.0;
  for (unsigned seed = 101; seed <= 110; ++seed) {
    sim::ScenarioOptions so;
    so.seed = seed;
    const auto clean = sim::simulate(so);
    auto d = clean;
    for (std::size_t i = 0; i < d.mag.size(); ++i) {
      // Two passes by the magnet, fixed in NED.
      const double t = static_cast<double>(i) / static_cast<double>(d.mag.size());
      const double pass =
          std::exp(-std::pow((t - 0.3) / 0.08, 2)) + std::exp(-std::pow((t - 0.75) / 0.08, 2));
      const Eigen::Vector3d world(kPeakUt, -0.5 * kPeakUt, 0.8 * kPeakUt);
      d.mag[i] += d.bodyToNed[i].conjugate() * (pass * world);
    }
    const FitOptions o = withImu(d);
    const FitResult r = fitCalibration(d.mag, o);
    const FitResult c = fitCalibration(clean.mag, withImu(clean));
    const double disturbed = dipConstancyWithoutMotion(r.calibration, d.mag, o, nullptr).spreadDeg;
    const double plain =
        dipConstancyWithoutMotion(c.calibration, clean.mag, withImu(clean), nullptr).spreadDeg;
    std::printf("  seed %u: dip spread %.2f deg (clean %.2f), rejected %.1f %%, %s\n", seed,
                disturbed, plain, 100 * r.rejection.fraction, r.verdict.summary.c_str());
    EXPECT_GT(disturbed, 2.0 * plain);
    EXPECT_FALSE(r.verdict.pass) << r.report();
  }
}

}  // namespace
}  // namespace magcal
