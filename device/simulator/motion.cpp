#include "device/simulator/motion.h"

#include <cmath>
#include <random>

#include "core/common/input_error.h"

namespace magcal::sim {

const std::vector<std::string>& scenarioNames() {
  static const std::vector<std::string> names = {"tumble", "limited-tilt", "walk", "turntable",
                                                 "static-soft-iron"};
  return names;
}

Scenario parseScenario(const std::string& name) {
  const auto& names = scenarioNames();
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return static_cast<Scenario>(i);
  std::string known;
  for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
  throw InputError("--scenario", 0, "unknown scenario '" + name + "' (known: " + known + ")");
}

Eigen::Quaterniond fromYawPitchRoll(double yaw, double pitch, double roll) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                            Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                            Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()));
}

Motion::Motion(Scenario scenario, unsigned seed) : scenario_(scenario) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 2.0 * M_PI);
  phase_ = {u(rng), u(rng), u(rng)};
}

Eigen::Quaterniond Motion::attitude(double t) const {
  const double deg = M_PI / 180.0;
  switch (scenario_) {
    case Scenario::Tumble:
      // Incommensurate rates on three axes cover the whole sphere of orientations in ~a minute.
      return fromYawPitchRoll(0.9 * t + phase_.x(), 1.4 * std::sin(0.37 * t + phase_.y()),
                              1.1 * t + phase_.z());
    case Scenario::LimitedTilt:
      return fromYawPitchRoll(0.5 * t + phase_.x(), 25 * deg * std::sin(0.7 * t + phase_.y()),
                              25 * deg * std::sin(0.53 * t + phase_.z()));
    case Scenario::Walk: {
      // Straight legs of 10 s joined by 2 s turns of 90 degrees, with step sway.
      const double leg = 12.0;
      double k = std::floor(t / leg), s = t - k * leg;
      double yaw = k * 90 * deg + (s > 10.0 ? (s - 10.0) / 2.0 * 90 * deg : 0.0);
      double sway = 2 * M_PI * 1.8 * t;
      return fromYawPitchRoll(yaw + phase_.x(), 3 * deg * std::sin(sway),
                              4 * deg * std::sin(0.5 * sway));
    }
    case Scenario::Turntable: {
      // 30 degree steps every 5 s (1 s to move), then hold; a tilt change every full turn, made
      // during that turn's first move (a jump would be a physically impossible spin).
      double k = std::floor(t / 5.0), s = t - k * 5.0;
      double yaw = (k + std::min(s, 1.0)) * 30 * deg;
      auto level = [deg](double turn) { return std::fmod(turn, 3.0) * 20 * deg - 20 * deg; };
      const double turn = std::floor(t / 60.0), into = t - 60.0 * turn;
      double tilt = level(turn);
      if (turn > 0 && into < 1.0) tilt = level(turn - 1) + (tilt - level(turn - 1)) * into;
      return fromYawPitchRoll(yaw + phase_.x(), tilt, 0.0);
    }
    case Scenario::StaticSoftIron:
      return fromYawPitchRoll(phase_.x(), 2 * deg, -1 * deg);
  }
  return Eigen::Quaterniond::Identity();
}

Pose Motion::at(double t) const {
  Pose p;
  p.frdToNed = attitude(t);
  // Body rate from a central difference of the attitude: exactly consistent with the track.
  const double h = 1e-4;
  Eigen::Quaterniond a = attitude(t - h), b = attitude(t + h);
  Eigen::AngleAxisd d(a.conjugate() * b);
  double angle = d.angle() > M_PI ? d.angle() - 2 * M_PI : d.angle();
  p.gyr = d.axis() * angle / (2 * h);
  return p;
}

}  // namespace magcal::sim
