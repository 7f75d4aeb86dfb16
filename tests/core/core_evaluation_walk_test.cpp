// The paper's experiment 2, simulated: on held-out blocks of a walk with a saturating soft-iron
// piece (tilt from the EKF walking preset, the walk's speed being known) the network must reach
// RMS <= 0.25 deg and max <= 0.8 deg (1 s block means) and clearly beat the deviation table; on a
// purely linear disturbance it must not lose to it; the clock offset between the streams must come
// out within one sample. Bad reference columns are input errors.
#include <gtest/gtest.h>

#include <cstdio>

#include "core/common/input_error.h"
#include "core/evaluation/family_bar.h"
#include "core/evaluation/heading_comparison.h"
#include "core/simulation/turntable_scenario.h"
#include "core/simulation/walk_scenario.h"

using namespace magcal;
using namespace magcal::evaluation;

namespace {

struct Outcome {
  HeadingComparison comparison;
  double offsetS;
};

Outcome run(const sim::HeadingScenario& s, const char* name,
            const HeadingDataOptions& options = {}) {
  const HeadingData d = prepareHeadingData(recordingOf(s), s.calibration, options);
  ComparisonOptions o;
  const neural::TimeSplit split = neural::splitByTimeBlocks(d.t, d.usable, o.split);
  const HeadingModels m = trainHeadingModels(d, split, o);
  const HeadingComparison c = compareHeadingMethods(d, m, split.test);
  std::printf("== %s: offset %.4f s (truth %.4f), network %d epochs (%s)\n%s\n", name,
              d.alignment.offsetS, s.referenceLagS, m.report.epochs, m.report.stopReason.c_str(),
              formatComparison(c).c_str());
  return {c, d.alignment.offsetS};
}

}  // namespace

// The paper's protocol with its known 5 km/h: tilt from the EKF walking preset, which removes the
// centripetal acceleration of that speed (`--motion walk`). The default tilt, which assumes no
// speed, is judged on this walk by core_evaluation_family_test (FamilyTable1).
TEST(HeadingEvaluation, WalkWithSaturatingSoftIronNetworkBeatsTheDeviationTable) {
  sim::WalkOptions w;
  w.durationS = 500;
  const sim::HeadingScenario s = sim::simulateWalk(w);
  HeadingDataOptions walking;
  walking.tiltSource = TiltSource::kEkf;  // EkfOptions::walking(), smoothed
  const Outcome r = run(s, "walk (EKF walking preset)", walking);
  EXPECT_NEAR(r.offsetS, w.referenceLagS, 1.0 / w.rateHz);  // within one sample
  const HeadingMetrics& net = r.comparison.of("network");
  const HeadingMetrics& table = r.comparison.of("deviation_table");
  EXPECT_LE(net.blocks.rmsDeg, 0.25);
  EXPECT_LE(net.blocks.maxAbsDeg, 0.8);
  EXPECT_LT(net.blocks.rmsDeg, 0.5 * table.blocks.rmsDeg);
  EXPECT_GT(r.comparison.of("none").blocks.rmsDeg, table.blocks.rmsDeg);
  EXPECT_GT(net.blocks.count, 60u);  // held-out blocks only, and enough of them
}

TEST(HeadingEvaluation, LinearDisturbanceNetworkNoWorseThanTheDeviationTable) {
  sim::WalkOptions w;
  w.durationS = 400;
  w.seed = 5;
  w.disturbance.kind = sim::HeadingDisturbance::Kind::kLinear;
  const Outcome r = run(sim::simulateWalk(w), "walk-linear");
  EXPECT_NEAR(r.offsetS, w.referenceLagS, 1.0 / w.rateHz);
  EXPECT_LE(r.comparison.of("network").blocks.rmsDeg,
            r.comparison.of("deviation_table").blocks.rmsDeg + 0.02);
}

TEST(HeadingEvaluation, TurntableProtocolIsCorrectedOnHeldOutSteps) {
  sim::TurntableOptions t;
  const Outcome r = run(sim::simulateTurntable(t), "turntable");
  EXPECT_NEAR(r.offsetS, t.referenceLagS, 1.0 / t.rateHz);
  EXPECT_LT(r.comparison.of("network").blocks.rmsDeg, r.comparison.of("none").blocks.rmsDeg);
}

TEST(HeadingEvaluation, BadReferenceColumnsAreInputErrorsThatSaySo) {
  sim::WalkOptions w;
  w.durationS = 30;
  const sim::HeadingScenario s = sim::simulateWalk(w);
  auto expectError = [&](HeadingRecording r, const std::string& words) {
    try {
      (void)prepareHeadingData(r, s.calibration);
      ADD_FAILURE() << "no error for " << words;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("ref_heading_deg"), std::string::npos) << e.what();
    }
  };
  HeadingRecording missing = recordingOf(s);
  missing.refHeadingDeg.assign(s.t.size(), std::numeric_limits<double>::quiet_NaN());
  expectError(missing, "has no values");
  HeadingRecording constant = recordingOf(s);
  constant.refHeadingDeg.assign(s.t.size(), 42.0);
  expectError(constant, "is constant");
  HeadingRecording apart = recordingOf(s);
  for (double& t : apart.tRef) t += 1000.0;
  expectError(apart, "never overlaps");
}
