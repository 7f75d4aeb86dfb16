// Time alignment: offset from cross-correlated rates with sub-sample refinement, confidence, and
// wrap-safe resampling of the reference heading.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/heading/angles.h"
#include "core/heading/time_alignment.h"

using namespace magcal::heading;

namespace {

// Heading-rate pulses (turns) at irregular times, as a walker makes them.
double turnRate(double t) {
  static const double starts[] = {2.0, 6.5, 9.8, 15.1, 19.0, 24.4, 27.9, 33.0, 37.2};
  double r = 0;
  for (double s : starts)
    if (t >= s && t < s + 1.5) r += 60.0 * (1 - std::cos(2 * kPi * (t - s) / 1.5));
  return r;
}

}  // namespace

TEST(TimeAlignment, RecoversAFractionalOffsetWellInsideOneSample) {
  const double dt = 0.02, lag = 0.237;
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, 3.0);
  std::vector<double> t, a, r;
  for (int i = 0; i < 2000; ++i) {
    t.push_back(i * dt);
    a.push_back(turnRate(i * dt) + noise(rng));
    r.push_back(turnRate(i * dt - lag) + noise(rng));  // the reference reports it later
  }
  const AlignmentResult res = estimateOffset(t, a, t, r);
  ASSERT_TRUE(res.valid);
  EXPECT_NEAR(res.offsetS, lag, 0.2 * dt);
  EXPECT_GT(res.correlation, 0.9);
  EXPECT_GT(res.confidence, 0.5);
  // The other direction: a reference that leads.
  const AlignmentResult back = estimateOffset(t, r, t, a);
  EXPECT_NEAR(back.offsetS, -lag, 0.2 * dt);
}

TEST(TimeAlignment, NoMotionOrNoOverlapIsNotValid) {
  std::vector<double> t, flat, r, tFar;
  for (int i = 0; i < 500; ++i) {
    t.push_back(i * 0.02);
    flat.push_back(0.0);
    r.push_back(turnRate(i * 0.02));
    tFar.push_back(1000 + i * 0.02);
  }
  EXPECT_FALSE(estimateOffset(t, flat, t, r).valid);
  EXPECT_FALSE(estimateOffset(t, r, tFar, r).valid);
}

TEST(TimeAlignment, HeadingResamplingTakesTheShortArcAcrossNorth) {
  const std::vector<double> tr{0.0, 1.0, 2.0}, h{358.0, 2.0, 6.0};
  const auto out = resampleHeadingDeg(tr, h, {0.25, 0.5, 1.5, 3.0}, 0.0);
  EXPECT_NEAR(out[0], 359.0, 1e-9);
  EXPECT_NEAR(out[1], 0.0, 1e-9);
  EXPECT_NEAR(out[2], 4.0, 1e-9);
  EXPECT_TRUE(std::isnan(out[3]));  // outside the reference
  // With an offset the reference is read later: ref(t + offset).
  const auto shifted = resampleHeadingDeg(tr, h, {0.0}, 0.5);
  EXPECT_NEAR(shifted[0], 0.0, 1e-9);
  const auto rate = headingRateDegS(tr, h);
  EXPECT_NEAR(rate[1], 4.0, 1e-9);
}

// Issue 9, item 5: lags that are not multiples of the sample period, with the reference on its own
// clock and rate, are recovered to 2 ms (a tenth of a 50 Hz sample).
TEST(TimeAlignment, RecoversLagsBetweenSamplesWithinTwoMilliseconds) {
  const double dt = 0.02;
  const double lags[] = {0.0371, 0.1234, 0.1409, 0.2571, -0.0893};
  unsigned seed = 11;
  for (const double lag : lags) {
    for (const double refPeriod : {0.02, 0.01, 1.0 / 30.0}) {
      std::mt19937 rng(seed++);
      std::normal_distribution<double> noise(0.0, 3.0);
      std::vector<double> ta, a, tr, r;
      for (int i = 0; i < 2000; ++i) {
        ta.push_back(i * dt);
        a.push_back(turnRate(i * dt) + noise(rng));
      }
      // The reference clock starts 3.7 ms off the AHRS grid.
      for (double t = 0.0037; t < 40.0; t += refPeriod) {
        tr.push_back(t);
        r.push_back(turnRate(t - lag) + noise(rng));
      }
      const AlignmentResult res = estimateOffset(ta, a, tr, r);
      ASSERT_TRUE(res.valid);
      EXPECT_NEAR(res.offsetS, lag, 0.002) << "lag " << lag << " reference period " << refPeriod;
    }
  }
}
