#include "core/evaluation/training_coverage.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/heading/angles.h"
#include "core/heading/time_alignment.h"

namespace magcal::evaluation {
namespace {

/// A sector counts as covered when it holds at least this share of an even split of the samples
/// (a quarter: a recording that turns through every heading at a steady rate gives each sector
/// its even share; one that only passes a sector on the way gives it a few per cent of it).
constexpr double kMinShareOfEvenSplit = 0.25;
/// Empty sectors in a row that are warned about. The motion family's 27 training recordings leave
/// at most two adjacent sectors empty (the vehicle on seed 31: 330-30 deg; one elsewhere on 3 of
/// them) and still carry over to other seeds; BROAD's trials leave 5-10 in a row and do not. Three
/// (90 deg, half a period of a soft iron's second harmonic) is between them; set after seeing
/// both, so it is a warning, not a refusal.
constexpr int kWarnedEmptyRun = 3;
/// s: below this the training blocks are shorter than any recording the correction was shown to
/// carry over from. The motion family trains on 420 s of blocks (600 s recordings) and carries
/// over to other seeds; BROAD's trials, 20-100 s of blocks, did not carry over to each other
/// (docs/heading-and-network.md, "Sixth attempt").
constexpr double kMinTrainingS = 300.0;

// Longest run of consecutive empty sectors, round the circle.
int longestEmptyRun(const std::vector<int>& empty) {
  std::vector<bool> isEmpty(TrainingCoverage::kSectors, false);
  for (int k : empty) isEmpty[std::size_t(k)] = true;
  if (int(empty.size()) == TrainingCoverage::kSectors) return TrainingCoverage::kSectors;
  int longest = 0, run = 0;
  for (int k = 0; k < 2 * TrainingCoverage::kSectors; ++k) {
    run = isEmpty[std::size_t(k % TrainingCoverage::kSectors)] ? run + 1 : 0;
    longest = std::max(longest, run);
  }
  return longest;
}

}  // namespace

TrainingCoverage trainingCoverage(const HeadingData& d, const std::vector<std::size_t>& indices) {
  TrainingCoverage c;
  std::vector<std::size_t> perSector(TrainingCoverage::kSectors, 0);
  std::size_t n = 0;
  for (std::size_t i : indices) {
    if (i >= d.t.size() || !d.usable[i]) continue;
    const int k = std::min(TrainingCoverage::kSectors - 1,
                           int(heading::wrap360(d.magneticHeadingDeg[i]) / 30.0));
    ++perSector[std::size_t(k)];
    ++n;
  }
  c.seconds = double(n) * heading::medianInterval(d.t);
  const double needed = kMinShareOfEvenSplit * double(n) / TrainingCoverage::kSectors;
  for (int k = 0; k < TrainingCoverage::kSectors; ++k) {
    if (n > 0 && double(perSector[std::size_t(k)]) >= needed)
      ++c.sectorsCovered;
    else
      c.emptySectors.push_back(k);
  }
  char buf[256];
  if (longestEmptyRun(c.emptySectors) >= kWarnedEmptyRun) {
    std::string missing;
    for (int k : c.emptySectors)
      missing += (missing.empty() ? "" : ", ") + std::to_string(30 * k) + "-" +
                 std::to_string(30 * k + 30);
    std::snprintf(buf, sizeof buf,
                  "the training blocks cover %d of %d heading sectors of 30 deg (too few samples "
                  "in ",
                  c.sectorsCovered, TrainingCoverage::kSectors);
    c.warnings.push_back(std::string(buf) + missing +
                         " deg): the correction is extrapolated there; record turns through "
                         "every heading");
  }
  if (c.seconds < kMinTrainingS) {
    std::snprintf(buf, sizeof buf,
                  "the training blocks hold %.0f s of data with a reference (less than %.0f s): "
                  "a correction learned from so little may not carry over to other recordings; "
                  "record minutes of the unit moved as it will be used",
                  c.seconds, kMinTrainingS);
    c.warnings.push_back(buf);
  }
  return c;
}

}  // namespace magcal::evaluation
