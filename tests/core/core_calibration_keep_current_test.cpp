// "Keep the current calibration" as a first-class outcome: on readings of a sensor that is
// already calibrated (or with the calibration it reports), the data cannot show a better one,
// and the verdict says "no recalibration needed" instead of handing back a noisier refit.
#include <gtest/gtest.h>

#include "core/calibration/fit.h"
#include "core/simulation/calibration_scenario.h"

namespace magcal {
namespace {

sim::SimulatedData tumble(unsigned seed) {
  sim::ScenarioOptions so;
  so.seed = seed;
  return sim::simulate(so);
}

bool noRecalibration(const FitResult& r) {
  return r.verdict.summary.find("no recalibration needed") != std::string::npos;
}

TEST(KeepCurrent, AlreadyCalibratedReadingsNeedNoRecalibration) {
  int kept = 0;
  for (unsigned seed = 1; seed <= 10; ++seed) {
    const auto data = tumble(seed);
    std::vector<Eigen::Vector3d> corrected;
    for (const auto& m : data.mag) corrected.push_back(data.truth.apply(m));
    const FitResult r = fitCalibration(corrected);
    kept += r.model == FitModel::Keep;
    if (r.model == FitModel::Keep) {
      EXPECT_TRUE(r.verdict.pass) << r.report();
      EXPECT_TRUE(noRecalibration(r)) << r.report();
      EXPECT_NE(r.report().find("keep the current calibration"), std::string::npos);
      EXPECT_TRUE(r.calibration.softIron.isIdentity(1e-12));
    }
  }
  EXPECT_GE(kept, 8) << "of 10 seeds";
}

TEST(KeepCurrent, TheCalibrationTheDeviceReportsIsKept) {
  const auto data = tumble(3);
  FitOptions o;
  o.current = data.truth;
  const FitResult r = fitCalibration(data.mag, o);
  EXPECT_EQ(r.model, FitModel::Keep) << r.report();
  EXPECT_TRUE(noRecalibration(r)) << r.report();
  EXPECT_TRUE(r.calibration.hardIron.isApprox(data.truth.hardIron));
}

TEST(KeepCurrent, AnUncalibratedSensorIsRecalibrated) {
  const auto data = tumble(3);
  const FitResult r = fitCalibration(data.mag);
  EXPECT_NE(r.model, FitModel::Keep) << r.report();
  ASSERT_FALSE(r.candidates.empty());
  EXPECT_EQ(r.candidates[0].model, FitModel::Keep);
  EXPECT_FALSE(r.candidates[0].chosen);
  EXPECT_GT(r.candidates[1].headingChangeDeg, 1.0);  // a real hard iron moves heading a lot
}

TEST(KeepCurrent, ModelKeepOnlyJudgesTheCurrentCalibration) {
  const auto data = tumble(2);
  FitOptions o;
  o.model = FitModel::Keep;
  const FitResult raw = fitCalibration(data.mag, o);
  EXPECT_EQ(raw.model, FitModel::Keep);
  EXPECT_EQ(raw.candidates.size(), 1u);
  EXPECT_GT(raw.residualRmsPercent, 5.0);  // the uncorrected sensor is off its sphere
  EXPECT_FALSE(raw.verdict.pass);
  EXPECT_EQ(fitModelFromString("keep"), FitModel::Keep);
}

}  // namespace
}  // namespace magcal
