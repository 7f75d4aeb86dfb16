#pragma once
// Forward speed from the turns, so that the centripetal acceleration of turning while moving can
// be removed without assuming a speed. A unit carried or driven forward along its x axis at speed
// u feels, on top of gravity, the centripetal specific force w x (u, 0, 0) = (0, w_z u, -w_y u)
// (FRD) whenever it turns. Its lateral part w_z u is regressed on the yaw rate by least squares
// with exponential forgetting, against the lateral specific force left after the gravity the
// filter predicts. Turning on the spot gives u = 0, a walker about 1.4 m/s, a car its speed; the
// estimate only learns while the unit turns, since w_z is the regressor.
//
// Not part of VQF: without it, the turns of a 5 km/h walk (90 deg in 1.5 s) leave VQF's approach
// with 1.4 deg tilt RMS on the project's walk simulation, with it 0.28 deg (same defaults on
// BROAD change the heading RMSE by at most 0.02 deg; docs/heading-and-network.md).
#include <Eigen/Core>
#include <Eigen/Geometry>  // cross product

namespace magcal::heading {

struct ForwardSpeedOptions {
  /// s: information older than this is forgotten, so the estimate follows a walker who stops or a
  /// vehicle that slows down within a few turns. Between the 5 s and 20 s tried, 10 s is the
  /// middle (tilt on the walk 0.32 / 0.28 / 0.27 deg, BROAD unchanged at all three).
  double forgettingS = 10.0;
  /// Prior: u = 0 weighs as much as this many seconds of turning at kPriorTurnRate, so a unit that
  /// hardly turns keeps VQF's behaviour (no correction).
  double priorTurnS = 1.0;
  double maxSpeed = 50.0;  ///< m/s (180 km/h): beyond is not a carried or driven unit
};

class ForwardSpeedEstimator {
 public:
  ForwardSpeedEstimator() = default;
  ForwardSpeedEstimator(const ForwardSpeedOptions& options, double periodS);

  /// rate: bias-free gyro (rad/s, FRD); lateralResidual: specific force along body y minus the
  /// gravity the current tilt predicts there (m/s^2).
  void update(const Eigen::Vector3d& rate, double lateralResidual);
  [[nodiscard]] double speed() const { return speed_; }  ///< m/s along body x
  /// Weight of the evidence, in (rad/s)^2 s; the offline mode fuses two runs with it.
  [[nodiscard]] double information() const { return sxx_ * periodS_; }
  /// The centripetal specific force w x (u, 0, 0) to remove from the accelerometer.
  [[nodiscard]] static Eigen::Vector3d centripetal(const Eigen::Vector3d& rate, double speed);

 private:
  ForwardSpeedOptions opt_;
  double periodS_ = 1, forget_ = 0, prior_ = 0;
  double sxx_ = 0, sxy_ = 0, speed_ = 0;
};

}  // namespace magcal::heading
