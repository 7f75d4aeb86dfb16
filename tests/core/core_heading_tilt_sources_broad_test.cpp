// The heading pipeline's tilt on BROAD's real recordings (ten trials, optical reference): the
// angle between the estimated and the reference's down over the movement phase, for the default
// tilt of recordings (combinedTilt), the default before session 8 (end-sample gyro integration,
// no velocity-aided stage) and the robust filter's 6D part alone. None of these recordings chose
// a tilt constant, except that the two-sample integration was chosen on 01 and 04 (both better)
// before the other eight were looked at.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/heading/robust_attitude_tilt.h"
#include "core_heading_broad_trial.h"

using namespace magcal;
using namespace magcal::heading;

namespace {

Eigen::Vector3d downOf(const Tilt& x) {
  return {-std::sin(x.pitchRad), std::sin(x.rollRad) * std::cos(x.pitchRad),
          std::cos(x.rollRad) * std::cos(x.pitchRad)};
}

CombinedTiltOptions beforeSession8() {
  CombinedTiltOptions o;
  o.complementary.twoSampleIntegration = false;
  o.velocity.weight = 0;
  return o;
}

struct Inclination {
  double defaultRms = 0, beforeRms = 0, robustRms = 0;
};

Inclination measure(const char* file) {
  const test::BroadTrial b = test::readBroadTrial(file);
  std::vector<double> t;
  std::vector<Eigen::Vector3d> gyr, acc;
  for (const auto& s : b.samples) t.push_back(s.t), gyr.push_back(s.gyr), acc.push_back(s.acc);
  const TiltTrack now = combinedTilt(t, gyr, acc);
  const TiltTrack before = combinedTilt(t, gyr, acc, beforeSession8());
  const TiltTrack robust = robustTilt(t, gyr, acc);
  double sq[3] = {0, 0, 0};
  std::size_t n = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (!b.evaluate[i] || !b.ref[i].coeffs().allFinite() || !now.converged[i]) continue;
    // Reference down in the sensor's z-up frame, then in FRD.
    const Eigen::Vector3d d = (b.ref[i].normalized().conjugate() * Eigen::Vector3d(0, 0, -1))
                                  .cwiseProduct(Eigen::Vector3d(1, -1, -1));
    const TiltTrack* tracks[3] = {&now, &before, &robust};
    for (int k = 0; k < 3; ++k) {
      const double e =
          std::acos(std::clamp(d.dot(downOf(tracks[k]->tilt[i])), -1.0, 1.0)) * kDegPerRad;
      sq[k] += e * e;
    }
    ++n;
  }
  EXPECT_GT(n, 2000u) << file;
  return {std::sqrt(sq[0] / double(n)), std::sqrt(sq[1] / double(n)), std::sqrt(sq[2] / double(n))};
}

}  // namespace

// Measured (deg RMS, default / before / robust): 01 1.00 / 2.02 / 0.46, 02 0.71 / 0.99 / 0.47,
// 03 0.71 / 1.48 / 0.60, 04 1.69 / 1.41 / 0.56, 06 1.75 / 3.15 / 1.27, 10 0.49 / 0.79 / 0.34,
// 15 1.63 / 6.69 / 1.07, 24 1.53 / 2.33 / 1.16, 26 1.13 / 1.74 / 0.92, 28 3.12 / 6.81 / 1.35.
// The default halves the old mean; the robust filter alone is better still on every trial here
// but much worse under sustained acceleration (docs/heading-and-network.md), which BROAD lacks.
TEST(TiltOnBroad, DefaultHalvesTheOldInclinationErrorOnRealRecordings) {
  const char* const files[] = {"01_undisturbed_slow_rotation_A_28p57Hz.csv",
                               "02_undisturbed_slow_rotation_B_28p57Hz.csv",
                               "03_undisturbed_slow_rotation_C_28p57Hz.csv",
                               "04_undisturbed_slow_rotation_with_breaks_A_28p57Hz.csv",
                               "06_undisturbed_fast_rotation_A_28p57Hz.csv",
                               "10_undisturbed_slow_translation_A_28p57Hz.csv",
                               "15_undisturbed_fast_translation_A_28p57Hz.csv",
                               "24_disturbed_tapping_A_28p57Hz.csv",
                               "26_disturbed_phone_vibration_A_28p57Hz.csv",
                               "28_disturbed_stationary_magnet_A_28p57Hz.csv"};
  double sumNow = 0, sumBefore = 0;
  std::printf("| trial | default | before session 8 | robust 6D alone |\n|---|---|---|---|\n");
  for (const char* f : files) {
    const Inclination r = measure(f);
    std::printf("| %.2s | %.3f | %.3f | %.3f |\n", f, r.defaultRms, r.beforeRms, r.robustRms);
    EXPECT_LT(r.defaultRms, 3.5) << f;                 // no trial far off (worst: 28, 3.12)
    EXPECT_LT(r.defaultRms, r.beforeRms + 0.35) << f;  // 04 is the one worse, by 0.29
    sumNow += r.defaultRms, sumBefore += r.beforeRms;
  }
  EXPECT_LT(sumNow, 0.6 * sumBefore);  // measured 13.77 against 27.41
}
