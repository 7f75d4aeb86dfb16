#pragma once
// Held-out heading accuracy in the paper's Table 1 layout plus the usual summary figures. The
// headline figures are computed on block means of the heading error (1 s by default): sensor noise
// averages out over a block, calibration error does not. Per-sample figures are reported beside
// them.
#include <array>
#include <cstddef>
#include <nlohmann/json.hpp>
#include <vector>

namespace magcal::evaluation {

struct ErrorStats {
  std::size_t count = 0;
  double meanDeg = 0;
  double rmsDeg = 0;
  double maxAbsDeg = 0;
  double p95Deg = 0;  ///< 95th percentile of |error|
};

struct BinStats {
  double centerDeg = 0;   ///< bins of 30 deg of reference heading centred on 0, 30, ..., 330
  std::size_t count = 0;  ///< blocks in the bin
  double meanDeg = 0;
  double rmsDeg = 0;
  double maxAbsDeg = 0;
};

struct HeadingMetrics {
  ErrorStats blocks;   ///< on block means of the error
  ErrorStats samples;  ///< per sample
  std::vector<BinStats> bins;
  /// Table 1: rows [reference_deg, corrected_deg] for reference 0, 30, ..., 360; corrected is the
  /// reference plus the mean block error of blocks within +-15 deg of it (NaN when none).
  std::vector<std::array<double, 2>> table;
};

/// Figures of errors wrap180(corrected - reference) over the samples `indices` (ascending).
/// Blocks are consecutive windows of blockS seconds; a block needs at least half the samples of a
/// full one to count.
[[nodiscard]] HeadingMetrics computeHeadingMetrics(const std::vector<double>& t,
                                                   const std::vector<double>& referenceDeg,
                                                   const std::vector<double>& correctedDeg,
                                                   const std::vector<std::size_t>& indices,
                                                   double blockS = 1.0);

[[nodiscard]] ErrorStats errorStats(const std::vector<double>& errorsDeg);

/// {"rms_deg", "max_abs_deg", "p95_deg", "mean_deg", "blocks", "per_sample": {...}, "bins": [...],
///  "table": [[ref, corrected], ...]} (NaN written as null).
[[nodiscard]] nlohmann::json toJson(const HeadingMetrics& m);

}  // namespace magcal::evaluation
