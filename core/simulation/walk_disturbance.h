#pragma once
// Sensor synthesis shared by the heading scenarios (walk, walk-linear, turntable): the field a
// magnetometer sees with a soft-iron piece beside it, and the recording both devices would make.
//
// The saturating piece: a small soft-iron part magnetised along its own axis u by the field there,
// with a magnetisation that saturates (tanh): d = maxField * tanh((u . m) / saturation) * v.
// Because u has a vertical component, the deviation it causes depends on tilt as well as on
// heading, and the saturation puts harmonics into it that a 5-coefficient deviation table cannot
// represent.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

#include "core/calibration/calibration.h"

namespace magcal::sim {

struct HeadingDisturbance {
  enum class Kind { kSaturating, kLinear, kNone } kind = Kind::kSaturating;
  Eigen::Vector3d axis = Eigen::Vector3d(1.0, 0.35, 0.5).normalized();        ///< u, body FRD
  Eigen::Vector3d direction = Eigen::Vector3d(0.55, 0.8, 0.25).normalized();  ///< v, body FRD
  double maxField = 4.0;                                                      ///< uT
  double saturation = 15.0;  ///< uT of u . m where the piece is ~76 % saturated
  /// kLinear: d = linear * m (a residual soft iron the ellipsoid calibration did not remove).
  Eigen::Matrix3d linear =
      (Eigen::Matrix3d() << 0.04, 0.02, 0.0, 0.02, -0.03, 0.0, 0.0, 0.0, 0.0).finished();

  [[nodiscard]] Eigen::Vector3d operator()(const Eigen::Vector3d& trueField) const;
};

/// A heading-correction recording with its truth. Times of both streams are the rows' t; the
/// reference heading in a row is what the reference reported then, i.e. the true heading
/// `referenceLagS` earlier (plus noise).
struct HeadingScenario {
  std::vector<double> t;
  std::vector<Eigen::Vector3d> mag;  ///< raw field, uT
  std::vector<Eigen::Vector3d> acc;  ///< specific force, m/s^2
  std::vector<Eigen::Vector3d> gyr;  ///< rad/s
  std::vector<double> refHeadingDeg;
  std::vector<double> trueHeadingDeg;
  std::vector<double> trueRollDeg, truePitchDeg;
  Calibration calibration;  ///< the linear calibration of the unit (truth): what `magcal fit` finds
  double referenceLagS = 0;
};

struct SensorNoise {
  double magNoise = 0.3;                                            ///< uT per axis
  double accNoise = 0.15;                                           ///< m/s^2 per axis
  double gyroNoise = 0.003;                                         ///< rad/s per axis and sample
  Eigen::Vector3d gyroBias = Eigen::Vector3d(0.01, -0.008, 0.005);  ///< rad/s
  /// The gyro reports the rate at the sample's instant, as a MEMS gyro sampled by an AHRS does
  /// (BROAD's recordings, the MPU/LSM parts behind MotionCal): here the mean of the rates over the
  /// intervals before and after it. false: the mean rate over the interval ending at the sample,
  /// as an integrating gyro (delta angles) reports it; the simulations before session 8 did that,
  /// which favoured filters that integrate the end sample over the whole step.
  bool instantaneousGyro = true;
  /// The gyro reads gyroResponse * rate: scale factors on the diagonal, axis misalignment off it.
  Eigen::Matrix3d gyroResponse = Eigen::Matrix3d::Identity();
  double refHeadingNoiseDeg = 0.2;
  double fieldStrength = 50.0;  ///< uT
  double dipDeg = 60.0;
};

/// Synthesises the recording of a body moving along `attitude` (FRD to NED, sampled at t) with
/// world-frame linear accelerations `linearAccNed` (may be empty): gyro from consecutive attitudes,
/// specific force, a raw field through the disturbance and the unit's calibration, and a reference
/// heading lagging by lagS. trueHeadingAt(t) gives the body heading at any time for the lag.
/// `disturbanceScale` (empty = 1 everywhere) scales the disturbance per sample, e.g. a soft iron
/// whose permeability drifts with temperature.
[[nodiscard]] HeadingScenario synthesize(const std::vector<double>& t,
                                         const std::vector<Eigen::Quaterniond>& attitude,
                                         const std::vector<Eigen::Vector3d>& linearAccNed,
                                         const HeadingDisturbance& disturbance,
                                         const SensorNoise& noise, double lagS, std::uint64_t seed,
                                         const std::vector<double>& disturbanceScale = {});

/// A plausible unit calibration (hard iron and a symmetric soft iron) for the scenarios.
[[nodiscard]] Calibration scenarioCalibration();

}  // namespace magcal::sim
