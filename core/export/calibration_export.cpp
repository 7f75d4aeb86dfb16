#include "core/export/calibration_export.h"

#include <array>

#include "core/common/input_error.h"
#include "core/export/ardupilot_params.h"
#include "core/export/motioncal_eeprom.h"
#include "core/export/px4_params.h"
#include "core/export/source_code_exports.h"

namespace magcal::exporting {
namespace {

struct FormatInfo {
  ExportFormat format;
  std::string_view name, target;
};
constexpr std::array<FormatInfo, 5> kFormats = {{
    {ExportFormat::ArduPilot, "ardupilot", "ArduPilot"},
    {ExportFormat::Px4, "px4", "PX4"},
    {ExportFormat::MotionCalEeprom, "motioncal-eeprom", "the MotionCal EEPROM image"},
    {ExportFormat::CHeader, "c-header", "a C header"},
    {ExportFormat::Matlab, "matlab", "MATLAB"},
}};

const FormatInfo& info(ExportFormat format) {
  for (const auto& f : kFormats)
    if (f.format == format) return f;
  return kFormats[0];
}

/// Provenance lines every text export starts with.
std::vector<std::string> comments(const io::CalibrationFile& file, const ExportOptions& options,
                                  ExportFormat format) {
  const auto& p = file.provenance;
  std::vector<std::string> lines = {
      "Magnetometer calibration for " + std::string(info(format).target) + ", exported by " +
          (p.software.empty() ? std::string("magcal") : p.software) + " from " + options.source,
      "fitted " + p.createdUtc + " on " + std::to_string(p.sampleCount) + " samples of " +
          p.inputFile + " (SHA-256 " + p.inputSha256 + ")",
      std::string("verdict: ") + (file.fit.verdict.pass ? "pass" : "FAIL") + ", residual RMS " +
          decimal(file.fit.residualRms, 3) + " " + file.outputUnit};
  if (format == ExportFormat::ArduPilot || format == ExportFormat::Px4)
    lines.push_back(
        "assumes the fitted readings are this autopilot's own raw readings of the "
        "magnetometer, in the vehicle frame (ROT/ORIENT none)");
  for (auto& line : lines)  // file names end up in comments: keep each on its own line
    for (char& c : line)
      if (c == '\n' || c == '\r') c = ' ';
  return lines;
}

int checkedInstance(const ExportOptions& o, int fallback, int low, int high,
                    const std::string& target) {
  const int instance = o.instance < 0 ? fallback : o.instance;
  if (instance < low || instance > high)
    throw InputError("--instance", 0,
                     target + " magnetometer instance must be " + std::to_string(low) + ".." +
                         std::to_string(high) + ", not " + std::to_string(instance));
  return instance;
}

}  // namespace

std::optional<ExportFormat> parseExportFormat(std::string_view name) {
  for (const auto& f : kFormats)
    if (f.name == name) return f.format;
  return std::nullopt;
}

std::string_view formatName(ExportFormat format) { return info(format).name; }

std::string formatNames() {
  std::string names;
  for (const auto& f : kFormats) names += (names.empty() ? "" : "|") + std::string(f.name);
  return names;
}

ExportResult exportCalibration(const io::CalibrationFile& file, ExportFormat format,
                               const ExportOptions& options) {
  ExportResult result;
  if (!file.fit.verdict.pass)
    result.warnings.push_back(options.source +
                              " did not pass validation: check its verdict before using it");
  const auto header = comments(file, options, format);
  if (format == ExportFormat::CHeader) {
    result.bytes = cHeader(file, options.cPrefix, header);
    return result;
  }
  if (format == ExportFormat::Matlab) {
    result.bytes = matlabScript(file, header);
    return result;
  }
  const MicroteslaCorrection correction = microteslaCorrection(file, options.source);
  const Eigen::Matrix3d symmetric =
      symmetricForTarget(correction.matrix, options.asymmetric, std::string(info(format).target),
                         options.source, result.warnings);
  if (format == ExportFormat::ArduPilot) {
    const int instance = checkedInstance(options, 1, 1, 3, "ArduPilot");
    result.bytes =
        arduPilotParamFile(toArduPilot(symmetric, correction, result.warnings), instance, header);
  } else if (format == ExportFormat::Px4) {
    Px4FileOptions px4;
    px4.instance = checkedInstance(options, 0, 0, 3, "PX4");
    px4.systemId = options.systemId;
    px4.componentId = options.componentId;
    result.bytes = px4ParamFile(toPx4(symmetric, correction, result.warnings), px4, header);
    result.warnings.push_back("PX4 applies CAL_MAG" + std::to_string(px4.instance) +
                              "_* only while CAL_MAG" + std::to_string(px4.instance) +
                              "_ID matches the magnetometer's device id (kept as it is on the "
                              "vehicle; the file does not set it)");
  } else {
    const auto image = motionCalEepromImage(symmetric, correction);
    result.bytes.assign(image.begin(), image.end());
  }
  return result;
}

}  // namespace magcal::exporting
