#pragma once
// The heading scenarios of `magcal simulate` (walk, walk-linear, turntable, family-*), kept beside
// the calibration scenarios' table in simulate.cpp.
#include <string>
#include <vector>

#include "app/magcal/arguments.h"

namespace magcal::cli {

/// "family-<member>" for every member of the motion family (core/simulation/motion_family.h).
std::vector<std::string> familyScenarioNames();

/// Writes DATA.csv (t, mag_x..z raw uT, acc_x..z, gyr_x..z, ref_heading_deg, true_heading_deg,
/// true_roll_deg, true_pitch_deg) and TRUTH.json (calibration, reference lag, disturbance).
int simulateHeadingScenario(const Arguments& args, const std::string& scenario,
                            const std::string& dataPath, const std::string& truthPath);

}  // namespace magcal::cli
