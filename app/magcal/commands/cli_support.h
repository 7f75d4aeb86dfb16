#pragma once
// Pieces several sub-commands share: --location/--date parsing and the WMM look-up, CSV cell
// quoting. Kept here (not in core/) because they turn command-line text into core types.
#include <array>
#include <optional>
#include <string>

#include "app/magcal/arguments.h"
#include "core/geomag/wmm.h"

namespace magcal::cli {

struct ExpectedField {
  std::array<double, 3> location{};  ///< lat, lon (deg), altitude (m)
  std::string date;                  ///< YYYY-MM-DD
  double decimalYear = 0;
  geomag::FieldElements field;
  bool dateOutsideModel = false;  ///< WMM2025 covers 2025.0 to 2030.0
};

/// Parses --location LAT,LON[,ALT_M] (UsageError if malformed or out of range); nullopt if absent.
std::optional<std::array<double, 3>> parseLocation(const Arguments& args);

/// --location (and --date, default today UTC) through the WMM (--wmm-file or the default lookup).
/// nullopt when --location is absent; --date without --location is a usage error.
std::optional<ExpectedField> expectedField(const Arguments& args);

/// Today's date as YYYY-MM-DD (UTC).
std::string todayUtc();

/// A CSV cell, quoted when it holds a comma, quote or blank edge.
std::string csvCell(const std::string& text);

}  // namespace magcal::cli
