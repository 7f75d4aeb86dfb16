#pragma once
// The calibration file: versioned JSON holding a whole FitResult plus where it came from
// (docs/calibration-file.md). Readers validate every key they use; unknown keys are kept out of
// the way, and an optional "heading_model" object travels through unchanged.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "core/calibration/fit.h"

namespace magcal::io {

inline constexpr int kCalibrationFileVersion = 1;

struct Provenance {
  std::string inputFile;    ///< as given on the command line
  std::string inputSha256;  ///< of the input file's bytes
  std::size_t sampleCount = 0;
  std::string createdUtc;                         ///< ISO 8601, e.g. 2026-12-14T01:02:03Z
  std::string software;                           ///< "magcal 0.1.0"
  std::optional<std::array<double, 3>> location;  ///< lat, lon (deg), altitude (m)
  std::optional<std::string> date;                ///< YYYY-MM-DD the WMM was evaluated for
};

struct CalibrationFile {
  FitResult fit;  ///< calibration.unit is the unit of the raw input the correction expects
  bool robust = false;
  std::string outputUnit = "unknown";  ///< unit of W (raw - b): "uT" when known or scaled by WMM
  std::optional<double> expectedFieldStrength;  ///< |B| from the WMM, uT
  std::optional<double> expectedInclinationDeg, expectedDeclinationDeg;
  Provenance provenance;
  std::optional<nlohmann::json> headingModel;  ///< owned by the heading engine
};

nlohmann::json toJson(const CalibrationFile& file);
/// Validates and converts; InputError(source, 0, "key 'x': ...") on anything missing or wrong.
CalibrationFile calibrationFromJson(const nlohmann::json& json, const std::string& source);

/// The file's text as writeCalibrationFile writes it (pretty-printed JSON).
[[nodiscard]] std::string calibrationFileText(const CalibrationFile& file);
/// Atomic write (temporary file + rename), pretty-printed.
void writeCalibrationFile(const std::string& path, const CalibrationFile& file);
/// Reads and validates; JSON syntax errors name the line.
CalibrationFile readCalibrationFile(const std::string& path);

/// Current UTC time as ISO 8601.
std::string utcNowIso8601();

}  // namespace magcal::io
