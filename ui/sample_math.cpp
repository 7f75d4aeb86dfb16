#include "ui/sample_math.h"

#include <cmath>

#include "core/heading/angles.h"
#include "core/heading/frames.h"

namespace magcal::ui {

std::optional<double> fieldMagnitude(const Sample& s, const Calibration& calibration) {
  if (!s.mag) return std::nullopt;
  return calibration.apply(*s.mag).norm();
}

std::optional<double> dipDeg(const Sample& s, const Calibration& calibration) {
  if (!s.mag || !s.acc || s.acc->norm() < 1e-6) return std::nullopt;
  const Eigen::Vector3d m = calibration.apply(*s.mag);
  if (m.norm() < 1e-12) return std::nullopt;
  // Specific force points up at rest, so "down" is its opposite.
  const Eigen::Vector3d down = -s.acc->normalized();
  return std::asin(std::clamp(m.normalized().dot(down), -1.0, 1.0)) * heading::kDegPerRad;
}

std::optional<double> magneticHeading(const Sample& s, const Calibration& calibration) {
  if (!s.mag || !s.acc) return std::nullopt;
  return heading::magneticHeadingDeg(calibration.apply(*s.mag),
                                     heading::tiltFromAccelerometer(*s.acc));
}

std::optional<double> reportedHeading(const Sample& s) {
  if (s.headingDeg) return heading::wrap360(*s.headingDeg);
  if (s.orientation) return heading::headingFromEnuDeg(*s.orientation);
  if (s.eulerDeg) return heading::wrap360((*s.eulerDeg)(2));
  return std::nullopt;
}

}  // namespace magcal::ui
