#pragma once
// Motion scenarios of the simulated devices: where the unit points at time t. Deterministic in t
// (and the seed), so a test can recompute exactly what was sent.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace magcal::sim {

/// Body (FRD) to NED attitude and body angular rate at one instant.
struct Pose {
  Eigen::Quaterniond frdToNed = Eigen::Quaterniond::Identity();
  Eigen::Vector3d gyr = Eigen::Vector3d::Zero();  ///< rad/s, body frame
};

enum class Scenario { Tumble, LimitedTilt, Walk, Turntable, StaticSoftIron };

/// "tumble", "limited-tilt", "walk", "turntable", "static-soft-iron"; throws magcal::InputError.
[[nodiscard]] Scenario parseScenario(const std::string& name);
[[nodiscard]] const std::vector<std::string>& scenarioNames();

class Motion {
 public:
  Motion(Scenario scenario, unsigned seed);
  [[nodiscard]] Pose at(double t) const;
  [[nodiscard]] Scenario scenario() const { return scenario_; }

 private:
  [[nodiscard]] Eigen::Quaterniond attitude(double t) const;
  Scenario scenario_;
  Eigen::Vector3d phase_;  ///< per-seed phases so two seeds give different tracks
};

/// Body(FRD)-to-NED rotation from heading (yaw), pitch and roll in radians (ZYX).
[[nodiscard]] Eigen::Quaterniond fromYawPitchRoll(double yaw, double pitch, double roll);

}  // namespace magcal::sim
