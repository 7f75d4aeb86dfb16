#pragma once
// One entry point for every export format (magcal export, the workstation): the bytes of the file
// to write and the warnings to show. Formulas and sources: docs/calibration-file.md, "Exports".
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/export/export_correction.h"
#include "core/io/calibration_file.h"

namespace magcal::exporting {

enum class ExportFormat { ArduPilot, Px4, MotionCalEeprom, CHeader, Matlab };

/// "ardupilot", "px4", "motioncal-eeprom", "c-header", "matlab"; nullopt for anything else.
[[nodiscard]] std::optional<ExportFormat> parseExportFormat(std::string_view name);
[[nodiscard]] std::string_view formatName(ExportFormat format);
/// All format names, '|'-separated, for usage text and error messages.
[[nodiscard]] std::string formatNames();

struct ExportOptions {
  AsymmetricMatrix asymmetric = AsymmetricMatrix::Refuse;
  int instance = -1;    ///< ArduPilot compass 1..3 (default 1), PX4 CAL_MAG 0..3 (default 0)
  int systemId = 1;     ///< PX4/QGroundControl vehicle id
  int componentId = 1;  ///< PX4/QGroundControl component id
  std::string cPrefix = "magcal";      ///< C header symbol prefix
  std::string source = "calibration";  ///< the calibration file's name, for messages and comments
};

struct ExportResult {
  std::string bytes;  ///< the file content (binary for motioncal-eeprom)
  std::vector<std::string> warnings;
};

/// InputError(options.source, ...) when the calibration cannot be expressed in the target
/// (unknown units, a non-symmetric W without DropRotation, an instance out of range).
[[nodiscard]] ExportResult exportCalibration(const io::CalibrationFile& file, ExportFormat format,
                                             const ExportOptions& options);

}  // namespace magcal::exporting
