#include "core/simulation/walk_disturbance.h"

#include <algorithm>
#include <cmath>
#include <random>

#include "core/heading/angles.h"
#include "core/heading/frames.h"
#include "core/simulation/sequenced_draws.h"

namespace magcal::sim {

Eigen::Vector3d HeadingDisturbance::operator()(const Eigen::Vector3d& m) const {
  switch (kind) {
    case Kind::kSaturating:
      return maxField * std::tanh(axis.dot(m) / saturation) * direction;
    case Kind::kLinear:
      return linear * m;
    case Kind::kNone:
      break;
  }
  return Eigen::Vector3d::Zero();
}

Calibration scenarioCalibration() {
  Calibration c;
  c.hardIron = Eigen::Vector3d(12.0, -8.0, 20.0);
  c.softIron << 1.04, 0.03, -0.02, 0.03, 0.97, 0.01, -0.02, 0.01, 1.01;
  c.fieldStrength = 50.0;
  return c;
}

HeadingScenario synthesize(const std::vector<double>& t,
                           const std::vector<Eigen::Quaterniond>& attitude,
                           const std::vector<Eigen::Vector3d>& linearAccNed,
                           const HeadingDisturbance& disturbance, const SensorNoise& noise,
                           double lagS, std::uint64_t seed,
                           const std::vector<double>& disturbanceScale) {
  using heading::kDegPerRad;
  using heading::kRadPerDeg;
  HeadingScenario s;
  s.t = t;
  s.calibration = scenarioCalibration();
  s.calibration.fieldStrength = noise.fieldStrength;
  s.referenceLagS = lagS;
  const std::size_t n = t.size();
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> gauss(0.0, 1.0);
  auto noiseVec = [&](double sigma) -> Eigen::Vector3d {
    return drawVector3([&] { return gauss(rng); }) * sigma;
  };
  const double dip = noise.dipDeg * kRadPerDeg;
  const Eigen::Vector3d fieldNed =
      noise.fieldStrength * Eigen::Vector3d(std::cos(dip), 0.0, std::sin(dip));
  const Eigen::Vector3d gravityNed(0, 0, 9.81);
  const Eigen::Matrix3d unitInverse = s.calibration.softIron.inverse();

  std::vector<double> unwrapped(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double h = heading::headingDeg(attitude[i]);
    unwrapped[i] = i == 0 ? h : unwrapped[i - 1] + heading::wrap180(h - unwrapped[i - 1]);
    const heading::Tilt tilt = heading::tiltOf(attitude[i]);
    s.trueHeadingDeg.push_back(heading::wrap360(h));
    s.trueRollDeg.push_back(tilt.rollRad * kDegPerRad);
    s.truePitchDeg.push_back(tilt.pitchRad * kDegPerRad);
  }
  // Body rate over the interval (t[a], t[b]].
  auto intervalRate = [&](std::size_t a, std::size_t b) -> Eigen::Vector3d {
    if (!(b > a && b < n && t[b] > t[a])) return Eigen::Vector3d::Zero();
    const Eigen::AngleAxisd delta(attitude[a].conjugate() * attitude[b]);
    return delta.axis() * delta.angle() / (t[b] - t[a]);
  };
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d before = i > 0 ? intervalRate(i - 1, i) : intervalRate(0, 1);
    const Eigen::Vector3d after = i + 1 < n ? intervalRate(i, i + 1) : before;
    const Eigen::Vector3d rate =
        noise.instantaneousGyro && i > 0 ? Eigen::Vector3d(0.5 * (before + after)) : before;
    s.gyr.push_back(noise.gyroResponse * rate + noise.gyroBias + noiseVec(noise.gyroNoise));
    const Eigen::Matrix3d rt = attitude[i].toRotationMatrix().transpose();
    const Eigen::Vector3d lin = linearAccNed.empty() ? Eigen::Vector3d::Zero() : linearAccNed[i];
    s.acc.push_back(rt * (lin - gravityNed) + noiseVec(noise.accNoise));
    const Eigen::Vector3d body = rt * fieldNed;
    const double scale = disturbanceScale.empty() ? 1.0 : disturbanceScale[i];
    const Eigen::Vector3d disturbed = body + scale * disturbance(body);
    s.mag.push_back(unitInverse * disturbed + s.calibration.hardIron + noiseVec(noise.magNoise));
  }
  // Reference: the true heading lagS earlier, interpolated along the unwrapped track.
  for (std::size_t i = 0; i < n; ++i) {
    const double when = t[i] - lagS;
    double h;
    if (when <= t.front()) {
      h = unwrapped.front();
    } else {
      std::size_t j = std::size_t(std::upper_bound(t.begin(), t.end(), when) - t.begin());
      if (j >= n) j = n - 1;
      const double w = (when - t[j - 1]) / (t[j] - t[j - 1]);
      h = unwrapped[j - 1] + w * (unwrapped[j] - unwrapped[j - 1]);
    }
    s.refHeadingDeg.push_back(heading::wrap360(h + gauss(rng) * noise.refHeadingNoiseDeg));
  }
  return s;
}

}  // namespace magcal::sim
