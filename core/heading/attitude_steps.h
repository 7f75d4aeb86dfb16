#pragma once
// Small rotation steps shared by the real-time and offline robust attitude filter.
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace magcal::heading {

/// Angle in [-pi, pi].
[[nodiscard]] double wrapPi(double rad);
/// Shortest rotation that takes the unit vector `up` to +z (half a turn about x if it points
/// straight down).
[[nodiscard]] Eigen::Quaterniond rotationToVertical(const Eigen::Vector3d& up);
/// Body-frame rotation of constant rate (rad/s) over dt seconds.
[[nodiscard]] Eigen::Quaterniond rotationStep(const Eigen::Vector3d& rate, double dt);
/// Rotation about the vertical (z up) by angle rad.
[[nodiscard]] Eigen::Quaterniond headingRotation(double rad);

/// The filters work in a z-up world (x east, y magnetic north), where the specific force of a
/// unit at rest points along +z; this turns a body-to-z-up attitude into body-to-NED.
[[nodiscard]] Eigen::Quaterniond zUpToNed(const Eigen::Quaterniond& bodyToZUp);

}  // namespace magcal::heading
