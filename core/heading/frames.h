#pragma once
// The one heading convention of the workstation and conversions to it.
//
// Body frame: x forward, y right, z down (FRD). World frame of the attitude filter: NED (magnetic
// or true north). Heading: angle of the body x axis projected on the horizontal plane, 0..360 deg
// clockwise from north. Accelerometers report specific force: a level unit at rest reads acc_z =
// -g.
//
// Reference devices report body-to-ENU quaternions (Xsens, OptiTrack/BROAD). ENU -> NED swaps x and
// y and negates z: R_ned = T * R_enu with T = [[0,1,0],[1,0,0],[0,0,-1]]. NWU -> NED negates y and
// z. A body frame with z up (FLU, as BROAD's sensor) becomes FRD by negating y and z of every
// vector. The heading of the body x axis does not depend on whether the body is FRD or FLU.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>

namespace magcal::heading {

enum class WorldFrame { kNed, kEnu, kNwu };
enum class BodyFrame { kFrd, kFlu };

/// Parses "ned", "enu" or "nwu" (as --frame options give it); throws std::invalid_argument
/// otherwise.
[[nodiscard]] WorldFrame parseWorldFrame(const std::string& name);

/// Rotation from `from` world axes to NED axes.
[[nodiscard]] Eigen::Matrix3d worldToNed(WorldFrame from);
/// Rotation from `from` body axes to FRD axes (a vector measured in FLU, re-expressed in FRD).
[[nodiscard]] Eigen::Matrix3d bodyToFrd(BodyFrame from);

/// Body(FRD)-to-NED quaternion from a body-to-`world` quaternion whose body frame is `body`.
[[nodiscard]] Eigen::Quaterniond toFrdNed(const Eigen::Quaterniond& bodyToWorld, WorldFrame world,
                                          BodyFrame body = BodyFrame::kFrd);

/// Heading (deg, 0..360) of the body x axis for a body(FRD)-to-NED rotation.
[[nodiscard]] double headingDeg(const Eigen::Quaterniond& frdToNed);
/// Heading of the body x axis from a body-to-ENU quaternion (any body convention with x forward).
[[nodiscard]] double headingFromEnuDeg(const Eigen::Quaterniond& bodyToEnu);

struct Tilt {
  double rollRad = 0;   ///< about body x, right side down positive
  double pitchRad = 0;  ///< about body y, nose up positive
};

/// Roll and pitch of a body(FRD)-to-NED rotation (ZYX Euler angles).
[[nodiscard]] Tilt tiltOf(const Eigen::Quaterniond& frdToNed);
/// Roll and pitch from a specific-force reading in FRD (only valid when the unit does not
/// accelerate).
[[nodiscard]] Tilt tiltFromAccelerometer(const Eigen::Vector3d& accFrd);

/// Unit vector of down in body FRD for a tilt: what an accelerometer at rest reads, negated and
/// normalised (tiltFromAccelerometer(-downInBody(t)) gives t back).
[[nodiscard]] Eigen::Vector3d downInBody(const Tilt& tilt);

/// The rotation that levels a body vector with pitch and roll only, Ry(pitch) Rx(roll): a field
/// m levels to Rz(-heading) (H, 0, V).
[[nodiscard]] Eigen::Matrix3d levellingRotation(const Tilt& tilt);

/// Heading (deg, 0..360) of a field already levelled by levellingRotation.
[[nodiscard]] double headingOfLevelledDeg(const Eigen::Vector3d& levelled);

/// Tilt-compensated magnetic heading (deg, 0..360) from a calibrated field in FRD and the tilt.
[[nodiscard]] double magneticHeadingDeg(const Eigen::Vector3d& magFrd, const Tilt& tilt);

/// Body(FRD)-to-NED rotation from ZYX Euler angles (yaw = heading).
[[nodiscard]] Eigen::Quaterniond fromEuler(double yawRad, double pitchRad, double rollRad);

}  // namespace magcal::heading
