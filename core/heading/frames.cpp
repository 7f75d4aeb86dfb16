#include "core/heading/frames.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/heading/angles.h"

namespace magcal::heading {

WorldFrame parseWorldFrame(const std::string& name) {
  if (name == "ned" || name == "NED") return WorldFrame::kNed;
  if (name == "enu" || name == "ENU") return WorldFrame::kEnu;
  if (name == "nwu" || name == "NWU") return WorldFrame::kNwu;
  throw std::invalid_argument("unknown frame '" + name + "' (expected ned, enu or nwu)");
}

Eigen::Matrix3d worldToNed(WorldFrame from) {
  Eigen::Matrix3d t;
  switch (from) {
    case WorldFrame::kNed:
      t.setIdentity();
      break;
    case WorldFrame::kEnu:
      t << 0, 1, 0, 1, 0, 0, 0, 0, -1;
      break;
    case WorldFrame::kNwu:
      t << 1, 0, 0, 0, -1, 0, 0, 0, -1;
      break;
  }
  return t;
}

Eigen::Matrix3d bodyToFrd(BodyFrame from) {
  return from == BodyFrame::kFrd ? Eigen::Matrix3d::Identity()
                                 : Eigen::Vector3d(1, -1, -1).asDiagonal().toDenseMatrix();
}

Eigen::Quaterniond toFrdNed(const Eigen::Quaterniond& bodyToWorld, WorldFrame world,
                            BodyFrame body) {
  // v_ned = T v_world = T R v_body = T R B^T v_frd (B maps body to FRD and is its own inverse).
  Eigen::Matrix3d r =
      worldToNed(world) * bodyToWorld.normalized().toRotationMatrix() * bodyToFrd(body).transpose();
  return Eigen::Quaterniond(r).normalized();
}

double headingDeg(const Eigen::Quaterniond& frdToNed) {
  const Eigen::Vector3d x = frdToNed * Eigen::Vector3d::UnitX();
  return wrap360(std::atan2(x.y(), x.x()) * kDegPerRad);
}

double headingFromEnuDeg(const Eigen::Quaterniond& bodyToEnu) {
  const Eigen::Vector3d x = bodyToEnu.normalized() * Eigen::Vector3d::UnitX();
  return wrap360(std::atan2(x.x(), x.y()) * kDegPerRad);  // east over north
}

Tilt tiltOf(const Eigen::Quaterniond& frdToNed) {
  const Eigen::Matrix3d r = frdToNed.normalized().toRotationMatrix();
  Tilt t;
  t.pitchRad = std::asin(std::clamp(-r(2, 0), -1.0, 1.0));
  t.rollRad = std::atan2(r(2, 1), r(2, 2));
  return t;
}

Tilt tiltFromAccelerometer(const Eigen::Vector3d& a) {
  // At rest f_body = R^T (0, 0, -g): f = g (sin p, -cos p sin r, -cos p cos r).
  Tilt t;
  t.rollRad = std::atan2(-a.y(), -a.z());
  t.pitchRad = std::atan2(a.x(), std::hypot(a.y(), a.z()));
  return t;
}

Eigen::Vector3d downInBody(const Tilt& tilt) {
  const double sr = std::sin(tilt.rollRad), cr = std::cos(tilt.rollRad);
  const double sp = std::sin(tilt.pitchRad), cp = std::cos(tilt.pitchRad);
  return {-sp, sr * cp, cr * cp};
}

Eigen::Matrix3d levellingRotation(const Tilt& tilt) {
  return (Eigen::AngleAxisd(tilt.pitchRad, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(tilt.rollRad, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

double headingOfLevelledDeg(const Eigen::Vector3d& levelled) {
  return wrap360(std::atan2(-levelled.y(), levelled.x()) * kDegPerRad);
}

double magneticHeadingDeg(const Eigen::Vector3d& m, const Tilt& tilt) {
  return headingOfLevelledDeg(levellingRotation(tilt) * m);
}

Eigen::Quaterniond fromEuler(double yawRad, double pitchRad, double rollRad) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(yawRad, Eigen::Vector3d::UnitZ()) *
                            Eigen::AngleAxisd(pitchRad, Eigen::Vector3d::UnitY()) *
                            Eigen::AngleAxisd(rollRad, Eigen::Vector3d::UnitX()));
}

}  // namespace magcal::heading
