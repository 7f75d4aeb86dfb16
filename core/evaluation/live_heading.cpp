#include "core/evaluation/live_heading.h"

#include <cmath>

#include "core/heading/angles.h"

namespace magcal::evaluation {

namespace {
constexpr double kAccWindowS = 1.0;  ///< no gyro: as prepareHeadingData's one-second average
constexpr double kClockResetS = 1.0;
}  // namespace

LiveHeading::LiveHeading(Calibration calibration, double declinationDeg, double periodS,
                         heading::RobustTiltOptions options)
    : calibration_(std::move(calibration)),
      declinationDeg_(declinationDeg),
      options_(options),
      periodS_(periodS) {
  options_.offline = false;
}

void LiveHeading::reset() {
  filter_.reset();
  held_.clear();
  t0_.reset();
  lastT_.reset();
  accWindow_.clear();
  accSum_.setZero();
}

std::optional<heading::Tilt> LiveHeading::tiltOf(double t, const Eigen::Vector3d& acc,
                                                 const std::optional<Eigen::Vector3d>& gyr,
                                                 bool& converged) {
  if (!gyr) {
    accWindow_.emplace_back(t, acc);
    accSum_ += acc;
    while (accWindow_.front().first < t - kAccWindowS) {
      accSum_ -= accWindow_.front().second;
      accWindow_.pop_front();
    }
    converged = true;
    return heading::tiltFromAccelerometer(accSum_ / double(accWindow_.size()));
  }
  const heading::ImuSample sample{t, *gyr, acc, std::nullopt};
  if (!filter_) {
    // The filter's coefficients need the sample period: the median step of the first samples
    // (as the median step of a recording), unless the stream's period is known.
    double period = periodS_;
    if (period <= 0) {
      held_.push_back(sample);
      if (held_.size() <= kPeriodSteps) return std::nullopt;
      period = heading::nominalPeriod(held_);
    }
    filter_.emplace(period, options_.filter);
    for (std::size_t i = 0; i + 1 < held_.size(); ++i) (void)filter_->update(held_[i]);
    held_.clear();
  }
  const heading::AttitudeEstimate e = filter_->update(sample);
  converged = e.tiltConverged && t - *t0_ >= options_.realTimeSettleS;
  return e.tilt();
}

std::optional<LiveHeadingSample> LiveHeading::update(double t, const Eigen::Vector3d& mag,
                                                     const Eigen::Vector3d& acc,
                                                     const std::optional<Eigen::Vector3d>& gyr) {
  if (!std::isfinite(t) || !mag.allFinite() || !acc.allFinite() || acc.squaredNorm() == 0 ||
      (gyr && !gyr->allFinite()))
    return std::nullopt;
  // A clock that jumps back by more than kClockResetS was restarted (a device reconnected): a new
  // stream. Smaller steps back are reordered or repeated samples, skipped.
  if (lastT_ && t < *lastT_ - kClockResetS) reset();
  if (lastT_ && t <= *lastT_) return std::nullopt;
  lastT_ = t;
  if (!t0_) t0_ = t;
  LiveHeadingSample out;
  const std::optional<heading::Tilt> tilt = tiltOf(t, acc, gyr, out.converged);
  if (!tilt) return std::nullopt;
  const Eigen::Vector3d field = calibration_.apply(mag);
  out.tilt = *tilt;
  out.magneticDeg = heading::wrap360(heading::magneticHeadingDeg(field, *tilt) + declinationDeg_);
  out.correctedDeg = out.magneticDeg;
  if (model_) {
    const neural::HeadingInput in{out.magneticDeg, tilt->rollRad, tilt->pitchRad, field};
    out.correctedDeg = heading::wrap360(out.magneticDeg + model_->correctionDeg(in));
    out.corrected = true;
  }
  return out;
}

}  // namespace magcal::evaluation
