#include "device/stream/pre_connect_gaps.h"

#include <cmath>

namespace magcal::device {

void PreConnectGapFilter::observe(const Sample& s, std::uint64_t lostFrames,
                                  std::uint64_t counterGaps) {
  if (!firstHostTime_) firstHostTime_ = s.hostTime;
  const std::uint64_t newLost = lostFrames - lastLost_;
  const std::uint64_t newGaps = counterGaps - lastGaps_;
  if (newLost > 0 && options_.windowS > 0 && s.hostTime - *firstHostTime_ <= options_.windowS) {
    // Within the connect window a jump is history unless the device clock says the missing
    // frames span no more time than we spent waiting for them; without a device clock the window
    // alone decides.
    const bool haveClock = std::isfinite(s.deviceTime) && std::isfinite(previousDevice_);
    const bool jumped =
        !haveClock ||
        (s.deviceTime - previousDevice_) - (s.hostTime - previousHost_) > options_.clockJumpS;
    if (jumped) {
      excludedFrames_ += newLost;
      excludedGaps_ += newGaps;
    }
  }
  lastLost_ = lostFrames;
  lastGaps_ = counterGaps;
  previousHost_ = s.hostTime;
  previousDevice_ = s.deviceTime;
}

}  // namespace magcal::device
