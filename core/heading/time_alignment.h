#pragma once
// Alignment of two streams recorded on different clocks (the AHRS and the reference IMU): the
// offset is found by cross-correlating their angular rates, refined below one sample by a parabola
// through the correlation peak, and the reference heading is then resampled onto the AHRS
// timestamps with wrap-safe interpolation.
//
// Sign convention: offsetS > 0 means the reference lags, i.e. an event the AHRS stamps t is
// stamped t + offsetS by the reference. The aligned reference at AHRS time t is ref(t + offsetS).
#include <vector>

#include "core/common/time_series.h"

namespace magcal::heading {

struct AlignmentOptions {
  double maxOffsetS = 2.0;  ///< search range, +-
  double smoothingS = 0.1;  ///< boxcar applied to both rate signals before correlating
};

struct AlignmentResult {
  double offsetS = 0;      ///< see the sign convention above
  double correlation = 0;  ///< normalized cross-correlation at the peak, -1..1
  double confidence = 0;   ///< 0..1: peak correlation times its margin over the best rival peak
  double sampleIntervalS = 0;
  bool valid = false;  ///< false when the signals do not overlap or carry no motion
};

/// Estimates the offset between rate signals a(ta) (AHRS) and r(tr) (reference). NaN samples are
/// treated as gaps. Both signals must be in the same unit (e.g. heading rate in deg/s).
[[nodiscard]] AlignmentResult estimateOffset(const std::vector<double>& ta,
                                             const std::vector<double>& a,
                                             const std::vector<double>& tr,
                                             const std::vector<double>& r,
                                             const AlignmentOptions& options = {});

/// Median sample interval (core/common/time_series.h).
using magcal::medianInterval;

/// Heading rate (deg/s) of a heading series (deg), by central differences of the unwrapped heading.
[[nodiscard]] std::vector<double> headingRateDegS(const std::vector<double>& t,
                                                  const std::vector<double>& headingDeg);

/// Linear interpolation of a series at query times; NaN outside its range or next to NaN samples.
[[nodiscard]] std::vector<double> resampleLinear(const std::vector<double>& t,
                                                 const std::vector<double>& v,
                                                 const std::vector<double>& query);

/// Reference heading (deg, 0..360) at each AHRS time tq: ref(tq + offsetS), interpolated along the
/// shorter arc (359 -> 1 passes through 0); NaN where the reference does not cover tq + offsetS.
[[nodiscard]] std::vector<double> resampleHeadingDeg(const std::vector<double>& tRef,
                                                     const std::vector<double>& headingDeg,
                                                     const std::vector<double>& tq, double offsetS);

}  // namespace magcal::heading
