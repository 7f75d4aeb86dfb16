#include "core/evaluation/heading_data.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/common/input_error.h"
#include "core/heading/angles.h"
#include "core/heading/frames.h"
#include "core/heading/time_alignment.h"

namespace magcal::evaluation {
namespace {

using heading::kDegPerRad;

// Tilt without a gyro: accelerometer averaged over one second, the best a 6-DoF-less unit can do.
std::vector<heading::Tilt> accelerometerTilt(const std::vector<double>& t,
                                             const std::vector<Eigen::Vector3d>& acc) {
  std::vector<heading::Tilt> out(t.size());
  std::size_t lo = 0, hi = 0;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < t.size(); ++i) {
    while (hi < t.size() && t[hi] <= t[i] + 0.5) sum += acc[hi++];
    while (t[lo] < t[i] - 0.5) sum -= acc[lo++];
    out[i] = heading::tiltFromAccelerometer(sum / double(hi - lo));
  }
  return out;
}

/// A reference dropout longer than this many of its median sample intervals is not bridged by
/// interpolation: its samples get no reference (neither for training nor for judging). A missed
/// sample or two is bridged; 5 intervals is 0.1 s for a 50 Hz reference, where a hand-held turn
/// of 200 deg/s bends by a few degrees, and a 2 s optical dropout (BROAD) is 100 of them.
constexpr double kMaxBridgedGapIntervals = 5.0;

struct GappedReference {
  std::vector<double> t, deg;  ///< the reference with a NaN row inside every long gap
};

GappedReference withGapsMarked(const std::vector<double>& t, const std::vector<double>& deg) {
  const double interval = heading::medianInterval(t);
  if (interval <= 0) return {t, deg};
  const double longest = kMaxBridgedGapIntervals * interval;
  GappedReference g;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (i > 0 && t[i] - t[i - 1] > longest)
      g.t.push_back(0.5 * (t[i] + t[i - 1])), g.deg.push_back(NAN);
    g.t.push_back(t[i]), g.deg.push_back(deg[i]);
  }
  return g;
}

}  // namespace

HeadingData prepareHeadingData(const HeadingRecording& rec, const Calibration& cal,
                               const HeadingDataOptions& o) {
  const std::size_t n = rec.t.size();
  if (n < 20 || rec.mag.size() != n || rec.acc.size() != n)
    throw InputError(rec.source, 0, "needs at least 20 AHRS samples with field and accelerometer");
  const bool haveGyro = rec.gyr.size() == n;
  std::vector<double> tRef, ref;
  for (std::size_t i = 0; i < rec.tRef.size() && i < rec.refHeadingDeg.size(); ++i)
    if (std::isfinite(rec.refHeadingDeg[i]) && std::isfinite(rec.tRef[i]))
      tRef.push_back(rec.tRef[i]), ref.push_back(rec.refHeadingDeg[i]);
  if (ref.size() < 2)
    throw InputError(rec.source, 0, "reference column '" + rec.referenceName + "' has no values");
  double spread = 0;
  for (double r : ref) spread = std::max(spread, std::abs(heading::wrap180(r - ref.front())));
  if (spread < 1e-6)
    throw InputError(rec.source, 0,
                     "reference column '" + rec.referenceName + "' is constant (" +
                         std::to_string(ref.front()) + " deg): nothing to align or train on");
  if (tRef.back() < rec.t.front() || tRef.front() > rec.t.back())
    throw InputError(
        rec.source, 0,
        "reference column '" + rec.referenceName + "' (t " + std::to_string(tRef.front()) + ".." +
            std::to_string(tRef.back()) + " s) never overlaps the AHRS time range (" +
            std::to_string(rec.t.front()) + ".." + std::to_string(rec.t.back()) + " s)");

  const GappedReference gapped = withGapsMarked(tRef, ref);
  HeadingData d;
  d.t = rec.t;
  std::vector<Eigen::Vector3d> field(n);
  for (std::size_t i = 0; i < n; ++i) field[i] = cal.apply(rec.mag[i]);

  std::vector<heading::Tilt> tilt;
  std::vector<double> ahrsRate;
  d.converged.assign(n, true);
  if (haveGyro && (o.tiltFilter || o.tiltSource != TiltSource::kEkf)) {
    const heading::TiltTrack track =
        o.tiltFilter ? o.tiltFilter(rec.t, rec.gyr, rec.acc)
        : o.tiltSource == TiltSource::kCombined
            ? heading::combinedTilt(rec.t, rec.gyr, rec.acc, o.combined)
        : o.tiltSource == TiltSource::kRobust
            ? heading::robustTilt(rec.t, rec.gyr, rec.acc, o.robust)
            : heading::complementaryTilt(rec.t, rec.gyr, rec.acc, o.complementary);
    if (track.tilt.size() != n || track.verticalRateRadS.size() != n || track.converged.size() != n)
      throw std::logic_error("tilt filter returned a track of the wrong length");
    tilt = track.tilt;
    d.converged = track.converged;
    ahrsRate.resize(n);
    for (std::size_t i = 0; i < n; ++i) ahrsRate[i] = track.verticalRateRadS[i] * kDegPerRad;
  } else if (haveGyro) {
    const heading::EkfTrack track = heading::runEkf(rec.t, rec.gyr, rec.acc, field, o.ekf);
    tilt = track.tilt;
    d.filterHeadingDeg = track.headingDeg;
    ahrsRate.resize(n);
    for (std::size_t i = 0; i < n; ++i)
      ahrsRate[i] = (track.attitude[i] * rec.gyr[i]).z() * kDegPerRad;  // about world down
  } else {
    tilt = accelerometerTilt(rec.t, rec.acc);
  }
  d.magneticHeadingDeg.resize(n);
  d.inputs.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    d.magneticHeadingDeg[i] =
        heading::wrap360(heading::magneticHeadingDeg(field[i], tilt[i]) + o.declinationDeg);
    d.inputs[i] = {d.magneticHeadingDeg[i], tilt[i].rollRad, tilt[i].pitchRad, field[i]};
  }
  if (!haveGyro) ahrsRate = heading::headingRateDegS(rec.t, d.magneticHeadingDeg);

  if (o.alignTime) {
    // A gyro sample is the rate at its timestamp (a sampled MEMS gyro, as the tilt filters
    // integrate it: attitude_steps.h, stepRates), and the heading rate from the field is a
    // centred difference, so both rates belong to the sample's own time.
    d.alignment = heading::estimateOffset(
        rec.t, ahrsRate, gapped.t, heading::headingRateDegS(gapped.t, gapped.deg), o.alignment);
    if (!d.alignment.valid) d.alignment.offsetS = 0.0;
  } else {
    d.alignment.offsetS = o.fixedOffsetS;
  }
  d.referenceDeg = heading::resampleHeadingDeg(gapped.t, gapped.deg, rec.t, d.alignment.offsetS);
  d.usable.resize(n);
  std::size_t covered = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const bool referenced = std::isfinite(d.referenceDeg[i]);
    d.usable[i] = referenced && d.converged[i];
    d.unconvergedSamples += referenced && !d.converged[i];
    covered += referenced;
  }
  if (covered == 0)
    throw InputError(rec.source, 0,
                     "reference column '" + rec.referenceName +
                         "' never overlaps the AHRS time range after aligning the clocks");
  if (covered == d.unconvergedSamples)
    throw InputError(rec.source, 0,
                     "the tilt filter never converged: the recording (" +
                         std::to_string(rec.t.back() - rec.t.front()) +
                         " s) is too short; record at least " +
                         std::to_string(o.complementary.settleS) + " s");
  return d;
}

}  // namespace magcal::evaluation
