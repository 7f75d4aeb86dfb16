// The wizard's choice of heading correction: chosen on the validation blocks only, a correction
// only when it beats "none" there by the margin, and a fail (naming both figures) when the chosen
// one is worse than "none" on the held-out test blocks, even inside the limits.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "core/evaluation/method_choice.h"

using namespace magcal::evaluation;

namespace {

// A comparison whose block figures are (name, rms, max) as given.
HeadingComparison comparison(const std::vector<std::tuple<std::string, double, double>>& figures,
                             std::size_t blocks = 20) {
  HeadingComparison c;
  for (const auto& [name, rms, max] : figures) {
    MethodMetrics m;
    m.name = name;
    m.metrics.blocks.count = blocks;
    m.metrics.blocks.rmsDeg = rms;
    m.metrics.blocks.maxAbsDeg = max;
    c.methods.push_back(m);
  }
  return c;
}

bool mentions(const std::vector<std::string>& lines, const std::string& what) {
  for (const auto& l : lines)
    if (l.find(what) != std::string::npos) return true;
  return false;
}

}  // namespace

TEST(MethodChoice, CorrectionWorseThanNoneOnTestBlocksFailsInsideTheLimits) {
  // The screenshot case: the network looked better on validation, but on the test blocks it is
  // 1.42 deg against 1.13 deg without correction; the 1.5 deg limit alone would have passed it.
  const auto sel =
      comparison({{"none", 1.20, 2.0}, {"deviation_table", 1.10, 2.0}, {"network", 0.90, 1.8}});
  const auto test =
      comparison({{"none", 1.13, 1.7}, {"deviation_table", 1.12, 2.1}, {"network", 1.42, 2.5}});
  const MethodChoice c = chooseHeadingMethod(sel, test);
  EXPECT_EQ(c.method, "network");
  EXPECT_FALSE(c.pass);
  ASSERT_EQ(c.failures.size(), 1u);
  EXPECT_NE(c.failures[0].find("worse than no correction"), std::string::npos) << c.failures[0];
  EXPECT_NE(c.failures[0].find("1.42 deg"), std::string::npos) << c.failures[0];
  EXPECT_NE(c.failures[0].find("1.13 deg"), std::string::npos) << c.failures[0];
  EXPECT_DOUBLE_EQ(c.testRmsDeg, 1.42);
  EXPECT_DOUBLE_EQ(c.testNoneRmsDeg, 1.13);
}

TEST(MethodChoice, NoCorrectionUnlessItBeatsNoneByTheMargin) {
  // 0.03 deg better on validation is inside the 0.05 deg margin: keep the heading uncorrected.
  const auto sel =
      comparison({{"none", 1.15, 2.0}, {"deviation_table", 1.13, 2.0}, {"network", 1.12, 2.0}});
  const auto test =
      comparison({{"none", 1.14, 1.72}, {"deviation_table", 1.12, 2.15}, {"network", 1.43, 2.55}});
  const MethodChoice c = chooseHeadingMethod(sel, test);
  EXPECT_EQ(c.method, "none");
  EXPECT_TRUE(c.pass);
  EXPECT_NE(c.why.find("network 1.12 deg"), std::string::npos) << c.why;
  // A smaller margin lets the network through; on these test blocks it must then fail.
  ChoiceOptions loose;
  loose.marginDeg = 0.01;
  const MethodChoice l = chooseHeadingMethod(sel, test, loose);
  EXPECT_EQ(l.method, "network");
  EXPECT_FALSE(l.pass);
}

TEST(MethodChoice, ChoosesOnValidationOnlyAndPassesAGoodCorrection) {
  // Validation prefers the deviation table; the test blocks would prefer the network. The choice
  // must not look at the test blocks.
  const auto sel =
      comparison({{"none", 2.0, 4.0}, {"deviation_table", 0.6, 1.2}, {"network", 0.8, 1.5}});
  const auto test =
      comparison({{"none", 2.1, 3.9}, {"deviation_table", 0.7, 1.4}, {"network", 0.5, 1.0}});
  const MethodChoice c = chooseHeadingMethod(sel, test);
  EXPECT_EQ(c.method, "deviation_table");
  EXPECT_TRUE(c.pass);
  EXPECT_TRUE(c.failures.empty());
  EXPECT_DOUBLE_EQ(c.validationRmsDeg, 0.6);
  EXPECT_DOUBLE_EQ(c.validationNoneRmsDeg, 2.0);
  EXPECT_DOUBLE_EQ(c.testRmsDeg, 0.7);
}

TEST(MethodChoice, LimitsStillApplyAndNameTheirFigures) {
  const auto sel = comparison({{"none", 2.0, 4.0}, {"network", 1.0, 2.0}});
  const auto test = comparison({{"none", 2.2, 5.0}, {"network", 1.7, 4.5}});
  ChoiceOptions o;
  const MethodChoice c = chooseHeadingMethod(sel, test, o);
  EXPECT_EQ(c.method, "network");
  EXPECT_FALSE(c.pass);
  EXPECT_TRUE(mentions(c.failures, "RMS 1.70 deg exceeds the limit 1.50 deg"));
  EXPECT_TRUE(mentions(c.failures, "max |error| 4.50 deg exceeds the limit 4.00 deg"));
  EXPECT_FALSE(mentions(c.failures, "worse than no correction"));
  o.rmsLimitDeg = 2.0;
  o.maxLimitDeg = 5.0;
  EXPECT_TRUE(chooseHeadingMethod(sel, test, o).pass);
}

TEST(MethodChoice, MissingMethodsAndEmptyBlocksAreHandled) {
  // No network trained (empty model): only the deviation table can be chosen.
  const auto sel = comparison({{"none", 2.0, 4.0}, {"deviation_table", 1.0, 2.0}});
  const auto test = comparison({{"none", 2.0, 4.0}, {"deviation_table", 1.1, 2.0}});
  EXPECT_EQ(chooseHeadingMethod(sel, test).method, "deviation_table");
  // No validation blocks: nothing to choose on, so no correction.
  const auto emptySel = comparison({{"none", NAN, NAN}, {"network", NAN, NAN}}, 0);
  const MethodChoice e = chooseHeadingMethod(emptySel, test);
  EXPECT_EQ(e.method, "none");
  EXPECT_NE(e.why.find("no validation blocks"), std::string::npos);
  // No test blocks: cannot pass.
  const auto emptyTest = comparison({{"none", NAN, NAN}, {"deviation_table", NAN, NAN}}, 0);
  const MethodChoice t = chooseHeadingMethod(sel, emptyTest);
  EXPECT_FALSE(t.pass);
  EXPECT_TRUE(mentions(t.failures, "no held-out test blocks"));
}

TEST(MethodChoice, BinTableHasARowPerBinAndMarksEmptyOnes) {
  // 1 s blocks at headings 0 and 90 only; errors 1 deg (none) and 0.2 deg (table) with one 3 deg
  // block at 90 so the max differs from the mean.
  std::vector<double> t, ref, none, table;
  std::vector<std::size_t> idx;
  for (int s = 0; s < 20; ++s)
    for (int k = 0; k < 10; ++k) {
      const double h = s < 10 ? 0.0 : 90.0;
      const double e = (s == 15) ? 3.0 : 1.0;
      idx.push_back(t.size());
      t.push_back(s + 0.1 * k);
      ref.push_back(h);
      none.push_back(h + e);
      table.push_back(h + 0.2);
    }
  HeadingComparison c;
  c.methods.push_back({"none", computeHeadingMetrics(t, ref, none, idx)});
  c.methods.push_back({"deviation_table", computeHeadingMetrics(t, ref, table, idx)});
  const HeadingMetrics& n = c.of("none");
  ASSERT_EQ(n.bins.size(), 12u);
  EXPECT_EQ(n.bins[0].count, 10u);
  EXPECT_EQ(n.bins[3].count, 10u);
  EXPECT_NEAR(n.bins[3].maxAbsDeg, 3.0, 1e-9);
  EXPECT_NEAR(n.bins[3].meanDeg, 1.2, 1e-9);
  EXPECT_EQ(n.bins[6].count, 0u);
  const std::string text = formatBinTable(c, {"network", "deviation_table", "none"});
  std::istringstream lines(text);
  std::string line;
  int rows = 0, empty = 0;
  std::getline(lines, line);  // header: method names
  EXPECT_NE(line.find("deviation_table"), std::string::npos);
  EXPECT_EQ(line.find("network"), std::string::npos);  // absent methods are not shown
  std::getline(lines, line);                           // header: units
  while (std::getline(lines, line)) {
    ++rows;
    if (line.find("no held-out data") != std::string::npos) ++empty;
  }
  EXPECT_EQ(rows, 12);
  EXPECT_EQ(empty, 10);
  EXPECT_NE(text.find("   90   10 |    0.20    0.20    0.20 |    1.20"), std::string::npos) << text;
}
