// The family bar (core/evaluation/family_bar.h) on hand-made figures: each clause of issue 9's bar
// decides on its own, and the margin is the worst ratio to the limits that apply.
#include <gtest/gtest.h>

#include "core/evaluation/family_bar.h"

using namespace magcal::evaluation;

namespace {

MethodMetrics method(const char* name, double rms, double max) {
  MethodMetrics m;
  m.name = name;
  m.metrics.blocks.rmsDeg = rms;
  m.metrics.blocks.maxAbsDeg = max;
  return m;
}

/// Network, Fourier baseline and deviation table block RMS / max, deg.
HeadingComparison figures(double netRms, double netMax, double fourRms, double fourMax,
                          double tableRms, double tableMax) {
  HeadingComparison c;
  c.methods = {method("network", netRms, netMax), method("fourier", fourRms, fourMax),
               method("deviation_table", tableRms, tableMax)};
  return c;
}

}  // namespace

TEST(FamilyBar, WhereTheBaselineReachesTheGoalTheNetworkMustToo) {
  const BarJudgement met = judgeFamilyBar(figures(0.20, 0.60, 0.24, 0.79, 0.30, 1.0));
  EXPECT_TRUE(met.met) << met.why;
  EXPECT_NEAR(met.margin, 0.20 / 0.24, 1e-12);  // the baseline's RMS is the tightest limit
  const BarJudgement missed = judgeFamilyBar(figures(0.23, 0.85, 0.24, 0.79, 0.30, 1.0));
  EXPECT_FALSE(missed.met);
  EXPECT_EQ(missed.why.rfind("max, goal", 0), 0u) << missed.why;
  EXPECT_NEAR(missed.margin, 0.85 / 0.79, 1e-12);
}

TEST(FamilyBar, ElsewhereTheGoalOrNinetyPercentOfTheBaselineIsEnough) {
  // Baseline 1.0 / 3.0: 0.9x is 0.9 / 2.7; the network misses the goal but is within that.
  const BarJudgement nearBaseline = judgeFamilyBar(figures(0.5, 1.5, 1.0, 3.0, 1.2, 4.0));
  EXPECT_TRUE(nearBaseline.met) << nearBaseline.why;
  EXPECT_NEAR(nearBaseline.margin, 0.5 / 0.9, 1e-12);
  // The margin is the more generous of the two limits: here 0.9x the baseline (0.7 / 2.7), not
  // the goal (0.7 / 0.8).
  const BarJudgement generous = judgeFamilyBar(figures(0.2, 0.7, 1.0, 3.0, 1.2, 4.0));
  EXPECT_TRUE(generous.met);
  EXPECT_NEAR(generous.margin, 0.7 / 2.7, 1e-12);
  // Within the goal while 0.9x the baseline is tighter: met on the goal.
  const BarJudgement goal = judgeFamilyBar(figures(0.2, 0.7, 0.27, 0.85, 1.2, 4.0));
  EXPECT_TRUE(goal.met) << goal.why;
  EXPECT_NEAR(goal.margin, 0.7 / 0.8, 1e-12);
  const BarJudgement tooClose = judgeFamilyBar(figures(0.95, 2.0, 1.0, 3.0, 1.2, 4.0));
  EXPECT_FALSE(tooClose.met);
  EXPECT_EQ(tooClose.why.rfind("rms vs 0.9x baseline", 0), 0u) << tooClose.why;
}

TEST(FamilyBar, NeverWorseThanTheTable) {
  // Within the goal, but the table is better still (the vehicle's kind of miss).
  const BarJudgement j = judgeFamilyBar(figures(0.24, 0.70, 0.50, 1.5, 0.22, 0.60));
  EXPECT_FALSE(j.met);
  EXPECT_EQ(j.why.rfind("rms vs table", 0), 0u) << j.why;
  EXPECT_NEAR(j.margin, 0.70 / 0.60, 1e-12);
}
