#pragma once
// One heading per AHRS sample as it arrives: what the live dashboard and the wizard's heading
// page show, through the same steps `magcal evaluate` takes over a recording
// (prepareHeadingData, correctedHeadingDeg): the calibrated field; tilt from the robust attitude
// filter's 6D part in real time (no field, so the tilt never depends on the field being
// corrected; over a recording this is exactly heading::robustTilt with offline = false, i.e.
// prepareHeadingData with TiltSource::kRobust real time); the instantaneous tilt-compensated
// heading plus declination (heading::magneticHeadingDeg); and, when a trained correction is set,
// the correction that HeadingModel::correctionDeg gives for the same input. A recording's
// offline default (combinedTilt) also sees the future, which a live display cannot.
// Without a gyro the tilt is the accelerometer averaged over the last second.
#include <Eigen/Core>
#include <deque>
#include <optional>
#include <vector>

#include "core/calibration/calibration.h"
#include "core/heading/frames.h"
#include "core/heading/robust_attitude_filter.h"
#include "core/heading/robust_attitude_tilt.h"
#include "core/neural/heading_model.h"

namespace magcal::evaluation {

struct LiveHeadingSample {
  double magneticDeg = 0;   ///< tilt-compensated heading of the calibrated field + declination
  double correctedDeg = 0;  ///< magneticDeg + the correction (equal without one)
  bool corrected = false;   ///< a trained correction was applied
  bool converged = false;   ///< the tilt filter has settled (always true without a gyro)
  heading::Tilt tilt;
};

class LiveHeading {
 public:
  /// periodS: the stream's nominal sample period, which sets the filter's coefficients (the
  /// time stamps still give each step); 0: the median of the first kPeriodSteps steps, the
  /// samples before it are held and then run through the filter.
  explicit LiveHeading(Calibration calibration = {}, double declinationDeg = 0.0,
                       double periodS = 0.0,
                       heading::RobustTiltOptions options = realTimeOptions());
  static constexpr std::size_t kPeriodSteps = 10;

  void setCalibration(const Calibration& calibration) { calibration_ = calibration; }
  void setDeclination(double declinationDeg) { declinationDeg_ = declinationDeg; }
  /// A trained correction (the network of `magcal train`, or the wizard's); nullopt removes it.
  void setCorrection(std::optional<neural::HeadingModel> model) { model_ = std::move(model); }
  /// Forgets the tilt filter's state (a new stream, a gap in the data).
  void reset();

  /// One AHRS sample (t in s, ascending; vectors body FRD; gyro rad/s, the rate sampled at
  /// t, which the robust filter's two-sample step integrates). Empty for a sample that cannot give a heading (not finite, zero, time going back)
  /// and for the samples with a gyro held until the period is known (periodS = 0). Use the
  /// device's clock when there is one: host arrival times bunch up (a fast replay delivers a
  /// whole recording at once) and the gyro is integrated over these steps. A clock that jumps
  /// back by more than 1 s starts a new stream.
  std::optional<LiveHeadingSample> update(double t, const Eigen::Vector3d& mag,
                                          const Eigen::Vector3d& acc,
                                          const std::optional<Eigen::Vector3d>& gyr);

  [[nodiscard]] static heading::RobustTiltOptions realTimeOptions() {
    heading::RobustTiltOptions o;
    o.offline = false;
    return o;
  }

 private:
  std::optional<heading::Tilt> tiltOf(double t, const Eigen::Vector3d& acc,
                                      const std::optional<Eigen::Vector3d>& gyr, bool& converged);

  Calibration calibration_;
  double declinationDeg_;
  heading::RobustTiltOptions options_;
  std::optional<neural::HeadingModel> model_;
  std::optional<heading::RobustAttitudeFilter> filter_;
  double periodS_;
  std::vector<heading::ImuSample> held_;  ///< until the period is known
  std::optional<double> t0_, lastT_;
  std::deque<std::pair<double, Eigen::Vector3d>> accWindow_;  ///< no gyro: the last second
  Eigen::Vector3d accSum_ = Eigen::Vector3d::Zero();
};

}  // namespace magcal::evaluation
