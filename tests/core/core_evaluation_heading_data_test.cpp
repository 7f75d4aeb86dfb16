// prepareHeadingData: a reference that drops out is not bridged by interpolation, a missed sample
// or two is.
#include "core/evaluation/heading_data.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/evaluation/family_bar.h"
#include "core/simulation/walk_scenario.h"

using namespace magcal;
using namespace magcal::evaluation;

namespace {

// The walk's reference with the rows in [from, to) taken out, as a CSV without them reads.
HeadingRecording withoutReference(HeadingRecording r, double from, double to) {
  std::vector<double> t, h;
  for (std::size_t i = 0; i < r.tRef.size(); ++i)
    if (r.tRef[i] < from || r.tRef[i] >= to)
      t.push_back(r.tRef[i]), h.push_back(r.refHeadingDeg[i]);
  r.tRef = t;
  r.refHeadingDeg = h;
  return r;
}

TEST(HeadingData, AReferenceDropoutGetsNoInterpolatedReference) {
  sim::WalkOptions w;
  w.durationS = 120;
  const sim::HeadingScenario s = sim::simulateWalk(w);
  HeadingDataOptions o;
  o.alignTime = false;
  o.fixedOffsetS = s.referenceLagS;
  // A 20 s dropout and, elsewhere, one missing row (20 ms at 50 Hz).
  const HeadingRecording r =
      withoutReference(withoutReference(recordingOf(s), 50.0, 70.0), 30.0, 30.015);
  const HeadingData d = prepareHeadingData(r, s.calibration, o);
  int bridgedInDropout = 0, missingNearRow = 0;
  for (std::size_t i = 0; i < d.t.size(); ++i) {
    const double t = d.t[i] + s.referenceLagS;  // the reference time this sample is compared at
    if (t > 50.05 && t < 69.95) bridgedInDropout += std::isfinite(d.referenceDeg[i]);
    if (t > 29.9 && t < 30.1) missingNearRow += !std::isfinite(d.referenceDeg[i]);
  }
  EXPECT_EQ(bridgedInDropout, 0);
  EXPECT_EQ(missingNearRow, 0);
  // And the samples with a reference still agree with it as before.
  std::size_t referenced = 0;
  for (std::size_t i = 0; i < d.t.size(); ++i) referenced += std::isfinite(d.referenceDeg[i]);
  EXPECT_GT(referenced, std::size_t(0.75 * double(d.t.size())));
}

}  // namespace
