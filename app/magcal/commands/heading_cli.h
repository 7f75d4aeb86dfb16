#pragma once
// What `magcal train` and `magcal evaluate` share: the options that read a heading recording and
// the pipeline from files to aligned heading data.
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>

#include "app/magcal/arguments.h"
#include "core/evaluation/heading_data.h"

namespace magcal::cli {

/// The shared value options (--calibration, --reference-column, --frame, --reference-frame,
/// --motion) plus `extra`.
std::set<std::string> headingValueOptions(std::set<std::string> extra);

struct HeadingInput {
  std::string inputPath, calibrationPath, referenceName;
  evaluation::HeadingData data;
  std::optional<nlohmann::json> calibrationHeadingModel;  ///< "heading_model" of CAL.json
};

/// Reads INPUT.csv (positional 0) and --calibration, runs the heading pipeline. InputError for bad
/// files (exit 2), UsageError for bad options.
HeadingInput loadHeadingInput(const Arguments& args);

}  // namespace magcal::cli
