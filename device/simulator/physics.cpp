#include "device/simulator/physics.h"

#include <cmath>
#include "core/simulation/sequenced_draws.h"

namespace magcal::sim {
namespace {
constexpr double kGravity = 9.80665;
const Eigen::Matrix3d kNedToEnu = (Eigen::Matrix3d() << 0, 1, 0, 1, 0, 0, 0, 0, -1).finished();
const Eigen::Matrix3d kFrdToFlu = Eigen::Vector3d(1, -1, -1).asDiagonal();
}  // namespace

Eigen::Vector3d EarthField::ned() const {
  const double i = inclinationDeg * M_PI / 180, d = declinationDeg * M_PI / 180;
  double h = strengthUt * std::cos(i);
  return {h * std::cos(d), h * std::sin(d), strengthUt * std::sin(i)};
}

ErrorModel typicalAhrsErrors(unsigned seed, bool softIronPiece) {
  std::mt19937 rng(seed * 7919u + 17u);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  ErrorModel e;
  const auto draw = [&] { return u(rng); };
  e.misalignment = drawVector3(draw) * 0.01;
  e.alpha = 0.01 * u(rng);
  e.beta = 0.01 * u(rng);
  e.gamma = 0.01 * u(rng);
  e.scale = Eigen::Vector3d::Ones() + 0.05 * drawVector3(draw);
  Eigen::Matrix3d s = Eigen::Matrix3d::Identity();
  double amount = softIronPiece ? 0.15 : 0.03;
  s(0, 1) = s(1, 0) = amount * u(rng);
  s(0, 2) = s(2, 0) = amount * u(rng);
  s(1, 2) = s(2, 1) = amount * u(rng);
  e.softIron = s;
  e.hardIronField = drawVector3(draw) * (softIronPiece ? 40.0 : 20.0);
  e.zeroBias = drawVector3(draw) * 2.0;
  e.noiseSigma = 0.3;
  return e;
}

Physics::Physics(const ErrorModel& ahrsErrors, EarthField field, unsigned seed)
    : errors_(ahrsErrors), field_(field), rng_(seed) {}

Eigen::Vector3d Physics::noise(double sigma) {
  return drawVector3([&] { return normal_(rng_); }) * sigma;
}

AhrsReading Physics::ahrs(const Pose& pose) {
  const Eigen::Matrix3d nedToBody = pose.frdToNed.toRotationMatrix().transpose();
  AhrsReading r;
  r.mag = errors_.forward(nedToBody * field_.ned()) + noise(errors_.noiseSigma);
  r.acc = nedToBody * Eigen::Vector3d(0, 0, -kGravity) + noise(0.02);  // specific force
  r.gyr = pose.gyr + noise(0.002);
  return r;
}

ReferenceReading Physics::reference(const Pose& pose) {
  const Eigen::Matrix3d frdToNed = pose.frdToNed.toRotationMatrix();
  const Eigen::Matrix3d fluToEnu =
      kNedToEnu * frdToNed * kFrdToFlu;  // kFrdToFlu is its own inverse
  ReferenceReading r;
  r.fluToEnu = Eigen::Quaterniond(fluToEnu).normalized();
  // Xsens Euler (ENU): yaw about up, counter-clockwise from east; ZYX order.
  r.eulerDeg = Eigen::Vector3d(std::atan2(fluToEnu(2, 1), fluToEnu(2, 2)),
                               -std::asin(std::clamp(fluToEnu(2, 0), -1.0, 1.0)),
                               std::atan2(fluToEnu(1, 0), fluToEnu(0, 0))) *
               (180.0 / M_PI);
  const Eigen::Matrix3d nedToFlu = kFrdToFlu * frdToNed.transpose();
  r.mag = nedToFlu * field_.ned() / field_.strengthUt + noise(0.002);
  r.acc = nedToFlu * Eigen::Vector3d(0, 0, -kGravity) + noise(0.005);
  r.gyr = kFrdToFlu * pose.gyr + noise(0.0005);
  return r;
}

}  // namespace magcal::sim
