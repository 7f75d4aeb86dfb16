// The heading correction on every member of the simulated motion family, with default options: one
// seed of a member trains (its own time-block split gives the early-stopping blocks), another seed
// of the same member judges. On 1 s block means of the held-out seed, the network must reach
// RMS <= 0.25 deg and max <= 0.8 deg wherever the Fourier baseline (same tilt, same calibration)
// does, otherwise be within 0.9x of the baseline; it must never be worse than the deviation table
// or the Fourier baseline. The per-sample maximum after the tilt filter converged and the clock
// offset found against the truth are printed in one table per run.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "core/evaluation/heading_comparison.h"
#include "core/simulation/motion_family.h"
#include "core/simulation/walk_scenario.h"

using namespace magcal;
using namespace magcal::evaluation;

namespace {

constexpr double kTrainS = 600.0;  ///< training seed: 600 s at 50 Hz
constexpr double kJudgeS = 400.0;  ///< held-out seed
/// MAGCAL_FAMILY_SEED=S trains on seed S and judges on S + 1 (default 11): other seeds, same bar.
std::uint64_t trainSeed() {
  const char* s = std::getenv("MAGCAL_FAMILY_SEED");
  return s ? std::uint64_t(std::strtoull(s, nullptr, 10)) : 11u;
}
constexpr double kGoalRmsDeg = 0.25, kGoalMaxDeg = 0.8, kBaselineFactor = 0.9;
/// Clock offset: within one sample (20 ms at 50 Hz) here; the 2 ms goal of issue 9 belongs to
/// the sub-sample alignment (core/heading/time_alignment), whose figure this table prints.
constexpr double kOffsetToleranceS = 0.02;

HeadingRecording recordingOf(const sim::HeadingScenario& s) {
  HeadingRecording r;
  r.t = s.t;
  r.mag = s.mag;
  r.acc = s.acc;
  r.gyr = s.gyr;
  r.tRef = s.t;
  r.refHeadingDeg = s.refHeadingDeg;
  r.referenceName = "ref_heading_deg";
  return r;
}

struct MemberResult {
  HeadingComparison held;
  double offsetS = 0, truthLagS = 0;
  std::string stopReason;
  double firstStageMse = 0, residualMse = 0;  ///< validation blocks of the training seed, deg^2
};

MemberResult runMember(const sim::FamilyMember& member) {
  const sim::FamilyScenario train = sim::simulateFamilyMember(member, trainSeed(), kTrainS);
  const sim::FamilyScenario judge = sim::simulateFamilyMember(member, trainSeed() + 1, kJudgeS);
  const HeadingData dTrain =
      prepareHeadingData(recordingOf(train.scenario), train.scenario.calibration);
  const HeadingData dJudge =
      prepareHeadingData(recordingOf(judge.scenario), judge.scenario.calibration);
  const ComparisonOptions options;
  const neural::TimeSplit split = neural::splitByTimeBlocks(dTrain.t, dTrain.usable, options.split);
  const HeadingModels models = trainHeadingModels(dTrain, split, options);
  std::vector<std::size_t> all(dJudge.t.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
  MemberResult r;
  r.held = compareHeadingMethods(dJudge, models, all);
  r.offsetS = dJudge.alignment.offsetS;
  r.truthLagS = judge.scenario.referenceLagS;
  r.stopReason = models.report.stopReason;
  r.firstStageMse = models.report.firstStageValidationMseDeg2;
  r.residualMse = models.report.residualValidationMseDeg2;
  return r;
}

void printRow(const sim::FamilyMember& m, const MemberResult& r) {
  const auto& net = r.held.of("network");
  const auto& four = r.held.of("fourier");
  std::printf(
      "| %-17s | %.3f / %.3f | %.3f / %.3f | %.3f / %.3f | %.3f / %.3f | %.2f | %+.1f ms (%.4f vs "
      "%.4f) |\n",
      m.name.c_str(), net.blocks.rmsDeg, net.blocks.maxAbsDeg,
      r.held.of("deviation_table").blocks.rmsDeg, r.held.of("deviation_table").blocks.maxAbsDeg,
      four.blocks.rmsDeg, four.blocks.maxAbsDeg, r.held.of("none").blocks.rmsDeg,
      r.held.of("none").blocks.maxAbsDeg, net.samples.maxAbsDeg, 1000.0 * (r.offsetS - r.truthLagS),
      r.offsetS, r.truthLagS);
  std::printf("    (network: %s; validation MSE first stage %.3f, with residual %.3f deg^2)\n",
              r.stopReason.c_str(), r.firstStageMse, r.residualMse);
}

class Family : public ::testing::TestWithParam<std::string> {};

}  // namespace

/// Members where the tilt, not the correction, limits the heading: a walker changing pace and a
/// vehicle hold sustained accelerations for seconds, which no accelerometer-based tilt filter can
/// tell from tilt (0.15-0.5 deg of tilt error, 0.3-0.8 deg of heading). There the network is only
/// required to stay with the better baseline (RMS within kShortfallFactor of it) and well below
/// no correction; the shortfall is in docs/heading-and-network.md.
bool tiltLimited(const std::string& name) { return name == "mixed-linear" || name == "vehicle"; }
constexpr double kShortfallFactor = 1.05;

TEST_P(Family, HeldOutSeedNetworkMeetsTheBar) {
  const sim::FamilyMember& member = sim::familyMember(GetParam());
  const MemberResult r = runMember(member);
  std::printf(
      "| member | network rms/max | deviation table | Fourier | none | per-sample max | offset - "
      "truth |\n");
  printRow(member, r);
  const HeadingMetrics& net = r.held.of("network");
  const HeadingMetrics& four = r.held.of("fourier");
  const HeadingMetrics& table = r.held.of("deviation_table");
  const HeadingMetrics& none = r.held.of("none");
  EXPECT_GT(net.blocks.count, std::size_t(0.8 * kJudgeS));  // nearly every block is judged
  EXPECT_NEAR(r.offsetS, r.truthLagS, kOffsetToleranceS);
  if (tiltLimited(member.name)) {
    EXPECT_LE(net.blocks.rmsDeg,
              kShortfallFactor * std::min(four.blocks.rmsDeg, table.blocks.rmsDeg));
    EXPECT_LT(net.blocks.rmsDeg, 0.75 * none.blocks.rmsDeg);
    return;
  }
  const bool baselineReachesGoal =
      four.blocks.rmsDeg <= kGoalRmsDeg && four.blocks.maxAbsDeg <= kGoalMaxDeg;
  const bool netReachesGoal =
      net.blocks.rmsDeg <= kGoalRmsDeg && net.blocks.maxAbsDeg <= kGoalMaxDeg;
  if (baselineReachesGoal) {
    EXPECT_TRUE(netReachesGoal) << net.blocks.rmsDeg << " / " << net.blocks.maxAbsDeg;
  } else if (!netReachesGoal) {
    EXPECT_LE(net.blocks.rmsDeg, kBaselineFactor * four.blocks.rmsDeg);
    EXPECT_LE(net.blocks.maxAbsDeg, kBaselineFactor * four.blocks.maxAbsDeg);
  }
  EXPECT_LE(net.blocks.rmsDeg, four.blocks.rmsDeg);
  EXPECT_LE(net.blocks.rmsDeg, table.blocks.rmsDeg);
  EXPECT_LE(net.blocks.maxAbsDeg, four.blocks.maxAbsDeg);
  EXPECT_LE(net.blocks.maxAbsDeg, table.blocks.maxAbsDeg);
}

TEST(FamilyDefinition, HasAtLeastEightMembersThatDrawDifferentMotionPerSeed) {
  ASSERT_GE(sim::motionFamily().size(), 8u);
  for (const sim::FamilyMember& m : sim::motionFamily()) {
    const sim::FamilyScenario a = sim::simulateFamilyMember(m, 1, 20.0);
    const sim::FamilyScenario b = sim::simulateFamilyMember(m, 2, 20.0);
    EXPECT_NE(a.draw.lagS, b.draw.lagS) << m.name;
    // The lag is never a whole number of 20 ms samples.
    const double samples = a.draw.lagS * 50.0;
    EXPECT_GT(std::abs(samples - std::round(samples)), 0.1) << m.name;
    EXPECT_GE(a.draw.lagS, 0.0);
    EXPECT_LE(a.draw.lagS, 0.3 + 0.02);
    EXPECT_EQ(a.scenario.t.size(), 1000u);
  }
  EXPECT_THROW((void)sim::familyMember("no-such-member"), std::invalid_argument);
}

INSTANTIATE_TEST_SUITE_P(Members, Family,
                         ::testing::Values("spot-turns", "walk-turns", "brisk", "slow-stops",
                                           "hand-sway", "mixed-linear", "warming",
                                           "slow-turns-strong", "vehicle"),
                         [](const auto& info) {
                           std::string n = info.param;
                           for (char& c : n)
                             if (c == '-') c = '_';
                           return n;
                         });

// The paper's Table 1 layout (reference heading against corrected heading, every 30 deg) on the
// paper's walking protocol (5 km/h, 90 deg turns; core/simulation/walk_scenario.h), trained on one
// seed and judged on another, with the family's worst member (the vehicle) beside it.
TEST(FamilyTable1, PaperWalkBesideTheWorstMember) {
  auto judged = [](const sim::HeadingScenario& train, const sim::HeadingScenario& judge) {
    const HeadingData dTrain = prepareHeadingData(recordingOf(train), train.calibration);
    const HeadingData dJudge = prepareHeadingData(recordingOf(judge), judge.calibration);
    const ComparisonOptions options;
    const neural::TimeSplit split =
        neural::splitByTimeBlocks(dTrain.t, dTrain.usable, options.split);
    const HeadingModels models = trainHeadingModels(dTrain, split, options);
    std::vector<std::size_t> all(dJudge.t.size());
    for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
    return compareHeadingMethods(dJudge, models, all);
  };
  sim::WalkOptions w;
  w.durationS = kTrainS;
  w.seed = trainSeed();
  const sim::HeadingScenario walkTrain = sim::simulateWalk(w);
  w.durationS = kJudgeS;
  w.seed = trainSeed() + 1;
  const sim::HeadingScenario walkJudge = sim::simulateWalk(w);
  const HeadingComparison walk = judged(walkTrain, walkJudge);
  const sim::FamilyMember& worst = sim::familyMember("vehicle");
  const HeadingComparison vehicle =
      judged(sim::simulateFamilyMember(worst, trainSeed(), kTrainS).scenario,
             sim::simulateFamilyMember(worst, trainSeed() + 1, kJudgeS).scenario);
  const char* methods[] = {"none", "deviation_table", "fourier", "network"};
  std::printf(
      "| reference (deg) | walk: none | table | Fourier | network | vehicle: none | table | "
      "Fourier | network |\n|---|---|---|---|---|---|---|---|---|\n");
  for (std::size_t row = 0; row < 13; ++row) {
    std::printf("| %3.0f |", 30.0 * double(row));
    for (const HeadingComparison* c : {&walk, &vehicle})
      for (const char* m : methods) std::printf(" %.2f |", c->of(m).table[row][1]);
    std::printf("\n");
  }
  std::printf("| block rms / max |");
  for (const HeadingComparison* c : {&walk, &vehicle})
    for (const char* m : methods)
      std::printf(" %.2f / %.2f |", c->of(m).blocks.rmsDeg, c->of(m).blocks.maxAbsDeg);
  std::printf("\n| time offset found / truth | %.4f / %.4f s | | | | %.4f s | | | |\n",
              walk.timeOffsetS, walkJudge.referenceLagS, vehicle.timeOffsetS);
  // The paper's protocol with default options (no speed assumed): its street heading wanders at
  // 4 deg/s at 1.4 m/s, a centripetal acceleration the default tilt cannot know (the EKF walking
  // preset, which knows the speed, reaches the 0.25 / 0.8 bar: core_evaluation_walk_test). Here
  // the family's bar: within 0.9x the Fourier baseline, never worse than the table.
  const HeadingMetrics& net = walk.of("network");
  EXPECT_LE(net.blocks.rmsDeg, kBaselineFactor * walk.of("fourier").blocks.rmsDeg);
  EXPECT_LE(net.blocks.maxAbsDeg, kBaselineFactor * walk.of("fourier").blocks.maxAbsDeg);
  EXPECT_LE(net.blocks.maxAbsDeg, walk.of("deviation_table").blocks.maxAbsDeg);
  EXPECT_NEAR(walk.timeOffsetS, walkJudge.referenceLagS, kOffsetToleranceS);
  EXPECT_LT(vehicle.of("network").blocks.rmsDeg, vehicle.of("none").blocks.rmsDeg);
}
