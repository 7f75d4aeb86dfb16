#include "ui/live_statistics.h"

#include <algorithm>
#include <cmath>

namespace magcal::ui {

int LiveStatistics::binOf(double headingDeg) {
  double h = std::fmod(headingDeg + 15.0, 360.0);  // bin 0 is centred on north
  if (h < 0) h += 360.0;
  return std::min(kBins - 1, static_cast<int>(h / 30.0));
}

void LiveStatistics::add(double time, double refDeg, double errorDeg) {
  entries_.push_back({time, refDeg, errorDeg});
  while (!entries_.empty() && entries_.front().time < time - window_) entries_.pop_front();
  auto& b = bins_[static_cast<std::size_t>(binOf(refDeg))];
  ++b.n;
  b.sum += errorDeg;
  b.sumSq += errorDeg * errorDeg;
  b.maxAbs = std::max(b.maxAbs, std::abs(errorDeg));
}

void LiveStatistics::clear() {
  entries_.clear();
  bins_ = {};
}

ErrorStats LiveStatistics::windowStats() const {
  ErrorStats s;
  double sum = 0, sumSq = 0;
  for (const auto& e : entries_) {
    sum += e.error;
    sumSq += e.error * e.error;
    s.maxAbs = std::max(s.maxAbs, std::abs(e.error));
  }
  s.count = static_cast<int>(entries_.size());
  if (s.count > 0) {
    s.mean = sum / s.count;
    s.rms = std::sqrt(sumSq / s.count);
  }
  return s;
}

ErrorStats LiveStatistics::binStats(int bin) const {
  const auto& b = bins_[static_cast<std::size_t>(bin)];
  ErrorStats s;
  s.count = b.n;
  s.maxAbs = b.maxAbs;
  if (b.n > 0) {
    s.mean = b.sum / b.n;
    s.rms = std::sqrt(b.sumSq / b.n);
  }
  return s;
}

}  // namespace magcal::ui
