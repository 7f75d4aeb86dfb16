#pragma once
// Train / validation / test split by time blocks. Neighbouring samples of a recording are nearly
// identical, so a random split leaks the test set into training; whole blocks of time are assigned
// instead, and samples within `guardS` of a boundary between blocks of different roles are dropped.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace magcal::neural {

struct SplitOptions {
  double blockS = 10.0;  ///< duration of one block
  int trainBlocks = 7;   ///< per group of trainBlocks + validationBlocks + testBlocks blocks
  int validationBlocks = 1;
  int testBlocks = 2;
  double guardS = 0.5;
  std::uint64_t seed = 1;  ///< which blocks of each group get which role
};

struct TimeSplit {
  std::vector<std::size_t> train, validation, test;  ///< sample indices, ascending
};

/// Splits samples with times t (ascending). Samples with usable[i] == false (when given) are left
/// out.
[[nodiscard]] TimeSplit splitByTimeBlocks(const std::vector<double>& t,
                                          const std::vector<bool>& usable,
                                          const SplitOptions& options = {});

}  // namespace magcal::neural
