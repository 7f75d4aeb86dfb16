#include "core/heading/attitude_steps.h"

#include <algorithm>
#include <cmath>

#include "core/heading/angles.h"
#include "core/heading/frames.h"

namespace magcal::heading {

double wrapPi(double rad) { return std::remainder(rad, 2.0 * kPi); }

Eigen::Quaterniond rotationToVertical(const Eigen::Vector3d& up) {
  // Axis (up.y, -up.x, 0), angle acos(up.z): w = cos(angle / 2) = sqrt((1 + up.z) / 2).
  const double w = std::sqrt(std::max(0.0, (up.z() + 1.0) / 2.0));
  if (w > 1e-6) return Eigen::Quaterniond(w, 0.5 * up.y() / w, -0.5 * up.x() / w, 0.0);
  return Eigen::Quaterniond(0, 1, 0, 0);
}

Eigen::Quaterniond rotationStep(const Eigen::Vector3d& rate, double dt) {
  const double angle = rate.norm() * dt;
  if (!(angle > 0)) return Eigen::Quaterniond::Identity();
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle, rate.normalized()));
}

Eigen::Quaterniond twoSampleStep(const Eigen::Vector3d& w0, const Eigen::Vector3d& w1, double dt) {
  const Eigen::Vector3d phi = 0.5 * (w0 + w1) * dt + (dt * dt / 12.0) * w0.cross(w1);
  return rotationStep(phi, 1.0);
}

std::vector<Eigen::Vector3d> stepRates(const std::vector<Eigen::Vector3d>& gyr) {
  std::vector<Eigen::Vector3d> out(gyr.size());
  for (std::size_t i = 0; i < gyr.size(); ++i)
    out[i] = i == 0 ? gyr[0] : Eigen::Vector3d(0.5 * (gyr[i - 1] + gyr[i]));
  return out;
}

Eigen::Quaterniond headingRotation(double rad) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(rad, Eigen::Vector3d::UnitZ()));
}

Eigen::Quaterniond zUpToNed(const Eigen::Quaterniond& bodyToZUp) {
  return Eigen::Quaterniond(worldToNed(WorldFrame::kEnu) * bodyToZUp.toRotationMatrix())
      .normalized();
}

}  // namespace magcal::heading
