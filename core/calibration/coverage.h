#pragma once
// Sphere coverage of calibrated samples, computed the way MotionCal does (quality.c): the unit
// sphere is cut into 100 equal-area regions (per hemisphere 1 polar cap, 15 temperate, 34
// tropical), and gaps / variance / wobble / fit error are MotionCal's four quality figures, so
// users can compare.
#include <Eigen/Core>
#include <array>
#include <vector>

namespace magcal {

struct CoverageReport {
  std::array<int, 100> regionCounts;  ///< samples per equal-area region
  double fraction;                    ///< regions with at least one sample / 100
  double gapsPercent;      ///< MotionCal "gaps": empty region 1.0, one sample 0.2, two 0.01
  double variancePercent;  ///< std(|m|) / mean(|m|), percent
  double wobblePercent;    ///< mean offset of region centroids from ideal centres, % of mean |m|
  double fitErrorPercent;  ///< RMS(|m|^2 - R^2) / (2 R^2), percent, as MotionCal's solvers
};

/// Region index 0..99 of a direction (need not be unit length; the zero vector maps to region 0).
int coverageRegion(const Eigen::Vector3d& direction);

/// Coverage of samples that are already calibrated (centred on the origin, radius ~ fieldStrength).
CoverageReport computeCoverage(const std::vector<Eigen::Vector3d>& calibrated,
                               double fieldStrength);

}  // namespace magcal
