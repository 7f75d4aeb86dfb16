// The heading correction on every member of the simulated motion family, with default options:
// one seed of a member trains (its own time-block split gives the early-stopping blocks), another
// seed of the same member judges. Three pairs: train 11, 21, 31, judge 12, 22, 32 (no constant of
// the tilt filter or the network was chosen on any of these; the tilt constants were chosen on
// seeds 1-3, core/heading/complementary_tilt.h and robust_attitude_tilt.h).
//
// The bar (issue 9), on 1 s block means of the held-out seed, with the two-line baseline (Fourier
// series in the same tilt-compensated heading) as "baseline": the network reaches RMS <= 0.25 deg
// and max <= 0.8 deg wherever the baseline does, otherwise RMS and max <= 0.9x the baseline's; it
// is never worse (RMS or max) than the deviation table or the baseline; the clock offset found is
// within 2 ms of the truth. Every member meets it on every held-out seed (since session 10; the
// vehicle on seed 12 was a known miss before the field-refinement first stage), and each seed
// also reports its count against the 8.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>

#include "core/evaluation/family_bar.h"
#include "core/evaluation/heading_comparison.h"
#include "core/simulation/motion_family.h"
#include "core/simulation/walk_scenario.h"

using namespace magcal;
using namespace magcal::evaluation;

namespace {

constexpr double kTrainS = 600.0;                      ///< training seed: 600 s at 50 Hz
constexpr double kJudgeS = 400.0;                      ///< held-out seed
constexpr std::uint64_t kTrainSeeds[] = {11, 21, 31};  ///< each judged on the next seed
constexpr double kOffsetToleranceS = 0.002;            ///< issue 9: within 2 ms of the truth
constexpr int kMembersRequired = 8;

const char* const kMembers[] = {"spot-turns", "walk-turns",        "brisk",
                                "slow-stops", "hand-sway",         "mixed-linear",
                                "warming",    "slow-turns-strong", "vehicle"};

struct MemberResult {
  HeadingComparison held;
  double offsetS = 0, truthLagS = 0;
  std::string stopReason;
  double firstStageMse = 0, residualMse = 0;  ///< validation blocks of the training seed, deg^2
  std::vector<std::string> warnings;          ///< the training seed's coverage warnings
};

HeadingComparison trainAndJudge(const sim::HeadingScenario& train,
                                const sim::HeadingScenario& judge) {
  const HeadingData dTrain = prepareHeadingData(recordingOf(train), train.calibration);
  const HeadingData dJudge = prepareHeadingData(recordingOf(judge), judge.calibration);
  const ComparisonOptions options;
  const neural::TimeSplit split = neural::splitByTimeBlocks(dTrain.t, dTrain.usable, options.split);
  const HeadingModels models = trainHeadingModels(dTrain, split, options);
  std::vector<std::size_t> all(dJudge.t.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
  HeadingComparison c = compareHeadingMethods(dJudge, models, all);
  c.timeOffsetS = dJudge.alignment.offsetS;
  return c;
}

// Every member and seed pair is trained once per process and shared by the tests below.
const MemberResult& resultOf(const std::string& name, std::uint64_t trainSeed) {
  static std::map<std::pair<std::string, std::uint64_t>, MemberResult> cache;
  const auto key = std::make_pair(name, trainSeed);
  if (auto it = cache.find(key); it != cache.end()) return it->second;
  const sim::FamilyMember& member = sim::familyMember(name);
  const sim::FamilyScenario train = sim::simulateFamilyMember(member, trainSeed, kTrainS);
  const sim::FamilyScenario judge = sim::simulateFamilyMember(member, trainSeed + 1, kJudgeS);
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
  r.warnings = models.warnings;
  return cache.emplace(key, std::move(r)).first->second;
}

struct Verdict {
  bool met = true;
  std::string why;  ///< the first condition that failed
};

Verdict judgeBar(const MemberResult& r) {
  const BarJudgement bar = judgeFamilyBar(r.held);
  if (!bar.met) return {false, bar.why};
  const double offsetError = std::abs(r.offsetS - r.truthLagS);
  if (offsetError > kOffsetToleranceS) {
    char b[160];
    std::snprintf(b, sizeof b, "offset error s %.4f > %.4f", offsetError, kOffsetToleranceS);
    return {false, b};
  }
  return {};
}

void printRow(const std::string& name, std::uint64_t trainSeed, const MemberResult& r) {
  const auto& net = r.held.of("network");
  const auto& four = r.held.of("fourier");
  const auto& table = r.held.of("deviation_table");
  const Verdict v = judgeBar(r);
  std::printf(
      "| %-17s | %2llu | %.3f / %.3f | %.3f / %.3f | %.3f / %.3f | %.3f / %.3f | %.2f | %+.1f ms | "
      "%s |\n",
      name.c_str(), static_cast<unsigned long long>(trainSeed + 1), net.blocks.rmsDeg,
      net.blocks.maxAbsDeg, table.blocks.rmsDeg, table.blocks.maxAbsDeg, four.blocks.rmsDeg,
      four.blocks.maxAbsDeg, r.held.of("none").blocks.rmsDeg, r.held.of("none").blocks.maxAbsDeg,
      net.samples.maxAbsDeg, 1000.0 * (r.offsetS - r.truthLagS),
      v.met ? "met" : ("NOT met: " + v.why).c_str());
  std::printf("    (network: %s; validation MSE first stage %.3f, with residual %.3f deg^2)\n",
              r.stopReason.c_str(), r.firstStageMse, r.residualMse);
}

std::string testName(std::string n) {
  for (char& c : n)
    if (c == '-') c = '_';
  return n;
}

class Family : public ::testing::TestWithParam<const char*> {};

}  // namespace

TEST_P(Family, HeldOutSeedsMeetTheBar) {
  std::printf(
      "| member | held-out seed | network rms / max | deviation table | Fourier baseline | none | "
      "per-sample max | offset - truth | bar |\n");
  for (std::uint64_t seed : kTrainSeeds) {
    const MemberResult& r = resultOf(GetParam(), seed);
    printRow(GetParam(), seed, r);
    EXPECT_GT(r.held.of("network").blocks.count, std::size_t(0.8 * kJudgeS));
    EXPECT_NEAR(r.offsetS, r.truthLagS, kOffsetToleranceS) << "seed " << seed + 1;
    // A recording like the family's is what a correction carries over from: no coverage warning.
    EXPECT_TRUE(r.warnings.empty()) << "seed " << seed << ": " << r.warnings.front();
    const Verdict v = judgeBar(r);
    EXPECT_TRUE(v.met) << GetParam() << ", held-out seed " << seed + 1 << ": " << v.why;
  }
}

TEST(FamilyBar, AtLeastEightMembersMeetItOnEveryHeldOutSeed) {
  for (std::uint64_t seed : kTrainSeeds) {
    int met = 0;
    for (const char* m : kMembers) met += judgeBar(resultOf(m, seed)).met;
    std::printf("held-out seed %llu: %d of 9 members meet the bar\n",
                static_cast<unsigned long long>(seed + 1), met);
    EXPECT_GE(met, kMembersRequired) << "held-out seed " << seed + 1;
  }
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

INSTANTIATE_TEST_SUITE_P(Members, Family, ::testing::ValuesIn(kMembers),
                         [](const auto& info) { return testName(info.param); });

// The paper's Table 1 layout (reference heading against corrected heading, every 30 deg) on the
// paper's walking protocol (5 km/h, 90 deg turns; core/simulation/walk_scenario.h), trained on one
// seed and judged on another, with the family's worst member (the vehicle) beside it.
TEST(FamilyTable1, PaperWalkBesideTheWorstMember) {
  const auto judged = trainAndJudge;
  sim::WalkOptions w;
  w.durationS = kTrainS;
  w.seed = kTrainSeeds[0];
  const sim::HeadingScenario walkTrain = sim::simulateWalk(w);
  w.durationS = kJudgeS;
  w.seed = kTrainSeeds[0] + 1;
  const sim::HeadingScenario walkJudge = sim::simulateWalk(w);
  const HeadingComparison walk = judged(walkTrain, walkJudge);
  const sim::FamilyMember& worst = sim::familyMember("vehicle");
  const HeadingComparison vehicle =
      judged(sim::simulateFamilyMember(worst, kTrainSeeds[0], kTrainS).scenario,
             sim::simulateFamilyMember(worst, kTrainSeeds[0] + 1, kJudgeS).scenario);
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
  // 4 deg/s at 1.4 m/s, a centripetal acceleration that the velocity-aided tilt explains as a
  // velocity carried round with the heading. Measured 0.18 / 0.49 (the EKF walking preset, told
  // the speed: 0.17 / 0.50 in core_evaluation_walk_test); the 0.25 / 0.8 goal.
  const HeadingMetrics& net = walk.of("network");
  EXPECT_LE(net.blocks.rmsDeg, kBarGoalRmsDeg);
  EXPECT_LE(net.blocks.maxAbsDeg, kBarGoalMaxDeg);
  EXPECT_LE(net.blocks.maxAbsDeg, walk.of("deviation_table").blocks.maxAbsDeg);
  EXPECT_NEAR(walk.timeOffsetS, walkJudge.referenceLagS, kOffsetToleranceS);
  EXPECT_LT(vehicle.of("network").blocks.rmsDeg, vehicle.of("none").blocks.rmsDeg);
}
