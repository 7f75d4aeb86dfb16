// Robust by default (core/calibration/robust_screen.h): gross outliers are detected and fitted
// robustly without a flag, the verdict judges the inliers, the rejected fraction is its own
// criterion (warn above 5 %, fail above 20 %) and the report names the rejected time ranges.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/calibration/fit.h"
#include "core/simulation/calibration_scenario.h"

namespace magcal {
namespace {

struct SeedRun {
  double headingRms = 0;  // over seeds
  int passed = 0;
  double rejectedMean = 0;
  int refusedForRejection = 0;
};

SeedRun runSeeds(double outliers, int seeds, std::optional<bool> robust = {}) {
  SeedRun run;
  double hs = 0;
  for (int seed = 1; seed <= seeds; ++seed) {
    sim::ScenarioOptions so;
    so.seed = static_cast<unsigned>(seed);
    so.outlierFraction = outliers;
    const auto data = sim::simulate(so);
    FitOptions fo;
    fo.robust = robust;
    const FitResult r = fitCalibration(data.mag, fo);
    const double h =
        sim::headingErrorRmsDeg(r.calibration, data.model, so.fieldStrength, so.dipDeg);
    hs += h * h;
    run.passed += r.verdict.pass;
    run.rejectedMean += r.rejection.fraction / seeds;
    for (const auto& reason : r.verdict.reasons)
      run.refusedForRejection += reason.find("too many samples rejected") != std::string::npos;
  }
  run.headingRms = std::sqrt(hs / seeds);
  return run;
}

TEST(RobustDefault, FivePercentOutliersWithoutAFlagNearTheCleanFigureAndPass) {
  const SeedRun clean = runSeeds(0.0, 20);
  const SeedRun dirty = runSeeds(0.05, 20);
  const SeedRun plain = runSeeds(0.05, 20, false);
  std::printf(
      "5 %% outliers, no flag: %.4f deg (clean %.4f, --no-robust %.4f), %d/20 pass, "
      "rejected %.1f %%\n",
      dirty.headingRms, clean.headingRms, plain.headingRms, dirty.passed, 100 * dirty.rejectedMean);
  EXPECT_LT(dirty.headingRms, 1.2 * clean.headingRms);
  EXPECT_EQ(dirty.passed, 20);
  EXPECT_NEAR(dirty.rejectedMean, 0.05, 0.015);       // the simulated share, as reported
  EXPECT_GT(plain.headingRms, 2 * dirty.headingRms);  // the outliers do hurt a plain fit
  EXPECT_EQ(clean.passed, 20);
}

TEST(RobustDefault, CleanDataStayPlainAndRejectNothing) {
  for (int seed = 1; seed <= 5; ++seed) {
    sim::ScenarioOptions so;
    so.seed = static_cast<unsigned>(seed);
    const FitResult r = fitCalibration(sim::simulate(so).mag);
    EXPECT_FALSE(r.rejection.robust) << r.report();
    EXPECT_EQ(r.rejection.count, 0u);
  }
}

TEST(RobustDefault, TwentyFivePercentOutliersAreRefusedWithThatReason) {
  const SeedRun r = runSeeds(0.25, 6);
  std::printf("25 %% outliers: %d/6 pass, %d refused for rejection, rejected %.1f %%\n", r.passed,
              r.refusedForRejection, 100 * r.rejectedMean);
  EXPECT_EQ(r.passed, 0);
  EXPECT_EQ(r.refusedForRejection, 6);
}

TEST(RobustDefault, ReportNamesTheRejectedTimeRanges) {
  sim::ScenarioOptions so;
  const auto data = sim::simulate(so);
  std::vector<Eigen::Vector3d> mag = data.mag;
  FitOptions fo;
  for (std::size_t i = 0; i < mag.size(); ++i) fo.time.push_back(0.1 * static_cast<double>(i));
  // A transient: a 40 uT field for 3 s (samples 300..329, 30.0-32.9 s).
  for (std::size_t i = 300; i < 330; ++i) mag[i] += Eigen::Vector3d(25, -20, 25);
  const FitResult r = fitCalibration(mag, fo);
  EXPECT_TRUE(r.rejection.robust);
  ASSERT_FALSE(r.rejection.ranges.empty()) << r.report();
  EXPECT_NEAR(r.rejection.ranges.front().begin, 30.0, 0.15);
  EXPECT_NEAR(r.rejection.ranges.front().end, 32.9, 0.15);
  EXPECT_NE(r.report().find("30.0-32.9 s"), std::string::npos) << r.report();
  EXPECT_TRUE(r.verdict.pass) << r.report();
}

TEST(RobustDefault, NoRobustIsHonoured) {
  sim::ScenarioOptions so;
  so.outlierFraction = 0.05;
  FitOptions fo;
  fo.robust = false;
  const FitResult r = fitCalibration(sim::simulate(so).mag, fo);
  EXPECT_FALSE(r.rejection.robust);
  EXPECT_EQ(r.rejection.count, 0u);
}

}  // namespace
}  // namespace magcal

namespace magcal {
namespace {
// Narrow tilt with an accelerometer (the joint dip fit): the outliers scatter directions and
// hid the narrow tilt, so the dip fit did not run (0.553 deg against 0.187 clean, 7/10 PASS);
// now the inliers decide and the dip fit runs on them. Magnetometer only, narrow tilt with 5 %
// outliers stays at about 0.55 deg (2.2x clean; docs/calibration-method.md).
TEST(RobustDefault, NarrowTiltWithAccelerometerFivePercentOutliersNearTheCleanFigure) {
  double clean = 0, dirty = 0;
  int passed = 0;
  for (double outliers : {0.0, 0.05}) {
    double hs = 0;
    for (unsigned seed = 1; seed <= 10; ++seed) {
      sim::ScenarioOptions so;
      so.scenario = sim::Scenario::Tilt30;
      so.seed = seed;
      so.outlierFraction = outliers;
      const auto d = sim::simulate(so);
      FitOptions fo;
      fo.accelerometer = d.accelerometer;
      const FitResult r = fitCalibration(d.mag, fo);
      const double h = sim::headingErrorRmsDeg(r.calibration, d.model, so.fieldStrength, so.dipDeg);
      hs += h * h;
      if (outliers > 0) {
        passed += r.verdict.pass;
        EXPECT_TRUE(r.accelerometerAlignment.used) << r.report();
      }
    }
    (outliers > 0 ? dirty : clean) = std::sqrt(hs / 10);
  }
  std::printf("tilt30 + accelerometer, 5 %% outliers, no flag: %.4f deg (clean %.4f), %d/10 PASS\n",
              dirty, clean, passed);
  EXPECT_LT(dirty, 1.2 * clean);
  EXPECT_EQ(passed, 10);
}
}  // namespace
}  // namespace magcal
