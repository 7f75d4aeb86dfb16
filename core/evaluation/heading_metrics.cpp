#include "core/evaluation/heading_metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "core/heading/angles.h"

namespace magcal::evaluation {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

nlohmann::json number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); }

nlohmann::json statsJson(const ErrorStats& s) {
  return {{"count", s.count},
          {"mean_deg", number(s.meanDeg)},
          {"rms_deg", number(s.rmsDeg)},
          {"max_abs_deg", number(s.maxAbsDeg)},
          {"p95_deg", number(s.p95Deg)}};
}

}  // namespace

ErrorStats errorStats(const std::vector<double>& e) {
  ErrorStats s;
  s.count = e.size();
  if (e.empty()) {
    s.meanDeg = s.rmsDeg = s.maxAbsDeg = s.p95Deg = kNaN;
    return s;
  }
  std::vector<double> a;
  double sum = 0, sq = 0;
  for (double x : e) sum += x, sq += x * x, a.push_back(std::abs(x));
  std::sort(a.begin(), a.end());
  s.meanDeg = sum / double(e.size());
  s.rmsDeg = std::sqrt(sq / double(e.size()));
  s.maxAbsDeg = a.back();
  // Linear interpolation between order statistics.
  const double pos = 0.95 * double(a.size() - 1);
  const std::size_t lo = std::size_t(pos);
  const double w = pos - double(lo);
  s.p95Deg = lo + 1 < a.size() ? a[lo] * (1 - w) + a[lo + 1] * w : a[lo];
  return s;
}

HeadingMetrics computeHeadingMetrics(const std::vector<double>& t, const std::vector<double>& ref,
                                     const std::vector<double>& corrected,
                                     const std::vector<std::size_t>& indices, double blockS) {
  HeadingMetrics m;
  std::vector<double> sampleErr;
  std::map<long, std::vector<std::size_t>> blocks;
  for (std::size_t i : indices) {
    if (!std::isfinite(ref[i]) || !std::isfinite(corrected[i])) continue;
    sampleErr.push_back(heading::wrap180(corrected[i] - ref[i]));
    blocks[long(std::floor(t[i] / blockS))].push_back(i);
  }
  m.samples = errorStats(sampleErr);
  std::size_t full = 0;
  for (const auto& [key, b] : blocks) full = std::max(full, b.size());
  std::vector<double> blockErr, blockRef;
  for (const auto& [key, b] : blocks) {
    if (2 * b.size() < full) continue;
    double e = 0;
    std::vector<double> r;
    for (std::size_t i : b) e += heading::wrap180(corrected[i] - ref[i]), r.push_back(ref[i]);
    blockErr.push_back(e / double(b.size()));
    blockRef.push_back(heading::circularMeanDeg(r));
  }
  m.blocks = errorStats(blockErr);
  for (int k = 0; k < 12; ++k) {
    BinStats bin;
    bin.centerDeg = 30.0 * k;
    std::vector<double> e;
    for (std::size_t b = 0; b < blockErr.size(); ++b)
      if (std::abs(heading::wrap180(blockRef[b] - bin.centerDeg)) < 15.0) e.push_back(blockErr[b]);
    const ErrorStats s = errorStats(e);
    bin.count = s.count;
    bin.meanDeg = s.meanDeg;
    bin.rmsDeg = s.rmsDeg;
    bin.maxAbsDeg = s.maxAbsDeg;
    m.bins.push_back(bin);
  }
  for (int k = 0; k <= 12; ++k) {
    const BinStats& bin = m.bins[k % 12];
    m.table.push_back({30.0 * k, bin.count ? 30.0 * k + bin.meanDeg : kNaN});
  }
  return m;
}

nlohmann::json toJson(const HeadingMetrics& m) {
  nlohmann::json j = statsJson(m.blocks);
  j["blocks"] = m.blocks.count;
  j["per_sample"] = statsJson(m.samples);
  nlohmann::json bins = nlohmann::json::array();
  for (const BinStats& b : m.bins)
    bins.push_back({{"center_deg", b.centerDeg},
                    {"count", b.count},
                    {"mean_deg", number(b.meanDeg)},
                    {"rms_deg", number(b.rmsDeg)},
                    {"max_abs_deg", number(b.maxAbsDeg)}});
  j["bins"] = bins;
  nlohmann::json table = nlohmann::json::array();
  for (const auto& row : m.table) table.push_back({row[0], number(row[1])});
  j["table"] = table;
  return j;
}

}  // namespace magcal::evaluation
