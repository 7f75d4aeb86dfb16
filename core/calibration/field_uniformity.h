#pragma once
// Field uniformity over the motion: is the field the calibration sees the same field
// everywhere the unit went? A sensor-fixed error (hard and soft iron, what a calibration can
// remove) leaves the angle between the calibrated field and gravity (the dip) constant; a
// disturbance fixed in the room (a magnet or iron near the rig) changes it with the unit's
// position, and no calibration fitted on such data holds elsewhere (BROAD 28, fitted on its
// movement phase, made heading on BROAD 04 1.09-1.30x worse than raw).
//
// Judged on the samples without motion acceleration (|a| within kStillAccelTolerance of its
// median): there the accelerometer shows gravity, so the dip's spread is noise, the
// magnetometer-to-accelerometer lag while turning, and what the field does. The unit is rarely
// still on such recordings (BROAD 28: 2-38 samples turn slower than 0.5-2 rad/s), so turning
// samples are kept and the limit allows for the lag (fast rotation, BROAD 06: 8.6 deg).
#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "core/calibration/calibration.h"
#include "core/calibration/fit.h"

namespace magcal {

/// No motion acceleration: specific force within 3 % of its median magnitude (0.3 m/s^2 at 1 g).
constexpr double kStillAccelTolerance = 0.03;
/// Fewer such samples than this (3.5 s at 28.6 Hz) leave the dip spread unjudged.
constexpr std::size_t kMinStillSamples = 100;
/// Refuse when the dip spread (1 sigma) on those samples exceeds this. Measured on the chosen
/// fit (core_calibration_broad_trials_test, DISABLED_Uniformity): BROAD clean slow trials 01 3.8,
/// 02 3.0, 03 4.1, 04 3.5 deg, fast rotation 06 8.6 (lag while turning); attached magnets 32 5.1,
/// 33 6.7, 34 7.8; stationary magnet 28 16.5 on its inliers. Chosen after seeing 28 and 06 (1.4x
/// above 06, 1.4x below 28), so BROAD does not test it independently; simulated clean tumble and
/// tilt30 on held-out seeds (no motion acceleration) stay below 1.6 deg.
constexpr double kDipSpreadFailDeg = 12.0;

struct DipConstancy {
  std::size_t stillSamples = 0;
  double spreadDeg = 0.0;  ///< 1 sigma of the dip on the samples without motion acceleration
  double medianDeg = 0.0;
  bool judged = false;  ///< enough samples without motion acceleration
  /// Judged samples whose dip departs from the median by more than kDipSpreadFailDeg,
  /// grouped into ranges (time stamps, or 1-based sample numbers), longest first.
  std::vector<RejectedRange> departures;
};

/// `excluded`: samples already rejected as outliers (not judged), or null.
DipConstancy dipConstancyWithoutMotion(const Calibration& calibration,
                                       const std::vector<Eigen::Vector3d>& samples,
                                       const FitOptions& options,
                                       const std::vector<bool>* excluded);

/// Adds the refusal to `result.verdict` when the dip spread exceeds kDipSpreadFailDeg.
void judgeFieldUniformity(FitResult& result, const std::vector<Eigen::Vector3d>& samples,
                          const FitOptions& options, const std::vector<bool>* excluded);

}  // namespace magcal
