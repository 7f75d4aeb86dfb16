#pragma once
// Tilt with a bounded horizontal velocity (offline, recordings): every accelerometer-based tilt
// leans towards a sustained acceleration by about dv / (g tau), because over its time constant it
// cannot tell a speed change from gravity leaking through a tilt error. Here the specific force is
// rotated into an almost-inertial frame (the gyroscope alone, bias from `base`), integrated to a
// velocity, and a linear Kalman smoother splits that velocity into a true velocity, modelled as
// bounded and mean-reverting (Ornstein-Uhlenbeck: std `velocityStdMps`, correlation time
// `velocityCorrelationS`), and the velocity leaked through the frame's tilt error (g x tilt
// integrated, the tilt error drifting with the gyro's noise and residual bias). A speed change of
// metres per second is then explained as velocity; only a velocity that keeps growing corrects
// the tilt. No motion type and no speed is assumed. Since session 9 the filter feeds its tilt and
// bias estimates back into the frame after every update (an error-state filter), and the angle
// random walk is chosen per recording by the filter's likelihood.
#include <Eigen/Geometry>
#include <vector>

#include "core/heading/complementary_tilt.h"

namespace magcal::heading {

struct VelocityAidedTiltOptions {
  /// m/s, stationary std of each horizontal velocity component, and s, its correlation time.
  /// Chosen on family seeds 1-3 only (9 members x 300 s, tilt RMS against the truth, mean over
  /// members; the combined tilt alone 0.155 deg): std 1/2/3 m/s x 3/10/30/60/120 s gave 0.066-0.112
  /// deg, a plateau of 0.066-0.069 from 30 s on; then on the development pairs (train 1 judge 2,
  /// 2 -> 3, 3 -> 1) 2 m/s with 30 s gave mean bar margin 0.368, worst 0.882 (60 s: 0.374, 0.941;
  /// defaults without this stage 0.436, 0.989).
  double velocityStdMps = 2.0;
  double velocityCorrelationS = 30.0;
  /// m/s: white noise on the integrated velocity (step and sway oscillations, which stay bounded).
  /// 0.1-1 m/s changed the seeds 1-3 mean by < 0.001 deg.
  double velocityNoiseMps = 0.3;
  /// The velocity keeps its direction relative to the heading: a walker or a vehicle turning
  /// carries its velocity round (the centripetal acceleration), so the prior holds the speed, not
  /// the direction, and needs no forward axis. Off (velocity fixed in the almost-inertial frame),
  /// the best was 0.139 deg (2 m/s, 3 s; brisk 0.197 against the combined tilt's 0.096).
  bool velocityTurnsWithHeading = true;
  /// rad/sqrt(s): gyro angle random walk per axis (how fast the frame's tilt error may wander),
  /// used when angleRandomWalkCandidates is empty. Seeds 1-3 at 2 m/s, 60 s: 4.2e-4 0.066 deg,
  /// 2e-4 0.072, 1e-3 0.073, 2e-3 0.087 (an ideal simulated gyro).
  double angleRandomWalk = 4.2e-4;
  /// Each is tried and the one under which the integrated specific force is most likely (the
  /// filter's own marginal likelihood) is used: how far a real gyro's integration may be trusted
  /// differs by sensor and motion. The grid is the family's value and steps of about 3 above it,
  /// fixed before any figure was seen. BROAD inclination against the optical reference (deg RMS,
  /// fixed 4.2e-4 -> this, both with feedback): 01 0.92 -> 0.53, 02 0.72 -> 0.55, 03 0.71 -> 0.64,
  /// 04 1.66 -> 0.86, 06 1.80 -> 1.33, 10 0.49 -> 0.50, 15 1.71 -> 1.77, 24 1.55 -> 1.30, 26 1.13
  /// -> 0.94, 28 2.57 -> 1.49 (a grid to 5e-2 instead, without feedback: 15 2.92, 28 3.52).
  /// Family development pairs: mean bar margin 0.343 -> 0.349 (without feedback), the same
  /// members met; it keeps the family's 4.2e-4 but on hand-sway.
  std::vector<double> angleRandomWalkCandidates{4.2e-4, 1.3e-3, 4e-3, 1.2e-2};
  /// rad/s/sqrt(s): random walk of the residual gyro bias (1e-5: 0.067 instead of 0.066).
  double biasRandomWalk = 1e-6;
  double initialTiltStdRad = 0.035;   ///< 2 deg around the base tilt at the first sample
  double initialBiasStdRadS = 0.002;  ///< 0.11 deg/s, residual after the base filter's bias
  double gravity = 9.81;
  /// As ComplementaryTiltOptions::twoSampleIntegration: each step turns by the mean of its two
  /// end gyro samples.
  bool twoSampleIntegration = true;
  /// Put the filtered tilt error and residual bias into the frame after every update (an
  /// error-state filter), so the linear error model holds however far the gyro's integration
  /// strays. Off: the frame is the gyro alone, as before session 9. BROAD inclination, deg RMS
  /// (off -> on, likelihood-chosen angle random walk): 28 3.13 -> 1.49 (violent motion, the
  /// 28.57 Hz gyro picked from 285.7 Hz without an anti-alias filter), 01 0.61 -> 0.53, 04 0.89
  /// -> 0.86, the other seven within 0.01. Family development pairs: mean margin 0.349 either
  /// way, worst 0.919 -> 0.823.
  bool feedback = true;
  /// Weight of this estimate in the output's direction of down (the rest: the base tilt), 0 = off.
  /// On seeds 1-3 weight 1 is better than the base on every member (0.8: 0.072 mean, 1: 0.066 at
  /// 60 s). On by default since session 8, together with HeadingModelOptions::ensembleSize 3:
  /// chosen on the development pairs of seeds 1-6 (`bench/family_margins --pairs dev6`: members
  /// meeting the bar per pair 9 9 8 8 9 8 against 8 8 8 8 8 7 with neither), then run once on the
  /// held-out seeds 12, 22, 32: 8 / 8 / 8 (docs/heading-and-network.md, "Fourth attempt").
  double weight = 1.0;
};

/// `base` (with its gyroBias) gives the initial tilt, the gyro bias and the converged flags.
/// Offline: the forward filter of VelocityAidedTiltFilter, then a Rauch-Tung-Striebel smoother.
[[nodiscard]] TiltTrack velocityAidedTilt(const std::vector<double>& t,
                                          const std::vector<Eigen::Vector3d>& gyr,
                                          const std::vector<Eigen::Vector3d>& acc,
                                          const TiltTrack& base,
                                          const VelocityAidedTiltOptions& options = {});

/// The forward (causal) filter for one angle random walk, one sample at a time: the step of
/// velocityAidedTilt's forward pass. Its own causal tilt (the frame after each
/// update) is not used for the live path: after the real-time robust filter, with one filter per
/// candidate walk and the likeliest one's tilt, it was worse than the robust filter alone on all
/// ten BROAD trials (inclination 0.47-2.02 -> 0.70-2.26 deg) and on seven of nine family members
/// (held-out seed 42, 0.24-0.35 -> 0.35-0.49 deg; better only on the vehicle 1.59 -> 0.85 and
/// mixed-linear 0.65 -> 0.54).
class VelocityAidedTiltFilter {
 public:
  static constexpr int kStates = 9;  ///< v (2), leaked velocity D (2), tilt error (2), bias (3)
  using Vec = Eigen::Matrix<double, kStates, 1>;
  using Mat = Eigen::Matrix<double, kStates, kStates>;
  /// What one update did, for the smoother.
  struct Step {
    Mat F = Mat::Identity();  ///< transition from the previous sample (identity at the first)
    Vec xp = Vec::Zero(), xf = Vec::Zero();  ///< predicted; filtered after the reset
    Mat Pp = Mat::Zero(), Pf = Mat::Zero();
    Vec injected = Vec::Zero();  ///< what the reset moved into the frame
    Eigen::Quaterniond frame = Eigen::Quaterniond::Identity();  ///< body to frame, after it
  };

  VelocityAidedTiltFilter(const VelocityAidedTiltOptions& options, double angleRandomWalk);
  /// One sample: `stepRate` the rate the step from the previous sample turns by (stepRates),
  /// `baseTilt` starts the frame at the first sample, `baseBias` the base filter's gyro bias.
  void update(double t, const Eigen::Vector3d& stepRate, const Eigen::Vector3d& acc,
              const Tilt& baseTilt, const Eigen::Vector3d& baseBias);
  [[nodiscard]] const Step& lastStep() const { return step_; }
  [[nodiscard]] double logLikelihood() const { return logLikelihood_; }

 private:
  VelocityAidedTiltOptions o_;
  double angleRandomWalk_;
  bool started_ = false;
  double lastT_ = 0;
  Eigen::Quaterniond q_ = Eigen::Quaterniond::Identity();
  Eigen::Vector2d V_ = Eigen::Vector2d::Zero();  ///< integrated horizontal specific force, m/s
  Eigen::Vector3d fedBias_ = Eigen::Vector3d::Zero();
  Vec x_ = Vec::Zero();
  Mat P_ = Mat::Zero();
  double logLikelihood_ = 0;
  Step step_;
};

}  // namespace magcal::heading
