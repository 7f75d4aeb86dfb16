// trainingCoverage: warnings when the training blocks leave headings empty or are too short for
// a correction to carry over, and none for a recording like the motion family's.
#include "core/evaluation/training_coverage.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace magcal::evaluation;

namespace {

// 50 Hz samples whose magnetic heading sweeps [fromDeg, toDeg) back and forth for durationS.
HeadingData sweep(double fromDeg, double toDeg, double durationS) {
  HeadingData d;
  const std::size_t n = std::size_t(durationS * 50.0);
  for (std::size_t i = 0; i < n; ++i) {
    const double phase = std::fmod(double(i) / 500.0, 2.0);  // 10 s per sweep
    const double f = phase < 1.0 ? phase : 2.0 - phase;
    d.t.push_back(double(i) / 50.0);
    d.magneticHeadingDeg.push_back(fromDeg + f * (toDeg - fromDeg - 1e-6));
    d.usable.push_back(true);
  }
  return d;
}

std::vector<std::size_t> all(const HeadingData& d) {
  std::vector<std::size_t> i(d.t.size());
  for (std::size_t k = 0; k < i.size(); ++k) i[k] = k;
  return i;
}

TEST(TrainingCoverage, AFullLongRecordingHasNoWarning) {
  const HeadingData d = sweep(0.0, 360.0, 600.0);
  const TrainingCoverage c = trainingCoverage(d, all(d));
  EXPECT_EQ(c.sectorsCovered, 12);
  EXPECT_NEAR(c.seconds, 600.0, 0.1);
  EXPECT_TRUE(c.warnings.empty()) << c.warnings.front();
}

TEST(TrainingCoverage, HalfTheCircleNamesTheMissingSectors) {
  const HeadingData d = sweep(0.0, 180.0, 600.0);
  const TrainingCoverage c = trainingCoverage(d, all(d));
  EXPECT_EQ(c.sectorsCovered, 6);
  ASSERT_EQ(c.warnings.size(), 1u);
  EXPECT_NE(c.warnings[0].find("6 of 12"), std::string::npos) << c.warnings[0];
  EXPECT_NE(c.warnings[0].find("180-210"), std::string::npos) << c.warnings[0];
  EXPECT_NE(c.warnings[0].find("330-360"), std::string::npos) << c.warnings[0];
  EXPECT_EQ(c.warnings[0].find("150-180"), std::string::npos) << c.warnings[0];
}

TEST(TrainingCoverage, TwoEmptySectorsBetweenCoveredOnesAreNotWarnedAbout) {
  HeadingData d = sweep(0.0, 360.0, 600.0);
  for (std::size_t i = 0; i < d.t.size(); ++i)
    if (d.magneticHeadingDeg[i] >= 90.0 && d.magneticHeadingDeg[i] < 150.0) d.usable[i] = false;
  const TrainingCoverage c = trainingCoverage(d, all(d));
  EXPECT_EQ(c.sectorsCovered, 10);
  EXPECT_TRUE(c.warnings.empty());
  // Across north the run wraps: 300-360 and 0-30 empty are three in a row.
  for (std::size_t i = 0; i < d.t.size(); ++i)
    d.usable[i] = d.magneticHeadingDeg[i] >= 30.0 && d.magneticHeadingDeg[i] < 300.0;
  const TrainingCoverage wrapped = trainingCoverage(d, all(d));
  ASSERT_EQ(wrapped.warnings.size(), 1u);
  EXPECT_NE(wrapped.warnings[0].find("0-30, 300-330, 330-360"), std::string::npos) << wrapped.warnings[0];
}

TEST(TrainingCoverage, AShortRecordingIsSaidToBeShortAndUnusableSamplesDoNotCount) {
  HeadingData d = sweep(0.0, 360.0, 400.0);
  for (std::size_t i = 0; i < d.t.size(); ++i) d.usable[i] = d.t[i] < 100.0;  // 100 s usable
  const TrainingCoverage c = trainingCoverage(d, all(d));
  EXPECT_NEAR(c.seconds, 100.0, 0.1);
  ASSERT_EQ(c.warnings.size(), 1u);
  EXPECT_NE(c.warnings[0].find("100 s"), std::string::npos) << c.warnings[0];
}

}  // namespace
