#include "core/calibration/robust_screen.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace magcal {
namespace {

/// Rejected samples closer than this (in samples) belong to one range: a transient that the
/// fit rejects sample by sample (some of its samples happen to lie near the sphere) is one event.
constexpr std::size_t kRangeMergeGap = 10;

struct Spread {
  double median = 0.0, sigma = 0.0;
};
Spread robustSpread(std::vector<double> r) {
  Spread s;
  auto mid = r.begin() + static_cast<long>(r.size() / 2);
  std::nth_element(r.begin(), mid, r.end());
  s.median = *mid;
  for (double& x : r) x = std::abs(x - s.median);
  std::nth_element(r.begin(), mid, r.end());
  s.sigma = 1.4826 * *mid;
  return s;
}

std::vector<double> residualsOf(const std::vector<Eigen::Vector3d>& samples,
                                const Eigen::Vector3d& b, const Eigen::Matrix3d& w, double radius) {
  std::vector<double> r(samples.size());
  for (std::size_t i = 0; i < samples.size(); ++i) r[i] = (w * (samples[i] - b)).norm() - radius;
  return r;
}

// Transients (a magnet passed, a motor started) last seconds and bend the field smoothly: each
// sample may stay within 5 sigma, but their run does not. In a window of kTransientWindow
// samples whose median absolute residual exceeds kTransientFactor robust sigmas (the median
// ignores isolated spikes; for Gaussian noise it is 0.67 +- 0.17 sigma over 25 samples, so
// 2 sigma is beyond noise), the samples beyond kTransientSampleSigmas are rejected too.
constexpr std::size_t kTransientWindow = 25;
constexpr double kTransientFactor = 2.0;
constexpr double kTransientSampleSigmas = 3.0;

std::vector<bool> transientSamples(const std::vector<double>& r, const Spread& s) {
  std::vector<bool> flagged(r.size(), false);
  std::vector<double> window(kTransientWindow);
  for (std::size_t begin = 0; begin + kTransientWindow <= r.size(); begin += kTransientWindow / 2) {
    for (std::size_t i = 0; i < kTransientWindow; ++i)
      window[i] = std::abs(r[begin + i] - s.median);
    auto mid = window.begin() + kTransientWindow / 2;
    std::nth_element(window.begin(), mid, window.end());
    if (*mid > kTransientFactor * s.sigma)
      for (std::size_t i = begin; i < begin + kTransientWindow; ++i)
        flagged[i] = flagged[i] || std::abs(r[i] - s.median) > kTransientSampleSigmas * s.sigma;
  }
  return flagged;
}

}  // namespace

TailScreen screenTails(const std::vector<Eigen::Vector3d>& samples, const EllipsoidEstimate& fit) {
  TailScreen t;
  const std::vector<double> r = residualsOf(samples, fit.hardIron, fit.softIron, fit.fieldStrength);
  const Spread s = robustSpread(r);
  std::size_t beyond = 0;
  for (double x : r) beyond += std::abs(x - s.median) > kOutlierSigmas * s.sigma;
  t.outlierFraction = static_cast<double>(beyond) / static_cast<double>(r.size());
  t.heavy = t.outlierFraction > kHeavyTailFraction;
  return t;
}

Rejection rejectedSamples(const std::vector<Eigen::Vector3d>& samples,
                          const Calibration& calibration, const std::vector<double>& time) {
  Rejection out;
  const std::vector<double> r =
      residualsOf(samples, calibration.hardIron, calibration.softIron, calibration.fieldStrength);
  const Spread s = robustSpread(r);
  const std::vector<bool> transient = transientSamples(r, s);
  out.rejected.assign(samples.size(), false);
  const bool seconds = time.size() == samples.size();
  auto at = [&](std::size_t i) { return seconds ? time[i] : static_cast<double>(i + 1); };
  std::size_t last = 0;
  for (std::size_t i = 0; i < r.size(); ++i) {
    if (!(std::abs(r[i] - s.median) > kOutlierSigmas * s.sigma) && !transient[i]) continue;
    out.rejected[i] = true;
    ++out.count;
    if (!out.ranges.empty() && i - last <= kRangeMergeGap) {
      out.ranges.back().end = at(i);
      ++out.ranges.back().samples;
    } else {
      out.ranges.push_back({at(i), at(i), 1});
    }
    last = i;
  }
  out.fraction = static_cast<double>(out.count) / static_cast<double>(samples.size());
  std::stable_sort(out.ranges.begin(), out.ranges.end(),
                   [](const auto& a, const auto& b) { return a.end - a.begin > b.end - b.begin; });
  return out;
}

std::string describeRanges(const std::vector<RejectedRange>& ranges, bool seconds,
                           std::size_t count) {
  std::string s;
  char text[96];
  for (std::size_t i = 0; i < ranges.size() && i < count; ++i) {
    if (seconds)
      std::snprintf(text, sizeof text, "%s%.1f-%.1f s", i ? ", " : "", ranges[i].begin,
                    ranges[i].end);
    else
      std::snprintf(text, sizeof text, "%s%s%.0f-%.0f", i ? ", " : "", i ? "" : "samples ",
                    ranges[i].begin, ranges[i].end);
    s += text;
  }
  if (ranges.size() > count) s += " and " + std::to_string(ranges.size() - count) + " more";
  return s;
}

}  // namespace magcal
