#include "core/heading/time_alignment.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/heading/angles.h"

namespace magcal::heading {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::vector<double> boxcar(const std::vector<double>& v, int half) {
  if (half <= 0) return v;
  std::vector<double> out(v.size(), kNaN);
  for (std::size_t i = 0; i < v.size(); ++i) {
    double s = 0;
    int n = 0;
    for (long j = long(i) - half; j <= long(i) + half; ++j)
      if (j >= 0 && j < long(v.size()) && std::isfinite(v[j])) s += v[j], ++n;
    if (n > 0 && std::isfinite(v[i])) out[i] = s / n;
  }
  return out;
}

// Normalized correlation of a[i] with r[i + lag] over the samples both have.
double correlationAt(const std::vector<double>& a, const std::vector<double>& r, long lag) {
  double sa = 0, sr = 0, saa = 0, srr = 0, sar = 0;
  long n = 0;
  for (long i = std::max(0L, -lag); i < long(a.size()) && i + lag < long(r.size()); ++i) {
    const double x = a[i], y = r[i + lag];
    if (!std::isfinite(x) || !std::isfinite(y)) continue;
    sa += x, sr += y, saa += x * x, srr += y * y, sar += x * y, ++n;
  }
  if (n < 10) return kNaN;
  const double cov = sar - sa * sr / n, va = saa - sa * sa / n, vr = srr - sr * sr / n;
  if (va <= 0 || vr <= 0) return kNaN;
  return cov / std::sqrt(va * vr);
}

}  // namespace

std::vector<double> resampleLinear(const std::vector<double>& t, const std::vector<double>& v,
                                   const std::vector<double>& query) {
  std::vector<double> out(query.size(), kNaN);
  if (t.size() < 2) return out;
  for (std::size_t k = 0; k < query.size(); ++k) {
    const double q = query[k];
    if (!(q >= t.front() && q <= t.back())) continue;
    auto it = std::upper_bound(t.begin(), t.end(), q);
    std::size_t j = std::size_t(it - t.begin());
    if (j == 0) j = 1;
    if (j >= t.size()) j = t.size() - 1;
    const double t0 = t[j - 1], t1 = t[j];
    const double w = t1 > t0 ? (q - t0) / (t1 - t0) : 0.0;
    out[k] = v[j - 1] + w * (v[j] - v[j - 1]);  // NaN neighbours give NaN
  }
  return out;
}

std::vector<double> headingRateDegS(const std::vector<double>& t,
                                    const std::vector<double>& headingDeg) {
  std::vector<double> rate(t.size(), kNaN);
  for (std::size_t i = 1; i + 1 < t.size(); ++i) {
    const double dt = t[i + 1] - t[i - 1];
    if (dt > 0) rate[i] = wrap180(headingDeg[i + 1] - headingDeg[i - 1]) / dt;
  }
  return rate;
}

std::vector<double> resampleHeadingDeg(const std::vector<double>& tRef,
                                       const std::vector<double>& headingDeg,
                                       const std::vector<double>& tq, double offsetS) {
  // Unwrap (segment-wise across NaN gaps), interpolate, wrap again.
  std::vector<double> cont(headingDeg.size(), kNaN);
  double last = kNaN;
  for (std::size_t i = 0; i < headingDeg.size(); ++i) {
    if (!std::isfinite(headingDeg[i])) {
      last = kNaN;
      continue;
    }
    cont[i] = std::isfinite(last) ? last + wrap180(headingDeg[i] - last) : headingDeg[i];
    last = cont[i];
  }
  std::vector<double> shifted(tq.size());
  for (std::size_t i = 0; i < tq.size(); ++i) shifted[i] = tq[i] + offsetS;
  std::vector<double> out = resampleLinear(tRef, cont, shifted);
  for (double& h : out)
    if (std::isfinite(h)) h = wrap360(h);
  return out;
}

AlignmentResult estimateOffset(const std::vector<double>& ta, const std::vector<double>& a,
                               const std::vector<double>& tr, const std::vector<double>& r,
                               const AlignmentOptions& options) {
  AlignmentResult result;
  const double dt = medianInterval(ta);
  if (dt <= 0 || tr.size() < 2 || ta.size() < 2) return result;
  result.sampleIntervalS = dt;
  // One uniform grid spanning both streams; each signal is NaN where it has no data.
  const double t0 = std::min(ta.front(), tr.front()), t1 = std::max(ta.back(), tr.back());
  const std::size_t n = std::size_t((t1 - t0) / dt) + 1;
  std::vector<double> grid(n);
  for (std::size_t i = 0; i < n; ++i) grid[i] = t0 + double(i) * dt;
  const int half = int(std::lround(0.5 * options.smoothingS / dt));
  const std::vector<double> ga = boxcar(resampleLinear(ta, a, grid), half);
  const std::vector<double> gr = boxcar(resampleLinear(tr, r, grid), half);

  const long maxLag = long(std::ceil(options.maxOffsetS / dt));
  std::vector<double> c(2 * maxLag + 1, kNaN);
  long best = -1;
  for (long l = -maxLag; l <= maxLag; ++l) {
    c[l + maxLag] = correlationAt(ga, gr, l);
    if (std::isfinite(c[l + maxLag]) && (best < 0 || c[l + maxLag] > c[best])) best = l + maxLag;
  }
  if (best < 0 || !(c[best] > 0)) return result;

  double frac = 0;
  if (best > 0 && best + 1 < long(c.size()) && std::isfinite(c[best - 1]) &&
      std::isfinite(c[best + 1])) {
    const double den = c[best - 1] - 2 * c[best] + c[best + 1];
    if (den < 0) frac = std::clamp(0.5 * (c[best - 1] - c[best + 1]) / den, -0.5, 0.5);
  }
  // Rival: the best correlation outside the main lobe (walk down from the peak on both sides).
  long lo = best, hi = best;
  while (lo > 0 && std::isfinite(c[lo - 1]) && c[lo - 1] <= c[lo]) --lo;
  while (hi + 1 < long(c.size()) && std::isfinite(c[hi + 1]) && c[hi + 1] <= c[hi]) ++hi;
  double rival = 0;
  for (long i = 0; i < long(c.size()); ++i)
    if ((i < lo || i > hi) && std::isfinite(c[i])) rival = std::max(rival, c[i]);
  result.offsetS = (double(best - maxLag) + frac) * dt;
  result.correlation = c[best];
  result.confidence = std::clamp(c[best] * (1.0 - rival / c[best]), 0.0, 1.0);
  result.valid = true;
  return result;
}

}  // namespace magcal::heading
