#include "core/evaluation/method_choice.h"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace magcal::evaluation {
namespace {

bool has(const HeadingComparison& c, const std::string& name) {
  for (const auto& m : c.methods)
    if (m.name == name) return true;
  return false;
}

std::string deg(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f deg", v);
  return buf;
}

}  // namespace

MethodChoice chooseHeadingMethod(const HeadingComparison& selection, const HeadingComparison& test,
                                 const ChoiceOptions& o) {
  MethodChoice c;
  const ErrorStats& noneSel = selection.of("none").blocks;
  c.validationNoneRmsDeg = noneSel.rmsDeg;
  if (noneSel.count == 0 || !std::isfinite(noneSel.rmsDeg)) {
    c.why = "no validation blocks to choose on: no correction";
  } else {
    std::string best;
    double bestRms = noneSel.rmsDeg - o.marginDeg;
    std::string closest;
    double closestRms = INFINITY;
    for (const auto& name : o.candidates) {
      if (name == "none" || !has(selection, name) || !has(test, name)) continue;
      const double r = selection.of(name).blocks.rmsDeg;
      if (!std::isfinite(r)) continue;
      if (r < closestRms) closestRms = r, closest = name;
      if (r < bestRms) bestRms = r, best = name;
    }
    if (!best.empty()) {
      c.method = best;
      c.why = best + " chosen on the validation blocks: RMS " + deg(bestRms) +
              " against no correction " + deg(noneSel.rmsDeg);
    } else {
      c.why = "no correction beats none by " + deg(o.marginDeg) + " on the validation blocks";
      if (!closest.empty())
        c.why +=
            " (best: " + closest + " " + deg(closestRms) + ", none " + deg(noneSel.rmsDeg) + ")";
    }
    c.validationRmsDeg = c.method == "none" ? noneSel.rmsDeg : bestRms;
  }

  const ErrorStats& t = test.of(c.method).blocks;
  const ErrorStats& tn = test.of("none").blocks;
  c.testRmsDeg = t.rmsDeg;
  c.testMaxDeg = t.maxAbsDeg;
  c.testNoneRmsDeg = tn.rmsDeg;
  c.testNoneMaxDeg = tn.maxAbsDeg;
  if (t.count == 0 || !std::isfinite(t.rmsDeg)) {
    c.failures.push_back("no held-out test blocks to judge " + c.method + " on");
  } else {
    if (c.method != "none" && t.rmsDeg > tn.rmsDeg)
      c.failures.push_back(c.method +
                           " is worse than no correction on the held-out test blocks: RMS " +
                           deg(t.rmsDeg) + " against " + deg(tn.rmsDeg));
    if (t.rmsDeg > o.rmsLimitDeg)
      c.failures.push_back(c.method + " held-out RMS " + deg(t.rmsDeg) + " exceeds the limit " +
                           deg(o.rmsLimitDeg));
    if (t.maxAbsDeg > o.maxLimitDeg)
      c.failures.push_back(c.method + " held-out max |error| " + deg(t.maxAbsDeg) +
                           " exceeds the limit " + deg(o.maxLimitDeg));
  }
  c.pass = c.failures.empty();
  return c;
}

std::string formatBinTable(const HeadingComparison& c, const std::vector<std::string>& methods) {
  std::vector<const HeadingMetrics*> ms;
  std::vector<std::string> names;
  for (const auto& name : methods)
    if (has(c, name)) ms.push_back(&c.of(name)), names.push_back(name);
  std::ostringstream s;
  char buf[96];
  s << "heading    N";
  for (const auto& n : names) {
    std::snprintf(buf, sizeof buf, " | %-23.23s", n.c_str());
    s << buf;
  }
  s << "\n   deg  blk";
  for (std::size_t k = 0; k < names.size(); ++k) s << " |    mean     rms     max";
  s << "\n";
  for (std::size_t b = 0; b < 12; ++b) {
    const std::size_t n = ms.empty() ? 0 : ms.front()->bins[b].count;
    std::snprintf(buf, sizeof buf, "%6.0f %4zu", 30.0 * double(b), n);
    s << buf;
    for (const HeadingMetrics* m : ms) {
      const BinStats& bin = m->bins[b];
      if (bin.count == 0)
        std::snprintf(buf, sizeof buf, " | %23s", "no held-out data");
      else
        std::snprintf(buf, sizeof buf, " | %7.2f %7.2f %7.2f", bin.meanDeg, bin.rmsDeg,
                      bin.maxAbsDeg);
      s << buf;
    }
    s << "\n";
  }
  return s.str();
}

}  // namespace magcal::evaluation
