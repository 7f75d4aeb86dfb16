#include "core/simulation/calibration_scenario.h"

#include <Eigen/LU>
#include <cmath>
#include <random>
#include <stdexcept>
#include "core/simulation/sequenced_draws.h"

namespace magcal::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kRad = kPi / 180.0;

Eigen::Quaterniond fromYawPitchRoll(double yaw, double pitch, double roll) {
  return Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
         Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
         Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX());
}

// Attitude with heading uniform and tilt uniform over the spherical cap of half-angle maxTilt.
Eigen::Quaterniond cappedAttitude(std::mt19937& rng, double maxTilt) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double yaw = 2 * kPi * u(rng);
  const double tilt = std::acos(1.0 - u(rng) * (1.0 - std::cos(maxTilt)));
  const double axisAngle = 2 * kPi * u(rng);
  const Eigen::Vector3d axis(std::cos(axisAngle), std::sin(axisAngle), 0.0);
  return Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(tilt, axis);
}

double headingOf(const Eigen::Quaterniond& q) {
  const Eigen::Vector3d forward = q * Eigen::Vector3d::UnitX();
  double h = std::atan2(forward.y(), forward.x()) / kRad;  // NED: y east, clockwise from north
  return h < 0 ? h + 360.0 : h;
}

}  // namespace

std::string toString(Scenario s) {
  switch (s) {
    case Scenario::Tumble:
      return "tumble";
    case Scenario::Tilt30:
      return "tilt30";
    case Scenario::Planar:
      return "planar";
  }
  return "tumble";
}

Scenario scenarioFromString(const std::string& text) {
  if (text == "tumble") return Scenario::Tumble;
  if (text == "tilt30") return Scenario::Tilt30;
  if (text == "planar") return Scenario::Planar;
  throw std::invalid_argument("unknown scenario '" + text +
                              "' (expected tumble, tilt30 or planar)");
}

ErrorModel defaultModel() {
  ErrorModel m;
  m.alpha = 0.8 * kRad;
  m.beta = -0.6 * kRad;
  m.gamma = 1.0 * kRad;
  m.scale = Eigen::Vector3d(1.04, 0.97, 1.01);
  m.softIron << 1.0, 0.02, -0.01, 0.02, 1.0, 0.015, -0.01, 0.015, 1.0;
  m.zeroBias = Eigen::Vector3d(1.5, -2.0, 0.8);
  m.hardIronField = Eigen::Vector3d(12.0, -8.0, 20.0);
  return m;
}

ErrorModel randomModel(unsigned seed) {
  std::mt19937 rng(seed * 7919u + 17u);
  std::normal_distribution<double> n(0.0, 1.0);
  ErrorModel m = defaultModel();
  m.alpha = n(rng) * 0.8 * kRad;
  m.beta = n(rng) * 0.8 * kRad;
  m.gamma = n(rng) * 0.8 * kRad;
  for (int i = 0; i < 3; ++i) m.scale(i) = 1.0 + 0.03 * n(rng);
  for (int i = 0; i < 3; ++i)
    for (int j = i + 1; j < 3; ++j) m.softIron(i, j) = m.softIron(j, i) = 0.015 * n(rng);
  for (int i = 0; i < 3; ++i) m.hardIronField(i) = 20.0 * n(rng);
  for (int i = 0; i < 3; ++i) m.zeroBias(i) = 1.0 * n(rng);
  return m;
}

SimulatedData simulate(const ScenarioOptions& o) {
  if (o.samples == 0) throw std::invalid_argument("simulate: samples must be positive");
  if (!(o.noise >= 0)) throw std::invalid_argument("simulate: noise must not be negative");
  if (!(o.accelNoise >= 0))
    throw std::invalid_argument("simulate: accelerometer noise must not be negative");
  SimulatedData d;
  d.options = o;
  std::mt19937 rng(o.seed);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  // A distribution of its own too: std::normal_distribution caches its second value.
  std::mt19937 accRng(o.seed * 2654435761u + 12345u);
  std::normal_distribution<double> accGauss(0.0, 1.0);
  ErrorModel model = o.randomiseModel ? randomModel(o.seed) : defaultModel();
  model.noiseSigma = o.noise;

  const double dip = o.dipDeg * kRad;
  const Eigen::Vector3d earthNed(o.fieldStrength * std::cos(dip), 0.0,
                                 o.fieldStrength * std::sin(dip));
  const Eigen::Vector3d gravityForceNed(0.0, 0.0, -9.80665);  // specific force at rest
  const Eigen::Matrix3d c = model.distortion();
  const Eigen::Vector3d offset = model.offset();
  for (std::size_t i = 0; i < o.samples; ++i) {
    Eigen::Quaterniond q;
    switch (o.scenario) {
      case Scenario::Tumble:
        // A normalised 4-D Gaussian is a uniform rotation (Eigen's UnitRandom uses std::rand).
        q = drawQuaternion([&] { return gauss(rng); }).normalized();
        break;
      case Scenario::Tilt30:
        q = cappedAttitude(rng, o.maxTiltDeg * kRad);
        break;
      case Scenario::Planar:
        q = fromYawPitchRoll(2 * kPi * uni(rng), 0.0, 0.0);
        break;
    }
    const Eigen::Vector3d body = q.conjugate() * earthNed;
    Eigen::Vector3d raw = c * body + offset;
    for (int k = 0; k < 3; ++k) raw(k) += o.noise * gauss(rng);
    const bool out = uni(rng) < o.outlierFraction;
    if (out) {
      const Eigen::Vector3d dir = drawVector3([&] { return gauss(rng); });
      raw += o.outlierSize * (0.5 + uni(rng)) * dir.normalized();
    }
    d.mag.push_back(raw * o.unitsPerMicrotesla);
    Eigen::Vector3d acc = q.conjugate() * gravityForceNed;
    for (int k = 0; k < 3; ++k) acc(k) += o.accelNoise * accGauss(accRng);
    d.accelerometer.push_back(acc);
    d.bodyToNed.push_back(q);
    d.headingDeg.push_back(headingOf(q));
    d.outlier.push_back(out);
  }
  // The model in the output unit: distortion and offsets scale with the unit.
  model.scale *= o.unitsPerMicrotesla;
  model.zeroBias *= o.unitsPerMicrotesla;
  model.hardIronField *= o.unitsPerMicrotesla;
  model.noiseSigma *= o.unitsPerMicrotesla;
  d.model = model;
  d.truth = model.calibration(o.fieldStrength, o.unit);
  return d;
}

double headingErrorRmsDeg(const Calibration& fitted, const ErrorModel& model, double fieldStrength,
                          double dipDeg) {
  const Calibration truth = model.calibration(fieldStrength);
  const double dip = dipDeg * kRad;
  double ss = 0;
  const int n = 360;
  for (int k = 0; k < n; ++k) {
    const double psi = 2 * kPi * k / n;
    const Eigen::Vector3d body(fieldStrength * std::cos(dip) * std::cos(psi),
                               -fieldStrength * std::cos(dip) * std::sin(psi),
                               fieldStrength * std::sin(dip));
    const Eigen::Vector3d raw = model.forward(body);
    const Eigen::Vector3d a = fitted.apply(raw), b = truth.apply(raw);
    const double e = std::remainder(std::atan2(-a.y(), a.x()) - std::atan2(-b.y(), b.x()), 2 * kPi);
    ss += e * e;
  }
  return std::sqrt(ss / n) / kRad;
}

}  // namespace magcal::sim
