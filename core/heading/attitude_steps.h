#pragma once
// Small rotation steps shared by the real-time and offline robust attitude filter.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

namespace magcal::heading {

/// Angle in [-pi, pi].
[[nodiscard]] double wrapPi(double rad);
/// Shortest rotation that takes the unit vector `up` to +z (half a turn about x if it points
/// straight down).
[[nodiscard]] Eigen::Quaterniond rotationToVertical(const Eigen::Vector3d& up);
/// Body-frame rotation of constant rate (rad/s) over dt seconds.
[[nodiscard]] Eigen::Quaterniond rotationStep(const Eigen::Vector3d& rate, double dt);
/// Body-frame rotation over dt seconds between two rate samples w0 (start) and w1 (end), the rate
/// taken as linear in between: the rotation vector (w0 + w1) dt / 2 + (w0 x w1) dt^2 / 12 (the
/// two-sample coning correction of strapdown navigation, e.g. Savage, "Strapdown inertial
/// navigation integration algorithm design", J. Guidance 21(1), 1998). The rate at one end alone
/// would put the attitude half a sample ahead, and without the cross term a rate whose axis turns
/// (coning) drifts the heading.
[[nodiscard]] Eigen::Quaterniond twoSampleStep(const Eigen::Vector3d& w0, const Eigen::Vector3d& w1,
                                               double dt);
/// The rate over each step (t[i-1], t[i]] from gyro samples taken at the instants t[i], as the
/// robust filter's two-sample step takes it to first order: the mean of the samples at the step's
/// two ends (the first sample stands for its own step). A MEMS gyro samples its rate; taking the
/// end sample for the whole step puts the attitude half a sample ahead of the accelerometer.
[[nodiscard]] std::vector<Eigen::Vector3d> stepRates(const std::vector<Eigen::Vector3d>& gyr);
/// Rotation about the vertical (z up) by angle rad.
[[nodiscard]] Eigen::Quaterniond headingRotation(double rad);

/// The filters work in a z-up world (x east, y magnetic north), where the specific force of a
/// unit at rest points along +z; this turns a body-to-z-up attitude into body-to-NED.
[[nodiscard]] Eigen::Quaterniond zUpToNed(const Eigen::Quaterniond& bodyToZUp);

}  // namespace magcal::heading
