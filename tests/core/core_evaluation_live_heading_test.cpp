// The live heading (dashboard, wizard heading page) goes through the same steps as `magcal
// evaluate`: sample by sample it gives exactly the heading prepareHeadingData computes over the
// recording with the same real-time tilt, and exactly the correction correctedHeadingDeg applies.
// Its filtered tilt is what makes the live heading hold while walking, where the accelerometer's
// own tilt (what the dashboard used to show) is degrees off.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/evaluation/family_bar.h"
#include "core/evaluation/heading_comparison.h"
#include "core/evaluation/live_heading.h"
#include "core/heading/angles.h"
#include "core/simulation/motion_family.h"

using namespace magcal;
using namespace magcal::evaluation;

namespace {

HeadingDataOptions realTimeRobust() {
  HeadingDataOptions o;
  o.tiltSource = TiltSource::kRobust;
  o.robust.offline = false;
  return o;
}

}  // namespace

TEST(LiveHeading, SampleBySampleEqualsTheRecordingPipelineAndItsCorrection) {
  const sim::HeadingScenario s =
      sim::simulateFamilyMember(sim::familyMember("brisk"), 12, 120.0).scenario;
  const HeadingData d = prepareHeadingData(recordingOf(s), s.calibration, realTimeRobust());
  const ComparisonOptions co;
  const HeadingModels models =
      trainHeadingModels(d, neural::splitByTimeBlocks(d.t, d.usable, co.split), co);
  const std::vector<double> corrected = correctedHeadingDeg(d, models, "network");

  // The recording's nominal period, as prepareHeadingData's filter takes it (the coefficients
  // depend on it; a period different in the last bit already changes the heading by 0.05 deg).
  std::vector<heading::ImuSample> imu;
  for (std::size_t i = 0; i < s.t.size(); ++i) imu.push_back({s.t[i], s.gyr[i], s.acc[i], {}});
  LiveHeading live(s.calibration, 0.0, heading::nominalPeriod(imu));
  live.setCorrection(models.network);
  double worstHeading = 0, worstCorrected = 0;
  std::size_t convergedAgree = 0;
  for (std::size_t i = 0; i < s.t.size(); ++i) {
    const auto h = live.update(s.t[i], s.mag[i], s.acc[i], s.gyr[i]);
    ASSERT_TRUE(h) << i;
    EXPECT_TRUE(h->corrected);
    worstHeading = std::max(worstHeading,
                            std::abs(heading::wrap180(h->magneticDeg - d.magneticHeadingDeg[i])));
    worstCorrected =
        std::max(worstCorrected, std::abs(heading::wrap180(h->correctedDeg - corrected[i])));
    convergedAgree += h->converged == d.converged[i];
  }
  EXPECT_LT(worstHeading, 1e-6);
  EXPECT_LT(worstCorrected, 1e-6);
  EXPECT_EQ(convergedAgree, s.t.size());
}

TEST(LiveHeading, FilteredTiltHoldsWhileWalkingWhereTheAccelerometerDoesNot) {
  const sim::HeadingScenario s =
      sim::simulateFamilyMember(sim::familyMember("brisk"), 22, 120.0).scenario;
  LiveHeading live(s.calibration);
  double sqLive = 0, sqRaw = 0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < s.t.size(); ++i) {
    const auto h = live.update(s.t[i], s.mag[i], s.acc[i], s.gyr[i]);
    if (!h || !h->converged) continue;
    // The unit's true linear calibration removes its linear soft iron; what is left is the
    // saturating term (the same for both) and the error due to tilt.
    const double raw = heading::magneticHeadingDeg(s.calibration.apply(s.mag[i]),
                                                   heading::tiltFromAccelerometer(s.acc[i]));
    const double eLive = heading::wrap180(h->magneticDeg - s.trueHeadingDeg[i]);
    const double eRaw = heading::wrap180(raw - s.trueHeadingDeg[i]);
    sqLive += eLive * eLive, sqRaw += eRaw * eRaw, ++n;
  }
  ASSERT_GT(n, s.t.size() / 2);  // the first kPeriodSteps samples and the settling time are out
  const double rmsLive = std::sqrt(sqLive / double(n)), rmsRaw = std::sqrt(sqRaw / double(n));
  std::printf("brisk walk, heading error RMS: live filter tilt %.2f deg, accelerometer tilt %.2f\n",
              rmsLive, rmsRaw);
  EXPECT_LT(rmsLive, 0.5 * rmsRaw);
}

TEST(LiveHeading, BadSamplesGiveNoHeadingAndNoGyroUsesTheAccelerometer) {
  LiveHeading live;
  const Eigen::Vector3d mag(20, 0, 40), acc(0, 0, -9.81);
  EXPECT_FALSE(live.update(0.0, mag, Eigen::Vector3d(NAN, 0, 0), std::nullopt));
  const auto h = live.update(0.01, mag, acc, std::nullopt);
  ASSERT_TRUE(h);
  EXPECT_TRUE(h->converged);
  EXPECT_FALSE(h->corrected);
  EXPECT_NEAR(h->magneticDeg, 0.0, 1e-9);
  EXPECT_FALSE(live.update(0.01, mag, acc, std::nullopt));  // time did not advance
  live.setDeclination(5.0);
  EXPECT_NEAR(live.update(0.02, mag, acc, std::nullopt)->magneticDeg, 5.0, 1e-9);
  // A device clock restarted (2 s back) is a new stream, not a repeated sample.
  EXPECT_TRUE(live.update(-2.0, mag, acc, std::nullopt));
}
