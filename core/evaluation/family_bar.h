#pragma once
// Issue 9's bar for one motion-family member judged on a held-out seed, shared by the family test
// and bench/family_margins so that both judge alike. Block means (1 s), deg.
#include <string>

#include "core/evaluation/heading_comparison.h"
#include "core/evaluation/heading_data.h"
#include "core/simulation/walk_disturbance.h"

namespace magcal::evaluation {

inline constexpr double kBarGoalRmsDeg = 0.25, kBarGoalMaxDeg = 0.8;
/// Where the Fourier baseline misses the goal the network must stay within this of it.
inline constexpr double kBarBaselineFactor = 0.9;

struct BarJudgement {
  bool met = true;
  /// The largest ratio of the network's block RMS or max to a limit it must stay under: <= 1
  /// meets the bar, and the further below 1 the more room.
  double margin = 0;
  std::string why;  ///< the first condition that failed, empty when met
};

/// `c` holds "network", "fourier" and "deviation_table". The bar: RMS <= 0.25 and max <= 0.8
/// wherever the baseline reaches that, otherwise within 0.9x the baseline; never worse than the
/// baseline or the table.
[[nodiscard]] BarJudgement judgeFamilyBar(const HeadingComparison& c);

/// A simulated scenario as the recording `prepareHeadingData` reads (reference on the AHRS times).
[[nodiscard]] HeadingRecording recordingOf(const sim::HeadingScenario& s);

}  // namespace magcal::evaluation
