#include "core/calibration/field_uniformity.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "core/calibration/robust_screen.h"

namespace magcal {
namespace {

constexpr double kDeg = 57.29577951308232;
/// Departing samples this few apart (or closer) join one range.
constexpr std::size_t kDepartureMergeGap = 15;

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

std::vector<bool> gravityDominated(const FitOptions& o, std::size_t n) {
  std::vector<double> norms;
  for (const auto& a : o.accelerometer) norms.push_back(a.norm());
  const double g = median(norms);
  std::vector<bool> still(n, false);
  for (std::size_t i = 0; i < n; ++i)
    still[i] = g > 0 && std::abs(norms[i] / g - 1.0) < kStillAccelTolerance;
  return still;
}

std::string fmt(double v, int precision) {
  char text[32];
  std::snprintf(text, sizeof text, "%.*f", precision, v);
  return text;
}

}  // namespace

DipConstancy dipConstancyWithoutMotion(const Calibration& calibration,
                                       const std::vector<Eigen::Vector3d>& samples,
                                       const FitOptions& options,
                                       const std::vector<bool>* excluded) {
  DipConstancy d;
  const std::size_t n = samples.size();
  if (options.accelerometer.size() != n) return d;
  const std::vector<bool> still = gravityDominated(options, n);
  std::vector<std::size_t> index;
  std::vector<double> dip;
  for (std::size_t i = 0; i < n; ++i) {
    if (!still[i] || (excluded && (*excluded)[i])) continue;
    const Eigen::Vector3d f = calibration.apply(samples[i]);
    if (!(f.norm() > 0)) continue;
    const double s = f.normalized().dot(options.accelerometer[i].normalized());
    index.push_back(i);
    dip.push_back(std::asin(std::clamp(s, -1.0, 1.0)) * kDeg);
  }
  d.stillSamples = dip.size();
  d.judged = d.stillSamples >= kMinStillSamples;
  if (dip.empty()) return d;
  double s = 0, s2 = 0;
  for (double x : dip) {
    s += x;
    s2 += x * x;
  }
  const double k = static_cast<double>(dip.size());
  d.spreadDeg = std::sqrt(std::max(0.0, s2 / k - (s / k) * (s / k)));
  d.medianDeg = median(dip);
  const bool seconds = options.time.size() == n;
  auto at = [&](std::size_t i) { return seconds ? options.time[i] : static_cast<double>(i + 1); };
  std::size_t last = 0;
  for (std::size_t j = 0; j < dip.size(); ++j) {
    if (std::abs(dip[j] - d.medianDeg) <= kDipSpreadFailDeg) continue;
    const std::size_t i = index[j];
    if (!d.departures.empty() && i - last <= kDepartureMergeGap) {
      d.departures.back().end = at(i);
      ++d.departures.back().samples;
    } else {
      d.departures.push_back({at(i), at(i), 1});
    }
    last = i;
  }
  std::stable_sort(d.departures.begin(), d.departures.end(),
                   [](const auto& a, const auto& b) { return a.end - a.begin > b.end - b.begin; });
  return d;
}

void judgeFieldUniformity(FitResult& result, const std::vector<Eigen::Vector3d>& samples,
                          const FitOptions& options, const std::vector<bool>* excluded) {
  const DipConstancy d = dipConstancyWithoutMotion(result.calibration, samples, options, excluded);
  if (!d.judged || d.spreadDeg <= kDipSpreadFailDeg) return;
  std::string where;
  if (!d.departures.empty())
    where = "; it departs most at " +
            describeRanges(d.departures, options.time.size() == samples.size());
  result.verdict.reasons.push_back(
      "field not uniform over the motion: the dip against the accelerometer varies by " +
      fmt(d.spreadDeg, 2) + " deg (1 sigma) on " + std::to_string(d.stillSamples) +
      " samples without motion acceleration (limit " + fmt(kDipSpreadFailDeg, 1) +
      " deg), which no sensor-fixed error explains: a magnetic disturbance near the rig" + where +
      "; move away from magnets and iron and redo the motion");
}

}  // namespace magcal
