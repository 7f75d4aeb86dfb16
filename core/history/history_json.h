#pragma once
// JSON forms of history records, diffs and drift: the CLI's --json output and what the GUI's
// history view reads (docs/history.md).
#include <nlohmann/json.hpp>

#include "core/history/history_store.h"

namespace magcal::history {

/// Every field; `withCalibration` adds the full calibration file object and the report text.
nlohmann::json toJson(const HistoryRecord& record, bool withCalibration);
nlohmann::json toJson(const std::vector<ParameterChange>& changes);
nlohmann::json toJson(const std::vector<DriftPoint>& drift);

}  // namespace magcal::history
