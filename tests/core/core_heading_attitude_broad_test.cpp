// The robust attitude filter on every BROAD trial in tests/data/broad, against the figures of
// VQF (Laidig and Seel 2023, default parameters) measured on these same files
// (tests/data/broad/README.md). One fixed parameter set, VQF's published defaults, for all trials.
//
// Two checks per trial:
//  - with the end-of-step rate integration VQF uses and no forward-speed estimation, this
//    implementation must reproduce VQF's
//    figures (within the 0.005 deg rounding of the table, plus 0.005 deg): the algorithm is
//    VQF's, so the comparison below is like with like, and the reproduction's maximum error
//    stands in for VQF's maximum, which the table does not give;
//  - with the defaults (two-sample integration), real-time and offline heading RMSE must not
//    exceed VQF's figures, and the real-time maximum must stay within 1.2x the reproduction's.
#include <gtest/gtest.h>

#include <cstdio>

#include "core_heading_broad_trial.h"

using namespace magcal;
using namespace magcal::heading;

namespace {

struct TrialFigures {
  const char* file;
  double vqfRealTime, vqfOffline;  // heading RMSE, deg (tests/data/broad/README.md)
};

const TrialFigures kTrials[] = {
    {"01_undisturbed_slow_rotation_A_28p57Hz.csv", 1.51, 1.15},
    {"02_undisturbed_slow_rotation_B_28p57Hz.csv", 0.99, 0.71},
    {"03_undisturbed_slow_rotation_C_28p57Hz.csv", 1.87, 1.23},
    {"04_undisturbed_slow_rotation_with_breaks_A_28p57Hz.csv", 1.33, 1.10},
    {"06_undisturbed_fast_rotation_A_28p57Hz.csv", 1.96, 1.62},
    {"10_undisturbed_slow_translation_A_28p57Hz.csv", 0.65, 0.60},
    {"15_undisturbed_fast_translation_A_28p57Hz.csv", 1.98, 1.87},
    {"24_disturbed_tapping_A_28p57Hz.csv", 1.45, 1.25},
    {"26_disturbed_phone_vibration_A_28p57Hz.csv", 2.84, 2.06},
};

// The table rounds to 0.01 deg; a faithful reproduction lands within half of that, and another
// 0.005 deg allows for floating-point order and the final rounding of our own figure.
constexpr double kReproductionTolerance = 0.01;
// The bound on the maximum heading error, relative to VQF's.
constexpr double kMaxErrorRatio = 1.2;

class RobustAttitudeBroad : public ::testing::TestWithParam<TrialFigures> {};

std::string trialName(const ::testing::TestParamInfo<TrialFigures>& info) {
  return "Trial" + std::string(info.param.file).substr(0, 2);
}

}  // namespace

TEST_P(RobustAttitudeBroad, HeadingNoWorseThanVqf) {
  const TrialFigures& f = GetParam();
  const test::BroadTrial b = test::readBroadTrial(f.file);
  ASSERT_GT(b.samples.size(), 3000u);

  RobustAttitudeOptions vqfLike;
  vqfLike.twoSampleIntegration = false;
  vqfLike.forwardSpeedEstimation = false;
  const test::HeadingError vqfRt =
      test::broadHeadingError(b, test::attitudesOf(estimateAttitude(b.samples, vqfLike)));
  const test::HeadingError vqfOff =
      test::broadHeadingError(b, test::attitudesOf(estimateAttitudeOffline(b.samples, vqfLike)));
  EXPECT_NEAR(vqfRt.rmseDeg, f.vqfRealTime, kReproductionTolerance);
  EXPECT_NEAR(vqfOff.rmseDeg, f.vqfOffline, kReproductionTolerance);

  const test::HeadingError rt =
      test::broadHeadingError(b, test::attitudesOf(estimateAttitude(b.samples)));
  const test::HeadingError off =
      test::broadHeadingError(b, test::attitudesOf(estimateAttitudeOffline(b.samples)));
  std::printf(
      "| %.2s | %.3f / %.2f | %.3f / %.2f (VQF %.2f) | %.3f / %.2f | %.3f / %.2f (VQF %.2f) |\n",
      f.file, rt.rmseDeg, rt.maxDeg, vqfRt.rmseDeg, vqfRt.maxDeg, f.vqfRealTime, off.rmseDeg,
      off.maxDeg, vqfOff.rmseDeg, vqfOff.maxDeg, f.vqfOffline);
  EXPECT_LE(rt.rmseDeg, f.vqfRealTime);
  EXPECT_LE(rt.maxDeg, kMaxErrorRatio * vqfRt.maxDeg);
  EXPECT_LE(off.rmseDeg, f.vqfOffline);
}

INSTANTIATE_TEST_SUITE_P(AllTrials, RobustAttitudeBroad, ::testing::ValuesIn(kTrials), trialName);
