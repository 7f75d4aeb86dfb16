#pragma once
// From a recording of the AHRS and the reference to aligned heading data: calibrate the field, run
// a tilt filter (tilt for heading comes from a filter, not from the raw accelerometer, whose step
// accelerations tilt an estimate by degrees), form the instantaneous tilt-compensated magnetic
// heading (what the corrections map; never a heading that went through a filter's heading state,
// which smears a heading-dependent error over the seconds the filter remembers it), find the clock
// offset between the streams from their heading rates, and resample the reference heading onto the
// AHRS timestamps.
//
// The default tilt source averages the complementary filter and the robust attitude filter's 6D
// part (gyro and accelerometer only, no forward speed assumed) and refines the average with a
// bounded horizontal velocity (velocity_aided_tilt.h), so the defaults hold for any motion,
// sustained accelerations included; the EKF presets remain as options.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/calibration/calibration.h"
#include "core/heading/attitude_ekf.h"
#include "core/heading/complementary_tilt.h"
#include "core/heading/robust_attitude_tilt.h"
#include "core/heading/time_alignment.h"
#include "core/neural/heading_model.h"

namespace magcal::evaluation {

/// Two streams, each on its own timestamps. All vectors in body FRD.
struct HeadingRecording {
  std::string source = "input";             ///< for error messages (file name)
  std::string referenceName = "reference";  ///< column name, for error messages
  std::vector<double> t;                    ///< AHRS times, s, ascending
  std::vector<Eigen::Vector3d> mag;         ///< raw field
  std::vector<Eigen::Vector3d> acc;         ///< specific force
  std::vector<Eigen::Vector3d> gyr;         ///< rad/s; empty when the AHRS has no gyro
  std::vector<double> tRef;                 ///< reference times, s, ascending
  std::vector<double> refHeadingDeg;        ///< reference heading, 0..360 clockwise from north
};

enum class TiltSource {
  /// combinedTilt: the complementary and the robust filter's down averaged (default; any
  /// motion, no assumed speed; robust_attitude_tilt.h says how the weight was chosen)
  kCombined,
  kComplementary,  ///< complementaryTilt alone
  /// robustTilt: the robust attitude filter's 6D part alone, offline. Not the default: on the
  /// family (seeds 1-3, 300 s each) its tilt RMS is 0.14-1.67 deg against the complementary
  /// filter's 0.12-0.61, worse on every member but turning on the spot.
  kRobust,
  kEkf,  ///< the EKF's tilt with `ekf` (presets: --motion walk / handheld)
};

struct HeadingDataOptions {
  /// Recordings are processed whole, so the filters run as smoothers.
  HeadingDataOptions() : ekf(heading::EkfOptions::walking()) { ekf.smooth = true; }
  TiltSource tiltSource = TiltSource::kCombined;
  heading::CombinedTiltOptions combined;            ///< kCombined
  heading::RobustTiltOptions robust;                ///< kRobust
  heading::ComplementaryTiltOptions complementary;  ///< kComplementary
  /// When set, replaces tiltSource (another filter behind the same interface).
  heading::TiltFilterFn tiltFilter;
  heading::EkfOptions ekf;  ///< for TiltSource::kEkf
  heading::AlignmentOptions alignment;
  bool alignTime = true;  ///< false: use fixedOffsetS
  double fixedOffsetS = 0.0;
  double declinationDeg = 0.0;  ///< added to magnetic heading (true heading from WMM)
};

struct HeadingData {
  std::vector<double> t;
  std::vector<double> referenceDeg;        ///< aligned; NaN where the reference has no value
  std::vector<double> magneticHeadingDeg;  ///< tilt-compensated, calibrated, + declination
  std::vector<neural::HeadingInput> inputs;
  std::vector<double> filterHeadingDeg;  ///< the EKF's own heading (EKF tilt source only)
  std::vector<bool> converged;           ///< the tilt filter had settled (true without gyro)
  std::vector<bool> usable;              ///< reference present and tilt converged
  std::size_t unconvergedSamples = 0;    ///< samples with a reference left out as not converged
  heading::AlignmentResult alignment;
};

/// Throws magcal::InputError(source, 0, ...) when the reference is missing, constant or never
/// overlaps the AHRS time range, or when the streams are too short.
[[nodiscard]] HeadingData prepareHeadingData(const HeadingRecording& recording,
                                             const Calibration& calibration,
                                             const HeadingDataOptions& options = {});

}  // namespace magcal::evaluation
