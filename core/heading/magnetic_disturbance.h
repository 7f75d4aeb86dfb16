#pragma once
// Magnetic disturbance detection of the robust attitude filter. A field sample agrees with the
// undisturbed field when its strength and dip (measured in the tilt-corrected frame, low-passed
// over 0.05 s) stay within 10 % and 10 deg of a reference that slowly follows agreeing samples.
// A field that disagrees but is itself steady while the unit turns becomes the new reference
// after some time (a new room, a calibrated-away hard iron), so a wrong first reference cannot
// lock the heading out for ever. After this idea of Laidig and Seel 2023 (section 3.4).
#include <Eigen/Core>

#include "core/heading/butterworth_lowpass.h"
#include "core/heading/robust_attitude_options.h"

namespace magcal::heading {

class MagneticDisturbanceDetector {
 public:
  MagneticDisturbanceDetector() = default;
  MagneticDisturbanceDetector(const RobustAttitudeOptions& options, double periodS);

  /// fieldWorld: the field rotated into the tilt-corrected frame (z up). turnRate: magnitude of
  /// the low-passed rate (rad/s), since only turning shows that a candidate field is stable.
  void update(const Eigen::Vector3d& fieldWorld, double turnRate);

  [[nodiscard]] bool disturbed() const { return disturbed_; }
  [[nodiscard]] double referenceNorm() const { return refNorm_; }
  [[nodiscard]] double referenceDipRad() const { return refDip_; }

 private:
  bool agrees(const Eigen::Vector2d& normDip, double norm, double dip) const;

  RobustAttitudeOptions opt_;
  double periodS_ = 1;
  double kRef_ = 0;
  ButterworthLowPass<2> normDipLp_;
  bool disturbed_ = true;  ///< nothing is known about the field at the start
  double refNorm_ = 0, refDip_ = 0;
  double undisturbedS_ = 0;
  double candidateNorm_ = -1, candidateDip_ = 0, candidateS_ = 0;
};

/// The gain schedule of the heading correction: the first-order gain 1 - exp(-T/tauMag), zero
/// while a disturbance is being rejected (for at most magMaxRejectionS, then halved), and at
/// least 1/n for the n-th field sample during the first tauMag seconds, so the heading converges
/// from any start within tauMag.
class HeadingGain {
 public:
  HeadingGain() = default;
  HeadingGain(const RobustAttitudeOptions& options, double periodS);

  /// Gain for this field sample.
  double next(bool disturbed);
  /// True once the start-up phase (gain forced to at least 1/n) is over.
  [[nodiscard]] bool settled() const { return initGain_ == 0.0; }
  /// True when the last sample was not used at all.
  [[nodiscard]] bool rejected() const { return rejected_; }

 private:
  RobustAttitudeOptions opt_;
  double periodS_ = 1, k_ = 0;
  double initGain_ = 1.0;
  /// Starts full: before a reference exists the field is used with the reduced gain.
  double rejectS_ = 0;
  bool rejected_ = false;
};

}  // namespace magcal::heading
