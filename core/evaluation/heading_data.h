#pragma once
// From a recording of the AHRS and the reference to aligned heading data: calibrate the field, run
// the attitude filter (tilt for heading comes from the filter, not from the raw accelerometer,
// whose step accelerations tilt an estimate by degrees), find the clock offset between the streams
// from their heading rates, and resample the reference heading onto the AHRS timestamps.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/calibration/calibration.h"
#include "core/heading/attitude_ekf.h"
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

struct HeadingDataOptions {
  /// Recordings are processed whole, so the filter runs as a smoother; walking is the paper's case.
  HeadingDataOptions() : ekf(heading::EkfOptions::walking()) { ekf.smooth = true; }
  heading::EkfOptions ekf;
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
  std::vector<double> filterHeadingDeg;  ///< the EKF's own heading (empty without gyro)
  std::vector<bool> usable;              ///< reference present
  heading::AlignmentResult alignment;
};

/// Throws magcal::InputError(source, 0, ...) when the reference is missing, constant or never
/// overlaps the AHRS time range, or when the streams are too short.
[[nodiscard]] HeadingData prepareHeadingData(const HeadingRecording& recording,
                                             const Calibration& calibration,
                                             const HeadingDataOptions& options = {});

}  // namespace magcal::evaluation
