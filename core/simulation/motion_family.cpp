#include "core/simulation/motion_family.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <random>
#include <stdexcept>

#include "core/heading/angles.h"
#include "core/heading/frames.h"
#include "core/simulation/sequenced_draws.h"

namespace magcal::sim {
namespace {

using heading::kPi;
using heading::kRadPerDeg;

constexpr double kWalkerAccelerationMps2 = 0.8;  ///< how fast a walker starts and stops
constexpr double kWanderDegS = 1.0;              ///< sigma of the heading drift between turns
constexpr double kWanderRelaxS = 3.0;
constexpr double kWarmUpS = 120.0;             ///< time constant of the temperature rise
constexpr double kVehicleVibrationMps2 = 0.2;  ///< road vibration, per axis and sample
constexpr double kRoadTiltDeg = 2.0;           ///< slow pitch and roll of the road
constexpr Range kPaceChangeS{15.0, 30.0};      ///< time between changes of pace (varying members)
/// m/s below which a walker's steps fade out (shuffling at the start of a stop).
constexpr double kFullStrideMps = 0.3;

FamilyMember walker(std::string name, std::string description, Range speed) {
  FamilyMember m;
  m.name = std::move(name);
  m.description = std::move(description);
  m.speedMps = speed;
  return m;
}

std::vector<FamilyMember> buildFamily() {
  std::vector<FamilyMember> f;
  {
    FamilyMember m =
        walker("spot-turns", "turning on the spot, stepping only while turning", {0.0, 0.0});
    m.stepsOnlyInTurns = true;
    m.stepHz = {1.3, 2.0};
    m.bounceMps2 = {0.3, 0.8};
    m.surgeMps2 = {0.1, 0.3};
    m.turnIntervalS = {2.0, 6.0};
    f.push_back(m);
  }
  {
    FamilyMember m =
        walker("walk-turns", "turning while walking (centripetal acceleration)", {1.0, 1.6});
    m.stepHz = {1.6, 2.0};
    m.bounceMps2 = {0.8, 1.5};
    m.surgeMps2 = {0.4, 0.8};
    f.push_back(m);
  }
  {
    FamilyMember m = walker("brisk", "brisk walk, hard steps", {1.7, 2.0});
    m.stepHz = {2.0, 2.4};
    m.bounceMps2 = {1.5, 2.5};
    m.surgeMps2 = {0.8, 1.5};
    f.push_back(m);
  }
  {
    FamilyMember m = walker("slow-stops", "slow walk with stops", {0.3, 0.8});
    m.stepHz = {1.3, 1.6};
    m.bounceMps2 = {0.3, 0.8};
    m.surgeMps2 = {0.2, 0.4};
    m.stopEveryS = {10.0, 30.0};
    m.stopS = {3.0, 10.0};
    f.push_back(m);
  }
  {
    FamilyMember m = walker("hand-sway", "walk swinging the hand, linear soft iron", {0.6, 1.2});
    m.stepHz = {1.5, 1.9};
    m.bounceMps2 = {0.6, 1.2};
    m.swayDeg = {5.0, 10.0};
    m.swayM = {0.05, 0.15};
    m.softIron = SoftIronKind::kLinear;
    m.disturbance.kind = HeadingDisturbance::Kind::kLinear;
    f.push_back(m);
  }
  {
    FamilyMember m =
        walker("mixed-linear", "any speed 0-2 m/s with stops, linear soft iron", {0.0, 2.0});
    m.stopEveryS = {15.0, 40.0};
    m.stopS = {2.0, 6.0};
    m.varyingPace = true;
    m.softIron = SoftIronKind::kLinear;
    m.disturbance.kind = HeadingDisturbance::Kind::kLinear;
    f.push_back(m);
  }
  {
    FamilyMember m =
        walker("warming", "walk while the soft iron drifts with temperature", {0.8, 1.4});
    m.softIron = SoftIronKind::kTemperatureDrift;
    m.disturbance.kind = HeadingDisturbance::Kind::kLinear;
    m.driftPerDegC = 0.005;  // 0.5 %/C of the residual soft iron
    m.temperatureRiseC = {8.0, 20.0};
    f.push_back(m);
  }
  {
    FamilyMember m =
        walker("slow-turns-strong", "slow turns, strongly saturating soft iron", {0.5, 1.0});
    m.turnS = {2.0, 3.0};
    m.disturbance.maxField = 6.0;
    m.disturbance.saturation = 10.0;
    f.push_back(m);
  }
  {
    FamilyMember m;
    m.name = "vehicle";
    m.description = "vehicle-like: smooth turns, sustained acceleration, no steps";
    m.vehicle = true;
    m.speedMps = {2.0, 8.0};
    m.turnS = {4.0, 8.0};
    m.turnDeg = {30.0, 120.0};
    m.turnIntervalS = {6.0, 15.0};
    m.accelerationMps2 = {0.3, 1.0};
    m.swayDeg = {0.0, 0.0};
    m.swayM = {0.0, 0.0};
    m.softIron = SoftIronKind::kLinear;
    m.disturbance.kind = HeadingDisturbance::Kind::kLinear;
    f.push_back(m);
  }
  return f;
}

// Walker or vehicle speed over time, with its rate of change.
class SpeedProfile {
 public:
  SpeedProfile(const FamilyMember& m, double cruise, std::mt19937_64& rng) : m_(m), rng_(rng) {
    nextStop_ = m.stopEveryS.hi > 0 ? draw(m.stopEveryS) : 1e300;
    target_ = cruise;
    acceleration_ = m.vehicle ? draw(m.accelerationMps2) : kWalkerAccelerationMps2;
    nextChange_ = m.vehicle ? draw(kPaceChangeS) : 1e300;
    nextPaceChange_ = draw(kPaceChangeS);
    v_ = m.vehicle ? 0.0 : cruise;
  }
  // Advances to time t by dt; returns dv/dt.
  double step(double t, double dt) {
    if (t >= nextStop_)
      stopUntil_ = t + draw(m_.stopS), nextStop_ = stopUntil_ + draw(m_.stopEveryS);
    if (m_.vehicle && t >= nextChange_) {
      target_ = uniform() < 0.2 ? 0.0 : draw(m_.speedMps);
      acceleration_ = draw(m_.accelerationMps2);
      nextChange_ = t + draw(kPaceChangeS);
    }
    if (m_.varyingPace && t >= nextPaceChange_) {
      target_ = draw(m_.speedMps);
      nextPaceChange_ = t + draw(kPaceChangeS);
    }
    const double want = t < stopUntil_ ? 0.0 : target_;
    const double dv = std::clamp(want - v_, -acceleration_ * dt, acceleration_ * dt);
    v_ += dv;
    return dt > 0 ? dv / dt : 0.0;
  }
  [[nodiscard]] double speed() const { return v_; }

 private:
  double uniform() { return std::uniform_real_distribution<double>(0.0, 1.0)(rng_); }
  double draw(Range r) { return r.lo + (r.hi - r.lo) * uniform(); }
  const FamilyMember& m_;
  std::mt19937_64& rng_;
  double v_ = 0, target_ = 0, acceleration_ = 0;
  double nextStop_ = 1e300, stopUntil_ = -1, nextChange_ = 1e300, nextPaceChange_ = 1e300;
};

Eigen::Matrix3d drawGyroResponse(const GyroErrorRanges& e, std::uint64_t seed,
                                 const std::string& member) {
  std::mt19937_64 rng(seed * 0xD1B54A32D192ED03ull ^ std::hash<std::string>{}(member) ^ 0x67);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  Eigen::Matrix3d response = Eigen::Matrix3d::Identity();
  for (int r = 0; r < 3; ++r) {
    response(r, r) += e.scale * unit(rng);
    for (int c = r + 1; c < 3; ++c) response(r, c) = response(c, r) = e.crossAxis * unit(rng);
  }
  return response;
}

}  // namespace

const std::vector<FamilyMember>& motionFamily() {
  static const std::vector<FamilyMember> family = buildFamily();
  return family;
}

const FamilyMember& familyMember(const std::string& name) {
  std::string names;
  for (const FamilyMember& m : motionFamily()) {
    if (m.name == name) return m;
    names += (names.empty() ? "" : ", ") + m.name;
  }
  throw std::invalid_argument("unknown family member '" + name + "' (members: " + names + ")");
}

FamilyScenario simulateFamilyMember(const FamilyMember& m, std::uint64_t seed, double durationS,
                                    double rateHz, SensorNoise noise, GyroErrorRanges gyroErrors) {
  const double dt = 1.0 / rateHz;
  const std::size_t n = std::size_t(durationS * rateHz);
  std::mt19937_64 rng(seed * 0x9E3779B97F4A7C15ull ^ std::hash<std::string>{}(m.name));
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  std::normal_distribution<double> gauss(0.0, 1.0);
  auto draw = [&](Range r) { return r.lo + (r.hi - r.lo) * uniform(rng); };

  FamilyDraw d;
  d.speedMps = draw(m.speedMps);
  d.stepHz = draw(m.stepHz);
  d.bounceMps2 = draw(m.bounceMps2);
  d.surgeMps2 = draw(m.surgeMps2);
  d.swayDeg = draw(m.swayDeg);
  d.swayHz = draw(m.swayHz);
  d.swayM = draw(m.swayM);
  // A lag between 15 % and 85 % of the way from one sample to the next: never a whole number of
  // samples, so an aligner that only finds whole samples shows it.
  const double lagDraw = draw(m.lagS);
  d.lagS = dt * (std::floor(lagDraw / dt) + 0.15 + 0.7 * uniform(rng));
  d.refNoiseDeg = draw(m.refNoiseDeg);
  d.temperatureRiseC = draw(m.temperatureRiseC);
  d.mountRollDeg = draw({-4.0, 4.0});
  d.mountPitchDeg = draw({-4.0, 4.0});
  const double stepTiltDeg = draw({0.5, 1.5});
  const double slowTiltDeg = m.vehicle ? kRoadTiltDeg : draw({3.0, 8.0});
  const double phases[6] = {2 * kPi * uniform(rng), 2 * kPi * uniform(rng), 2 * kPi * uniform(rng),
                            2 * kPi * uniform(rng), 2 * kPi * uniform(rng), 2 * kPi * uniform(rng)};

  SpeedProfile speed(m, d.speedMps, rng);
  std::vector<double> t(n), scale(n, 1.0);
  std::vector<Eigen::Quaterniond> attitude(n);
  std::vector<Eigen::Vector3d> acc(n);
  double yaw = 2 * kPi * uniform(rng), wander = 0, stepPhase = 0;
  double nextTurn = draw(m.turnIntervalS), turnStart = -1, turnS = 1, turnRad = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double ti = double(i) * dt;
    t[i] = ti;
    if (turnStart < 0 && ti >= nextTurn) {
      turnStart = ti;
      turnS = draw(m.turnS);
      turnRad = (uniform(rng) < 0.5 ? -1 : 1) * draw(m.turnDeg) * kRadPerDeg;
    }
    double rate = wander * kRadPerDeg * (m.vehicle ? 0.5 : 1.0);
    bool turning = false;
    if (turnStart >= 0) {
      const double tau = (ti - turnStart) / turnS;
      if (tau < 1.0) {
        rate += turnRad / turnS * (1 - std::cos(2 * kPi * tau));  // raised-cosine rate
        turning = true;
      } else {
        turnStart = -1;
        nextTurn = ti + draw(m.turnIntervalS);
      }
    }
    const double relax = dt / kWanderRelaxS;
    wander += -wander * relax + kWanderDegS * std::sqrt(2 * relax) * gauss(rng);
    if (i > 0) yaw += rate * dt;
    const double dvdt = speed.step(ti, i > 0 ? dt : 0.0);
    const double v = speed.speed();

    double gait = 0;
    if (!m.vehicle)
      gait = m.stepsOnlyInTurns ? (turning ? 1.0 : 0.0) : std::min(1.0, v / kFullStrideMps);
    stepPhase += 2 * kPi * d.stepHz * dt;
    const double sway = 2 * kPi * d.swayHz * ti;
    const double roll = d.mountRollDeg + slowTiltDeg * std::sin(2 * kPi * ti / 37.0 + phases[0]) +
                        d.swayDeg * std::sin(sway + phases[1]) +
                        stepTiltDeg * gait * std::sin(0.5 * stepPhase);
    const double pitch = d.mountPitchDeg + slowTiltDeg * std::sin(2 * kPi * ti / 23.0 + phases[2]) +
                         0.7 * d.swayDeg * std::sin(0.77 * sway + phases[3]) +
                         stepTiltDeg * gait * std::sin(stepPhase + 1.0);
    const double bodyYaw = yaw + 0.5 * d.swayDeg * kRadPerDeg * std::sin(0.6 * sway + phases[4]);
    attitude[i] = heading::fromEuler(bodyYaw, pitch * kRadPerDeg, roll * kRadPerDeg);

    // World-frame acceleration of the unit: steps (vertical bounce, fore-aft surge, sideways at
    // half the step rate), speed changes, the hand's sideways swing, and v x heading rate.
    const Eigen::Vector3d forward(std::cos(yaw), std::sin(yaw), 0),
        right(-std::sin(yaw), std::cos(yaw), 0);
    const double swing = 2 * kPi * d.swayHz;
    acc[i] = Eigen::Vector3d(0, 0, gait * d.bounceMps2 * std::sin(stepPhase)) +
             forward * (dvdt + gait * d.surgeMps2 * std::sin(stepPhase + 0.7)) +
             right * (v * rate + gait * 0.3 * d.bounceMps2 * std::sin(0.5 * stepPhase) -
                      d.swayM * swing * swing * std::sin(sway + phases[5]));
    if (m.vehicle) acc[i] += kVehicleVibrationMps2 * drawVector3([&] { return gauss(rng); });
    if (m.softIron == SoftIronKind::kTemperatureDrift)
      scale[i] = 1.0 + m.driftPerDegC * d.temperatureRiseC * (1.0 - std::exp(-ti / kWarmUpS));
  }
  noise.refHeadingNoiseDeg = d.refNoiseDeg;
  noise.gyroResponse = drawGyroResponse(gyroErrors, seed, m.name);
  FamilyScenario out;
  out.draw = d;
  out.scenario = synthesize(t, attitude, acc, m.disturbance, noise, d.lagS, seed * 31 + 7, scale);
  return out;
}

}  // namespace magcal::sim
