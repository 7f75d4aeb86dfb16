#pragma once
// What a heading correction's training blocks cover, and the warnings a user needs when that is
// too little for the correction to carry over to other recordings: a correction is a function of
// heading (and tilt) learned where the data are, and extrapolated everywhere else.
#include <cstddef>
#include <string>
#include <vector>

#include "core/evaluation/heading_data.h"

namespace magcal::evaluation {

struct TrainingCoverage {
  static constexpr int kSectors = 12;  ///< 30 deg sectors of the magnetic heading
  int sectorsCovered = 0;
  std::vector<int> emptySectors;  ///< index k: headings [30k, 30k + 30) deg
  double seconds = 0;             ///< duration of the usable training samples
  std::vector<std::string> warnings;
};

/// Coverage of the usable samples at `indices` (the training blocks). Warns when three or more
/// adjacent sectors are empty, and when the blocks hold less than 300 s.
[[nodiscard]] TrainingCoverage trainingCoverage(const HeadingData& data,
                                                const std::vector<std::size_t>& indices);

}  // namespace magcal::evaluation
