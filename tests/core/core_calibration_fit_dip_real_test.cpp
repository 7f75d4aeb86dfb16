// The joint dip fit on the x-io Fusion log (a unit moved by hand, never turned over: 13514
// samples at 100 Hz, 80 % coverage gaps, accelerometer recorded): which model the dip-constrained
// cross-validation chooses, and how honest the uncertainty is for consecutive, correlated samples;
// with a simulated counterpart of the selection rule.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <string>

#include "core/calibration/dip_fit.h"
#include "core/calibration/fit.h"
#include "core/io/magnetometer_reader.h"
#include "core/io/table.h"
#include "core/simulation/calibration_scenario.h"

namespace magcal {
namespace {

const std::string kXio = std::string(MAGCAL_TEST_DATA_DIR) + "/xio-fusion/sensor_data.csv";

bool warns(const FitResult& r, const std::string& start) {
  for (const auto& w : r.verdict.warnings)
    if (w.find(start) != std::string::npos) return true;
  return false;
}

// Why sphere+dip is the honest choice: on held-out direction regions the full+dip model is
// clearly worse (it explains a cap of directions by a distorted ellipsoid: axis ratio 1.35,
// non-orthogonality -10 deg, which nothing outside the cap supports), diag+dip is worse too, so
// the simplest model stands. The choice must be made on the dip-constrained fits themselves: the
// magnetometer-only cross-validation does not test the fit that is applied.
TEST(FitDipReal, XioFusionDipCrossValidationChoosesTheSphere) {
  const auto data = io::parseMagnetometer(io::readTextFile(kXio), kXio);
  ASSERT_EQ(data.mag.size(), 13514u);
  ASSERT_EQ(data.acc.size(), data.mag.size());
  FitOptions fo;
  fo.accelerometer = data.acc;
  const FitResult r = fitCalibration(data.mag, fo);
  ASSERT_TRUE(r.accelerometerAlignment.used) << r.report();
  ASSERT_EQ(r.candidates.size(), 3u);
  const auto& sphere = r.candidates[0];
  const auto& diag = r.candidates[1];
  const auto& full = r.candidates[2];
  std::printf("x-io dip CV held-out: sphere %.3f, diag %.3f, full %.3f uT; chosen %s\n",
              sphere.heldOutRms, diag.heldOutRms, full.heldOutRms, toString(r.model).c_str());
  EXPECT_EQ(r.model, FitModel::Sphere) << r.report();
  EXPECT_TRUE(sphere.chosen);
  EXPECT_GT(full.heldOutRms, 1.15 * sphere.heldOutRms);
  EXPECT_GT(diag.heldOutRms, 1.03 * sphere.heldOutRms);
  // The candidate lines quote the dip held-out figures (both residuals) beside the
  // magnetometer-only ones.
  for (const auto& c : r.candidates) {
    EXPECT_NE(c.note.find("held-out vertical"), std::string::npos) << c.note;
    EXPECT_NE(c.note.find("magnetometer-only held-out"), std::string::npos) << c.note;
  }
  EXPECT_NE(full.note.find("worse than sphere"), std::string::npos) << full.note;
  EXPECT_TRUE(warns(r, "coverage")) << r.report();
  // A unit never turned over: even the honest sphere+dip leaves heading unknown to degrees, so
  // the verdict must refuse it and say why.
  EXPECT_FALSE(r.verdict.pass) << r.report();
  bool headingReason = false;
  for (const auto& why : r.verdict.reasons)
    headingReason |= why.find("heading not determined") != std::string::npos;
  EXPECT_TRUE(headingReason) << r.report();
}

// Consecutive 100 Hz samples of a hand-held unit are not independent: the dip fit's residuals
// stay correlated over hundreds of samples. Counting 13514 samples as independent gave W sigmas
// of 0.001 and a predicted heading error of 0.6 deg for the full+dip model; counted honestly the
// distortion it found is not significant and the heading it promises is poor.
TEST(FitDipReal, XioFusionUncertaintyCountsCorrelatedSamplesOnce) {
  const auto data = io::parseMagnetometer(io::readTextFile(kXio), kXio);
  FitOptions fo;
  fo.accelerometer = data.acc;
  fo.model = FitModel::Full;
  const FitResult r = fitCalibration(data.mag, fo);
  ASSERT_TRUE(r.accelerometerAlignment.used) << r.report();
  const auto& a = r.accelerometerAlignment;
  std::printf(
      "x-io full+dip: correlation %.0f / %.0f samples, W11 sigma %.4f, beta %.2f +- %.2f deg, "
      "hard-iron sigma (%.2f %.2f %.2f) uT, predicted heading %.2f deg\n",
      a.verticalCorrelation, a.horizontalCorrelation, r.uncertainty.softIron(0, 0),
      r.physical.betaDeg, r.physical.betaSigmaDeg, r.uncertainty.hardIron.x(),
      r.uncertainty.hardIron.y(), r.uncertainty.hardIron.z(), r.predictedHeadingErrorDeg);
  EXPECT_GT(a.verticalCorrelation, 50.0);
  EXPECT_GT(a.horizontalCorrelation, 50.0);
  EXPECT_GT(r.uncertainty.softIron(0, 0), 0.01);
  // The -10 deg non-orthogonality is within 3 sigma: not evidence of a distorted sensor.
  EXPECT_LT(std::abs(r.physical.betaDeg), 3.0 * r.physical.betaSigmaDeg);
  EXPECT_GT(r.uncertainty.hardIron.minCoeff(), 0.5);
  EXPECT_GT(r.predictedHeadingErrorDeg, 2.0);
  EXPECT_TRUE(warns(r, "consecutive samples are correlated")) << r.report();
}

// The simulated counterpart of the rule (tilt30 with soft iron, seed 1): diag+dip and full+dip
// are equal on held-out regions, yet diag+dip is biased in heading by the cross terms it cannot
// express. So the richest model stays unless a simpler one is more than 1 % better.
TEST(FitDipReal, Tilt30DipCrossValidationKeepsFullWhenSimplerIsNotBetter) {
  sim::ScenarioOptions so;
  so.scenario = sim::Scenario::Tilt30;
  so.samples = 650;
  so.seed = 1;
  const auto data = sim::simulate(so);
  FitOptions fo;
  fo.accelerometer = data.accelerometer;
  const FitResult r = fitCalibration(data.mag, fo);
  ASSERT_TRUE(r.accelerometerAlignment.used) << r.report();
  EXPECT_EQ(r.model, FitModel::Full) << r.report();
  ASSERT_EQ(r.candidates.size(), 3u);
  EXPECT_NEAR(r.candidates[1].heldOutRms, r.candidates[2].heldOutRms,
              0.01 * r.candidates[2].heldOutRms);
  EXPECT_GT(r.candidates[0].heldOutRms, 1.1 * r.candidates[2].heldOutRms);  // sphere: clearly worse
  fo.model = FitModel::Diagonal;
  const FitResult diag = fitCalibration(data.mag, fo);
  const double full = sim::headingErrorRmsDeg(r.calibration, data.model, 50, 60);
  const double d = sim::headingErrorRmsDeg(diag.calibration, data.model, 50, 60);
  std::printf("tilt30 seed 1 heading: full+dip %.3f, diag+dip %.3f deg\n", full, d);
  EXPECT_LT(full, 0.3);
  EXPECT_GT(d, 1.5 * full);
}

// The estimator behind it: an AR(1) series x_k = phi x_(k-1) + e_k has integrated
// autocorrelation time (1 + phi) / (1 - phi); white noise has 1.
TEST(FitDipReal, IntegratedAutocorrelationTimeOfKnownSeries) {
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::vector<double> white(20000), ar(20000);
  double x = 0;
  const double phi = 0.9;
  for (std::size_t i = 0; i < white.size(); ++i) {
    white[i] = noise(rng);
    x = phi * x + noise(rng);
    ar[i] = x;
  }
  EXPECT_NEAR(fit::integratedAutocorrelationTime(white), 1.0, 0.1);
  EXPECT_NEAR(fit::integratedAutocorrelationTime(ar), (1 + phi) / (1 - phi), 0.15 * 19.0);
  EXPECT_DOUBLE_EQ(fit::integratedAutocorrelationTime({1.0, 2.0}), 1.0);  // too short
}

}  // namespace
}  // namespace magcal
