#pragma once
// Which heading correction to write, and whether it may be written. The method is chosen on one
// set of held-out blocks (validation) and judged on another (test), so the figure that passes it
// is not the figure that picked it. A correction is chosen only when it beats no correction by a
// margin on the validation blocks, and the verdict fails when the chosen one is worse than no
// correction on the test blocks, whatever the limits say.
#include <string>
#include <vector>

#include "core/evaluation/heading_comparison.h"

namespace magcal::evaluation {

struct ChoiceOptions {
  /// Corrections that may be chosen (those missing from a comparison are skipped); "none" always.
  std::vector<std::string> candidates{"network", "deviation_table"};
  double marginDeg = 0.05;   ///< validation block RMS must be this much below "none"
  double rmsLimitDeg = 1.5;  ///< test block RMS of the chosen method
  double maxLimitDeg = 4.0;  ///< test block max |error| of the chosen method
};

struct MethodChoice {
  std::string method = "none";
  bool pass = false;
  std::string why;                    ///< why this method was chosen (validation figures)
  std::vector<std::string> failures;  ///< empty when pass; each names the figures involved
  double validationRmsDeg = 0, validationNoneRmsDeg = 0;
  double testRmsDeg = 0, testMaxDeg = 0, testNoneRmsDeg = 0, testNoneMaxDeg = 0;
};

/// `selection`: figures on the validation blocks; `test`: on the disjoint test blocks. Both must
/// contain "none" (compareHeadingMethods always does).
[[nodiscard]] MethodChoice chooseHeadingMethod(const HeadingComparison& selection,
                                               const HeadingComparison& test,
                                               const ChoiceOptions& options = {});

/// One row per 30 deg bin of reference heading (0, 30, ..., 330) with blocks N and mean / RMS /
/// max |error| of each of `methods`; bins without held-out blocks say so instead of vanishing.
[[nodiscard]] std::string formatBinTable(const HeadingComparison& c,
                                         const std::vector<std::string>& methods);

}  // namespace magcal::evaluation
