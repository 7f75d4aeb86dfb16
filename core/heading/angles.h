#pragma once
// Circular arithmetic for headings: every difference of two headings goes through wrap180, so that
// 359 deg and 1 deg are 2 deg apart, never 358.
#include <vector>

namespace magcal::heading {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegPerRad = 180.0 / kPi;
constexpr double kRadPerDeg = kPi / 180.0;

/// Heading in [0, 360).
[[nodiscard]] double wrap360(double deg);
/// Signed angle in [-180, 180).
[[nodiscard]] double wrap180(double deg);
/// Mean direction of angles in degrees, in [0, 360); NaN for an empty list.
[[nodiscard]] double circularMeanDeg(const std::vector<double>& deg);
/// Continuous version of a wrapped sequence (jumps of more than 180 deg removed).
[[nodiscard]] std::vector<double> unwrapDeg(const std::vector<double>& deg);

}  // namespace magcal::heading
