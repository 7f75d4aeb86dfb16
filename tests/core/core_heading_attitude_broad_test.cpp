// The robust attitude filter on every BROAD trial in tests/data/broad, against the figures of
// VQF (Laidig and Seel 2023, default parameters) measured on these same files
// (tests/data/broad/README.md). One fixed parameter set, VQF's published defaults, for all trials.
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

class RobustAttitudeBroad : public ::testing::TestWithParam<TrialFigures> {};

}  // namespace

TEST_P(RobustAttitudeBroad, HeadingNoWorseThanVqf) {
  const TrialFigures& f = GetParam();
  const test::BroadTrial b = test::readBroadTrial(f.file);
  ASSERT_GT(b.samples.size(), 3000u);
  const test::HeadingError rt =
      test::broadHeadingError(b, test::attitudesOf(estimateAttitude(b.samples)));
  const test::HeadingError off =
      test::broadHeadingError(b, test::attitudesOf(estimateAttitudeOffline(b.samples)));
  std::printf(
      "%.2s real-time %.3f deg (max %.2f, VQF %.2f)  offline %.3f deg (max %.2f, VQF %.2f)\n",
      f.file, rt.rmseDeg, rt.maxDeg, f.vqfRealTime, off.rmseDeg, off.maxDeg, f.vqfOffline);
  EXPECT_LE(rt.rmseDeg, f.vqfRealTime);
  EXPECT_LE(off.rmseDeg, f.vqfOffline);
}

INSTANTIATE_TEST_SUITE_P(AllTrials, RobustAttitudeBroad, ::testing::ValuesIn(kTrials));
