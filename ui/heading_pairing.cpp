#include "ui/heading_pairing.h"

#include <algorithm>

#include "core/heading/angles.h"

namespace magcal::ui {

namespace {
constexpr double kWaitS = 1.0;     // an AHRS sample waits this long for the reference to catch up
constexpr double kHistoryS = 2.0;  // reference history kept behind the oldest waiting sample
}  // namespace

void HeadingPairing::addReference(double time, double headingDeg) {
  if (!ref_.empty() && time < ref_.back().first) ref_.clear();  // a new stream (replay, reconnect)
  ref_.emplace_back(time, headingDeg);
}

void HeadingPairing::addAhrs(double time, double headingDeg) {
  if (time < latestAhrs_) pending_.clear();
  latestAhrs_ = time;
  pending_.emplace_back(time, headingDeg);
}

std::vector<HeadingPairing::Pair> HeadingPairing::take() {
  std::vector<Pair> pairs;
  while (!pending_.empty()) {
    const auto [t, h] = pending_.front();
    if (ref_.empty() || ref_.back().first < t) {
      if (latestAhrs_ - t > kWaitS) {
        pending_.pop_front();  // the reference stopped: this one is never paired
        continue;
      }
      break;
    }
    pending_.pop_front();
    auto after = std::lower_bound(ref_.begin(), ref_.end(), t,
                                  [](const auto& r, double v) { return r.first < v; });
    if (after == ref_.begin()) {
      if (after->first - t <= 1e-9)
        pairs.push_back({t, after->second, heading::wrap180(h - after->second)});
      continue;  // no reference before it
    }
    const auto before = std::prev(after);
    const double span = after->first - before->first;
    if (span > maxGap_) continue;
    const double frac = span > 0 ? (t - before->first) / span : 0.0;
    const double ref =
        heading::wrap360(before->second + heading::wrap180(after->second - before->second) * frac);
    pairs.push_back({t, ref, heading::wrap180(h - ref)});
  }
  const double keepFrom = (pending_.empty() ? latestAhrs_ : pending_.front().first) - kHistoryS;
  while (ref_.size() > 2 && ref_[1].first < keepFrom) ref_.pop_front();
  return pairs;
}

void HeadingPairing::clear() {
  ref_.clear();
  pending_.clear();
  latestAhrs_ = -1e300;
}

}  // namespace magcal::ui
