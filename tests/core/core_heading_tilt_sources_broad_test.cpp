// The heading pipeline's tilt on BROAD's real recordings (ten trials, optical reference): the
// angle between the estimated and the reference's down over the movement phase, for the default
// tilt of recordings (combinedTilt), the session 8 default (one fixed angle random walk in the
// velocity-aided stage, no feedback into its frame), the default before session 8 (end-sample gyro
// integration, no velocity-aided stage) and the robust filter's 6D part alone. None of these
// recordings chose a tilt constant, except that the two-sample integration was chosen on 01 and 04
// (both better) before the other eight were looked at, and the angle random walk grid was preferred
// to a wider one after both were seen here (VelocityAidedTiltOptions::angleRandomWalkCandidates).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/heading/robust_attitude_tilt.h"
#include "core_heading_broad_trial.h"

using namespace magcal;
using namespace magcal::heading;

namespace {

CombinedTiltOptions session8() {
  CombinedTiltOptions o;
  o.velocity.angleRandomWalkCandidates.clear();
  o.velocity.feedback = false;
  return o;
}

CombinedTiltOptions beforeSession8() {
  CombinedTiltOptions o;
  o.complementary.twoSampleIntegration = false;
  o.velocity.weight = 0;
  o.velocity.angleRandomWalkCandidates.clear();
  return o;
}

struct Inclination {
  double defaultRms = 0, session8Rms = 0, beforeRms = 0, robustRms = 0;
};

Inclination measure(const char* file) {
  const test::BroadTrial b = test::readBroadTrial(file);
  std::vector<double> t;
  std::vector<Eigen::Vector3d> gyr, acc;
  for (const auto& s : b.samples) t.push_back(s.t), gyr.push_back(s.gyr), acc.push_back(s.acc);
  const TiltTrack now = combinedTilt(t, gyr, acc);
  const TiltTrack fixedWalk = combinedTilt(t, gyr, acc, session8());
  const TiltTrack before = combinedTilt(t, gyr, acc, beforeSession8());
  const TiltTrack robust = robustTilt(t, gyr, acc);
  double sq[4] = {0, 0, 0, 0};
  std::size_t n = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (!b.evaluate[i] || !b.ref[i].coeffs().allFinite() || !now.converged[i]) continue;
    const TiltTrack* tracks[4] = {&now, &fixedWalk, &before, &robust};
    for (int k = 0; k < 4; ++k) {
      const double e = test::inclinationErrorDeg(b, i, tracks[k]->tilt[i]);
      sq[k] += e * e;
    }
    ++n;
  }
  EXPECT_GT(n, 2000u) << file;
  const auto rms = [&](int k) { return std::sqrt(sq[k] / double(n)); };
  return {rms(0), rms(1), rms(2), rms(3)};
}

}  // namespace

// Measured (deg RMS, default / session 8 / before / robust): 01 0.53 / 1.00 / 2.02 / 0.46,
// 02 0.55 / 0.71 / 0.99 / 0.47, 03 0.64 / 0.71 / 1.48 / 0.60, 04 0.86 / 1.69 / 1.41 / 0.56,
// 06 1.33 / 1.75 / 3.15 / 1.27, 10 0.50 / 0.49 / 0.79 / 0.34, 15 1.77 / 1.63 / 6.69 / 1.07,
// 24 1.30 / 1.53 / 2.33 / 1.16, 26 0.94 / 1.13 / 1.74 / 0.92, 28 1.49 / 3.12 / 6.81 / 1.35.
// The robust filter alone is better still on every trial here but much worse under sustained
// acceleration (docs/heading-and-network.md), which BROAD lacks.
TEST(TiltOnBroad, DefaultIsWellBelowTheOlderDefaultsOnRealRecordings) {
  const auto& files = test::kBroadHeadingTrials;
  double sumNow = 0, sumSession8 = 0, sumBefore = 0;
  std::printf(
      "| trial | default | session 8 | before session 8 | robust 6D alone "
      "|\n|---|---|---|---|---|\n");
  for (const char* f : files) {
    const Inclination r = measure(f);
    std::printf("| %.2s | %.3f | %.3f | %.3f | %.3f |\n", f, r.defaultRms, r.session8Rms,
                r.beforeRms, r.robustRms);
    EXPECT_LT(r.defaultRms, 2.2) << f;                   // no trial far off (worst: 15, 1.77)
    EXPECT_LT(r.defaultRms, r.beforeRms + 0.1) << f;     // better than before on every trial
    EXPECT_LT(r.defaultRms, r.session8Rms + 0.25) << f;  // 15 is the one worse, by 0.15
    sumNow += r.defaultRms, sumSession8 += r.session8Rms, sumBefore += r.beforeRms;
  }
  EXPECT_LT(sumNow, 0.8 * sumSession8);  // measured 9.90 against 13.77
  EXPECT_LT(sumNow, 0.5 * sumBefore);    // against 27.41
}
