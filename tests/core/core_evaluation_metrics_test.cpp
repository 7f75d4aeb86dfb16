// Baselines and metrics: the deviation table recovers its five coefficients, the Fourier fit its
// harmonics, and the Table 1 / block-mean figures say what they should on known errors.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/evaluation/fourier_correction.h"
#include "core/evaluation/heading_metrics.h"

using namespace magcal::evaluation;

TEST(FourierCorrection, DeviationTableRecoversItsFiveCoefficients) {
  const double a = 1.2, b = -3.0, c = 2.0, d = 0.7, e = -0.4;
  std::vector<double> h, dev;
  for (int i = 0; i < 360; i += 5) {
    const double r = i * M_PI / 180;
    h.push_back(i);
    dev.push_back(a + b * std::sin(r) + c * std::cos(r) + d * std::sin(2 * r) +
                  e * std::cos(2 * r));
  }
  const FourierCorrection f = FourierCorrection::deviationTable(h, dev);
  const std::vector<double> expected{a, b, c, d, e};
  ASSERT_EQ(f.coefficients().size(), 5u);
  for (int k = 0; k < 5; ++k) EXPECT_NEAR(f.coefficients()[k], expected[k], 1e-9);
  EXPECT_NEAR(f.correctionDeg(90.0), a + b - e, 1e-9);
  const FourierCorrection back = FourierCorrection::fromJson(f.toJson());
  EXPECT_NEAR(back.correctionDeg(33.0), f.correctionDeg(33.0), 1e-12);
  nlohmann::json bad = f.toJson();
  bad["order"] = 3;
  EXPECT_THROW((void)FourierCorrection::fromJson(bad), std::invalid_argument);
}

TEST(FourierCorrection, HigherOrderCapturesWhatTheTableCannot) {
  std::vector<double> h, dev;
  for (int i = 0; i < 720; ++i) {
    const double r = i * 0.5 * M_PI / 180;
    h.push_back(i * 0.5);
    dev.push_back(2 * std::sin(r) + 0.8 * std::cos(4 * r));
  }
  const FourierCorrection table = FourierCorrection::deviationTable(h, dev);
  const FourierCorrection f6 = FourierCorrection::fit(h, dev, 6);
  double worstTable = 0, worst6 = 0;
  for (std::size_t i = 0; i < h.size(); ++i) {
    worstTable = std::max(worstTable, std::abs(table.correctionDeg(h[i]) - dev[i]));
    worst6 = std::max(worst6, std::abs(f6.correctionDeg(h[i]) - dev[i]));
  }
  EXPECT_NEAR(worstTable, 0.8, 1e-6);
  EXPECT_LT(worst6, 1e-9);
  EXPECT_THROW((void)FourierCorrection::fit({1.0, 2.0}, {0.0, 0.0}, 2), std::invalid_argument);
}

TEST(HeadingMetrics, BlockMeansAverageNoiseButKeepSystematicError) {
  // 50 Hz, 360 s turning at 1 deg/s; error = 0.5 deg bias at headings 90..180 + white noise.
  std::mt19937 rng(1);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::vector<double> t, ref, corrected;
  std::vector<std::size_t> idx;
  for (int i = 0; i < 50 * 360; ++i) {
    t.push_back(i * 0.02);
    ref.push_back(std::fmod(i * 0.02, 360.0));
    const double bias = (ref.back() >= 90 && ref.back() < 180) ? 0.5 : 0.0;
    corrected.push_back(std::fmod(ref.back() + bias + noise(rng) + 360.0, 360.0));
    idx.push_back(i);
  }
  const HeadingMetrics m = computeHeadingMetrics(t, ref, corrected, idx, 1.0);
  EXPECT_EQ(m.blocks.count, 360u);
  EXPECT_NEAR(m.samples.rmsDeg, std::sqrt(1.0 + 0.25 * 0.25), 0.03);
  EXPECT_NEAR(m.blocks.rmsDeg, std::sqrt(0.25 * 0.25 + 1.0 / 50), 0.03);
  EXPECT_NEAR(m.blocks.maxAbsDeg, 0.5 + 0.45, 0.2);
  ASSERT_EQ(m.table.size(), 13u);
  EXPECT_DOUBLE_EQ(m.table[4][0], 120.0);
  EXPECT_NEAR(m.table[4][1], 120.5, 0.1);  // inside the biased range
  EXPECT_NEAR(m.table[0][1], 0.0, 0.1);
  EXPECT_NEAR(m.table[12][1], 360.0, 0.1);
  EXPECT_NEAR(m.bins[4].meanDeg, 0.5, 0.1);
  const nlohmann::json j = toJson(m);
  for (const char* key : {"rms_deg", "max_abs_deg", "p95_deg", "table", "per_sample", "bins"})
    EXPECT_TRUE(j.contains(key)) << key;
}

TEST(HeadingMetrics, PercentileAndEmptyInput) {
  const ErrorStats s = errorStats(
      {1, -2, 3, -4, 5, -6, 7, -8, 9, -10, 11, -12, 13, -14, 15, -16, 17, -18, 19, -20, 21});
  EXPECT_DOUBLE_EQ(s.maxAbsDeg, 21.0);
  EXPECT_DOUBLE_EQ(s.p95Deg, 20.0);
  EXPECT_TRUE(std::isnan(errorStats({}).rmsDeg));
}
