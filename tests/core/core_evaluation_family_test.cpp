// The heading correction on every member of the simulated motion family, with default options: one
// seed of a member trains (its own time-block split gives the early-stopping blocks), another seed
// of the same member judges. On 1 s block means of the held-out seed, the network must reach
// RMS <= 0.25 deg and max <= 0.8 deg wherever the Fourier baseline (same tilt, same calibration) does,
// otherwise be within 0.9x of the baseline; it must never be worse than the deviation table or the
// Fourier baseline. The per-sample maximum after the tilt filter converged and the clock offset
// found against the truth are printed in one table per run.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/evaluation/heading_comparison.h"
#include "core/simulation/motion_family.h"

using namespace magcal;
using namespace magcal::evaluation;

namespace {

constexpr double kTrainS = 600.0;  ///< training seed: 600 s at 50 Hz
constexpr double kJudgeS = 400.0;  ///< held-out seed
constexpr std::uint64_t kTrainSeed = 11, kJudgeSeed = 12;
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
};

MemberResult runMember(const sim::FamilyMember& member) {
  const sim::FamilyScenario train = sim::simulateFamilyMember(member, kTrainSeed, kTrainS);
  const sim::FamilyScenario judge = sim::simulateFamilyMember(member, kJudgeSeed, kJudgeS);
  const HeadingData dTrain = prepareHeadingData(recordingOf(train.scenario), train.scenario.calibration);
  const HeadingData dJudge = prepareHeadingData(recordingOf(judge.scenario), judge.scenario.calibration);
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
      r.held.of("none").blocks.maxAbsDeg, net.samples.maxAbsDeg,
      1000.0 * (r.offsetS - r.truthLagS), r.offsetS, r.truthLagS);
  std::printf("    (network: %s)\n", r.stopReason.c_str());
}

class Family : public ::testing::TestWithParam<std::string> {};

}  // namespace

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
  EXPECT_GT(net.blocks.count, std::size_t(0.8 * kJudgeS));  // nearly every block is judged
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
  EXPECT_NEAR(r.offsetS, r.truthLagS, kOffsetToleranceS);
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
