#include "core/heading/angles.h"

#include <cmath>
#include <limits>

namespace magcal::heading {

double wrap360(double deg) {
  double r = std::fmod(deg, 360.0);
  if (r < 0) r += 360.0;
  return r >= 360.0 ? 0.0 : r;
}

double wrap180(double deg) {
  double r = wrap360(deg + 180.0) - 180.0;
  return r;
}

double circularMeanDeg(const std::vector<double>& deg) {
  if (deg.empty()) return std::numeric_limits<double>::quiet_NaN();
  double s = 0, c = 0;
  for (double d : deg) {
    s += std::sin(d * kRadPerDeg);
    c += std::cos(d * kRadPerDeg);
  }
  return wrap360(std::atan2(s, c) * kDegPerRad);
}

std::vector<double> unwrapDeg(const std::vector<double>& deg) {
  std::vector<double> out(deg.size());
  for (std::size_t i = 0; i < deg.size(); ++i)
    out[i] = i == 0 ? deg[0] : out[i - 1] + wrap180(deg[i] - deg[i - 1]);
  return out;
}

}  // namespace magcal::heading
