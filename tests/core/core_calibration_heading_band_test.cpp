// The predicted 1-sigma heading error (noise, coverage and model parts, model_choice.h) against
// the actual heading error of the chosen calibration on simulated data with known truth, on
// seeds that played no part in any constant (201-230). The same share as over BROAD (about
// 68 % wanted) is the figure; a band that is too narrow or far too wide fails.
#include <gtest/gtest.h>

#include <cstdio>

#include "core/calibration/fit.h"
#include "core/simulation/calibration_scenario.h"

namespace magcal {
namespace {

TEST(HeadingBand, HoldsTheActualErrorInAboutTwoThirdsOfHeldOutSeeds) {
  int inside = 0, cases = 0;
  for (auto scenario : {sim::Scenario::Tumble, sim::Scenario::Tilt30})
    for (bool accelerometer : {false, true}) {
      int in = 0;
      for (unsigned seed = 201; seed <= 230; ++seed) {
        sim::ScenarioOptions so;
        so.scenario = scenario;
        so.seed = seed;
        const auto d = sim::simulate(so);
        FitOptions o;
        if (accelerometer) o.accelerometer = d.accelerometer;
        const FitResult r = fitCalibration(d.mag, o);
        const double actual =
            sim::headingErrorRmsDeg(r.calibration, d.model, so.fieldStrength, so.dipDeg);
        in += actual <= r.predictedHeadingErrorDeg;
      }
      std::printf("%s %s: band holds the actual heading error on %d of 30 seeds\n",
                  sim::toString(scenario).c_str(),
                  accelerometer ? "with accelerometer" : "mag only", in);
      inside += in;
      cases += 30;
    }
  const double share = static_cast<double>(inside) / cases;
  std::printf("all: %d of %d (%.0f %%)\n", inside, cases, 100 * share);
  EXPECT_GE(share, 0.5);
  EXPECT_LE(share, 0.95);
}

}  // namespace
}  // namespace magcal
