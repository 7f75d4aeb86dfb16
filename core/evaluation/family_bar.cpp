#include "core/evaluation/family_bar.h"

#include <algorithm>
#include <cstdio>
#include <vector>

namespace magcal::evaluation {

BarJudgement judgeFamilyBar(const HeadingComparison& c) {
  const ErrorStats& net = c.of("network").blocks;
  const ErrorStats& four = c.of("fourier").blocks;
  const ErrorStats& table = c.of("deviation_table").blocks;
  const bool baselineReaches = four.rmsDeg <= kBarGoalRmsDeg && four.maxAbsDeg <= kBarGoalMaxDeg;
  // Each limit with what it is called; the margin is the worst ratio to the limits that apply.
  struct Limit {
    const char* what;
    double value, limit;
  };
  std::vector<Limit> limits;
  const double goal = std::max(net.rmsDeg / kBarGoalRmsDeg, net.maxAbsDeg / kBarGoalMaxDeg);
  const double nearBaseline = std::max(net.rmsDeg / (kBarBaselineFactor * four.rmsDeg),
                                       net.maxAbsDeg / (kBarBaselineFactor * four.maxAbsDeg));
  if (baselineReaches || goal <= nearBaseline) {
    limits.push_back({baselineReaches ? "rms, goal where the baseline reaches it" : "rms, goal",
                      net.rmsDeg, kBarGoalRmsDeg});
    limits.push_back({"max, goal", net.maxAbsDeg, kBarGoalMaxDeg});
  } else {
    limits.push_back({"rms vs 0.9x baseline", net.rmsDeg, kBarBaselineFactor * four.rmsDeg});
    limits.push_back({"max vs 0.9x baseline", net.maxAbsDeg, kBarBaselineFactor * four.maxAbsDeg});
  }
  limits.push_back({"rms vs baseline", net.rmsDeg, four.rmsDeg});
  limits.push_back({"max vs baseline", net.maxAbsDeg, four.maxAbsDeg});
  limits.push_back({"rms vs table", net.rmsDeg, table.rmsDeg});
  limits.push_back({"max vs table", net.maxAbsDeg, table.maxAbsDeg});
  BarJudgement j;
  for (const Limit& l : limits) {
    j.margin = std::max(j.margin, l.value / l.limit);
    if (j.met && l.value > l.limit) {
      char b[160];
      std::snprintf(b, sizeof b, "%s %.3f > %.3f", l.what, l.value, l.limit);
      j.met = false, j.why = b;
    }
  }
  return j;
}

HeadingRecording recordingOf(const sim::HeadingScenario& s) {
  HeadingRecording r;
  r.source = "simulated scenario";
  r.t = s.t;
  r.mag = s.mag;
  r.acc = s.acc;
  r.gyr = s.gyr;
  r.tRef = s.t;
  r.refHeadingDeg = s.refHeadingDeg;
  r.referenceName = "ref_heading_deg";
  return r;
}

}  // namespace magcal::evaluation
