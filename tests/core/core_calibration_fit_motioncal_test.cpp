// Our fit against MotionCal's 10-element eigen fit (fUpdateCalibration10EIG, re-implemented in
// algebraic_fit.h) on the same simulated sessions, scored with the same metric
// (sim::headingErrorRmsDeg): ours must be no worse, on a full tumble and on a 30 deg cap.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/calibration/algebraic_fit.h"
#include "core/calibration/fit.h"
#include "core/simulation/calibration_scenario.h"

namespace magcal {
namespace {

Calibration toCalibration(const EllipsoidEstimate& e) {
  Calibration c;
  c.hardIron = e.hardIron;
  c.softIron = e.softIron;
  c.fieldStrength = e.fieldStrength;
  return c;
}

TEST(FitMotionCal, TenElementEigenRecoversAnExactEllipsoid) {
  sim::ScenarioOptions so;
  so.noise = 0.0;
  so.seed = 3;
  const auto data = sim::simulate(so);
  const auto e = motionCal10Eig(data.mag);
  ASSERT_TRUE(e.has_value());
  EXPECT_LT((e->hardIron - data.truth.hardIron).norm(), 1e-6);
  EXPECT_NEAR(e->fieldStrength,
              data.truth.fieldStrength * std::cbrt(data.truth.softIron.inverse().determinant()),
              1e-6);
  EXPECT_LT(sim::headingErrorRmsDeg(toCalibration(*e), data.model, so.fieldStrength, so.dipDeg),
            1e-6);
}

struct Pair {
  double ours = 0, eig10 = 0;
};

Pair compare(sim::ScenarioOptions so, int seeds, FitOptions fo = {}) {
  double a = 0, b = 0;
  for (int seed = 1; seed <= seeds; ++seed) {
    so.seed = static_cast<unsigned>(seed);
    const auto data = sim::simulate(so);
    const FitResult r = fitCalibration(data.mag, fo);
    const auto e = motionCal10Eig(data.mag);
    const double ho =
        sim::headingErrorRmsDeg(r.calibration, data.model, so.fieldStrength, so.dipDeg);
    const double he =
        e ? sim::headingErrorRmsDeg(toCalibration(*e), data.model, so.fieldStrength, so.dipDeg)
          : 90.0;
    a += ho * ho;
    b += he * he;
  }
  return {std::sqrt(a / seeds), std::sqrt(b / seeds)};
}

TEST(FitMotionCal, OursNoWorseThanTenElementEigenOnFullTumble) {
  sim::ScenarioOptions so;  // N = 1000, sigma 0.5 uT
  const Pair p = compare(so, 20);
  std::printf("tumble N=1000: ours (auto) %.4f deg, MotionCal 10-eig %.4f deg\n", p.ours, p.eig10);
  EXPECT_LE(p.ours, p.eig10);
}

TEST(FitMotionCal, OursNoWorseThanTenElementEigenOnTilt30Cap) {
  sim::ScenarioOptions so;
  so.scenario = sim::Scenario::Tilt30;
  so.samples = 650;
  const Pair p = compare(so, 20);
  std::printf("tilt30 N=650: ours (auto) %.4f deg, MotionCal 10-eig %.4f deg\n", p.ours, p.eig10);
  EXPECT_LE(p.ours, p.eig10);
}

// Diagnostic, not part of ctest (run with --gtest_also_run_disabled_tests): the issue quotes
// 0.16 deg for MotionCal at tilt <= 30 deg, N = 650; this table shows how the 10-element figure
// depends on the sample count and the error model of the scenario.
TEST(FitMotionCal, DISABLED_TenElementEigenFigureAgainstScenario) {
  for (const std::size_t n : {650u, 1000u, 3000u})
    for (const bool randomise : {true, false}) {
      sim::ScenarioOptions so;
      so.scenario = sim::Scenario::Tilt30;
      so.samples = n;
      so.randomiseModel = randomise;
      const Pair p = compare(so, 20);
      std::printf("tilt30 N=%zu %s model: ours %.4f deg, 10-eig %.4f deg\n", n,
                  randomise ? "random" : "default", p.ours, p.eig10);
    }
  // 0.5 uT read as the RMS length of the noise vector, i.e. 0.5 / sqrt(3) per axis.
  sim::ScenarioOptions so;
  so.scenario = sim::Scenario::Tilt30;
  so.samples = 650;
  so.noise = 0.5 / std::sqrt(3.0);
  const Pair p = compare(so, 20);
  std::printf("tilt30 N=650 sigma 0.289 per axis: ours %.4f deg, 10-eig %.4f deg\n", p.ours,
              p.eig10);
  FitOptions full;
  full.model = FitModel::Full;
  std::printf("  same, ours forced full: %.4f deg\n", compare(so, 20, full).ours);
}

}  // namespace
}  // namespace magcal
