#include "core/neural/time_split.h"

#include <algorithm>
#include <cmath>
#include <random>

namespace magcal::neural {

TimeSplit splitByTimeBlocks(const std::vector<double>& t, const std::vector<bool>& usable,
                            const SplitOptions& o) {
  TimeSplit split;
  if (t.empty()) return split;
  std::vector<int> pattern;
  pattern.insert(pattern.end(), std::max(0, o.trainBlocks), 0);
  pattern.insert(pattern.end(), std::max(0, o.validationBlocks), 1);
  pattern.insert(pattern.end(), std::max(0, o.testBlocks), 2);
  std::mt19937_64 rng(o.seed);
  std::vector<int> roles;  // role of block b, drawn group by group
  auto roleOf = [&](long block) {
    while (long(roles.size()) <= block) {
      std::vector<int> g = pattern;
      std::shuffle(g.begin(), g.end(), rng);
      roles.insert(roles.end(), g.begin(), g.end());
    }
    return roles[block];
  };
  const double t0 = t.front();
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (!usable.empty() && !usable[i]) continue;
    const double u = (t[i] - t0) / o.blockS;
    const long block = long(std::floor(u));
    const int role = roleOf(block);
    const double intoBlock = (u - double(block)) * o.blockS;
    if (block > 0 && intoBlock < o.guardS && roleOf(block - 1) != role) continue;
    if (o.blockS - intoBlock < o.guardS && roleOf(block + 1) != role) continue;
    (role == 0 ? split.train : role == 1 ? split.validation : split.test).push_back(i);
  }
  return split;
}

}  // namespace magcal::neural
