#pragma once
// What the views plot from one sample: |B|, dip and magnetic heading after the current calibration,
// and the heading a reference reports (its own heading field, or from its quaternion).
#include <optional>

#include "core/calibration/calibration.h"
#include "core/common/sample.h"

namespace magcal::ui {

/// |calibrated field| in the calibration's unit; empty without a magnetometer reading.
std::optional<double> fieldMagnitude(const Sample& s, const Calibration& calibration);
/// Inclination (deg, down positive) between the calibrated field and gravity; needs mag and acc.
std::optional<double> dipDeg(const Sample& s, const Calibration& calibration);
/// Tilt-compensated magnetic heading (deg) of the AHRS after calibration; needs mag and acc.
std::optional<double> magneticHeading(const Sample& s, const Calibration& calibration);
/// Heading the device itself reports (headingDeg, else from its body-to-ENU quaternion, else yaw).
std::optional<double> reportedHeading(const Sample& s);

}  // namespace magcal::ui
