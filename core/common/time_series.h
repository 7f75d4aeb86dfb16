#pragma once
// Helpers on time stamps that the calibration and heading modules share.
#include <algorithm>
#include <vector>

namespace magcal {

/// Median of the positive successive differences of a time series (s); 0 when there are none.
/// Repeated timestamps are skipped, so a duplicated row does not halve the figure.
[[nodiscard]] inline double medianInterval(const std::vector<double>& t) {
  std::vector<double> d;
  for (std::size_t i = 1; i < t.size(); ++i)
    if (t[i] > t[i - 1]) d.push_back(t[i] - t[i - 1]);
  if (d.empty()) return 0;
  std::nth_element(d.begin(), d.begin() + long(d.size() / 2), d.end());
  return d[d.size() / 2];
}

}  // namespace magcal
