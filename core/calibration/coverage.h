#pragma once
// NOTE for the io/CLI engineer: declarations written by the calibration engineer (fit.h needs
// CoverageReport) exactly as agreed; implement them in coverage.cpp and extend as you see fit.
// Coverage of the sphere the way MotionCal defines it: 100 equal-area regions (1 polar cap, 15
// temperate, 34 tropical per hemisphere), gaps, variance, wobble and fit error in percent.
#include <Eigen/Core>
#include <array>
#include <vector>

namespace magcal {

struct CoverageReport {
  std::array<int, 100> regionCounts{};  ///< samples per region
  double fraction = 0.0;                ///< share of the 100 regions hit, 0..1
  double gapsPercent = 100.0;
  double variancePercent = 0.0;
  double wobblePercent = 0.0;
  double fitErrorPercent = 0.0;
};

/// Region 0..99 of a (not necessarily unit) direction.
int coverageRegion(const Eigen::Vector3d& direction);

/// Coverage of calibrated samples that should lie on a sphere of radius fieldStrength.
CoverageReport computeCoverage(const std::vector<Eigen::Vector3d>& calibrated,
                               double fieldStrength);

}  // namespace magcal
