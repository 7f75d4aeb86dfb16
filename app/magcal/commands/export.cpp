// magcal export: a calibration file in the format an autopilot, a firmware or MATLAB loads.
#include <iostream>

#include "app/magcal/arguments.h"
#include "app/magcal/command_registry.h"
#include "core/export/calibration_export.h"
#include "core/io/atomic_write.h"
#include "core/io/calibration_file.h"

namespace magcal::cli {
namespace {

int runExport(const std::vector<std::string>& argv) {
  const Arguments args(
      argv, {"--format", "-o", "--output", "--instance", "--sysid", "--compid", "--name"},
      {"--drop-rotation"});
  args.requirePositional(1, "CAL.json");
  const std::string calPath = args.positional()[0];
  const std::string formatText = args.required("--format");
  const auto format = exporting::parseExportFormat(formatText);
  if (!format)
    throw UsageError("--format must be " + exporting::formatNames() + ", not '" + formatText + "'");
  const std::string output = args.value("-o").value_or(args.value("--output").value_or(""));
  if (output.empty()) throw UsageError("option -o FILE is required");

  using exporting::ExportFormat;
  auto onlyFor = [&](const std::string& option, std::initializer_list<ExportFormat> formats) {
    if (!args.value(option)) return;
    for (auto f : formats)
      if (f == *format) return;
    throw UsageError(option + " does not apply to --format " + formatText);
  };
  onlyFor("--instance", {ExportFormat::ArduPilot, ExportFormat::Px4});
  onlyFor("--sysid", {ExportFormat::Px4});
  onlyFor("--compid", {ExportFormat::Px4});
  onlyFor("--name", {ExportFormat::CHeader});

  exporting::ExportOptions options;
  options.source = calPath;
  options.asymmetric = args.flag("--drop-rotation") ? exporting::AsymmetricMatrix::DropRotation
                                                    : exporting::AsymmetricMatrix::Refuse;
  options.instance = static_cast<int>(args.integer("--instance", -1));
  options.systemId = static_cast<int>(args.integer("--sysid", 1));
  options.componentId = static_cast<int>(args.integer("--compid", 1));
  if (options.systemId < 1 || options.systemId > 255 || options.componentId < 0 ||
      options.componentId > 255)
    throw UsageError("--sysid must be 1..255 and --compid 0..255 (MAVLink ids)");
  options.cPrefix = args.value("--name", "magcal");

  const auto file = io::readCalibrationFile(calPath);
  const auto result = exporting::exportCalibration(file, *format, options);
  io::writeFileAtomically(output, result.bytes);
  for (const auto& warning : result.warnings)
    std::cerr << "magcal export: warning: " << warning << "\n";
  std::cerr << "magcal export: " << calPath << " -> " << output << " ("
            << exporting::formatName(*format) << ", " << result.bytes.size() << " bytes)\n";
  return kOk;
}

}  // namespace

MAGCAL_REGISTER_COMMAND(Command{
    "export", "write a calibration for ArduPilot, PX4, a MotionCal board, C or MATLAB",
    "usage: magcal export CAL.json --format FORMAT -o FILE [--drop-rotation]\n"
    "                     [--instance N] [--sysid N] [--compid N] [--name PREFIX]\n\n"
    "FORMAT (formulas and sources in docs/calibration-file.md, \"Exports\"):\n"
    "  ardupilot         COMPASS_OFS/DIA/ODI/SCALE as NAME,VALUE lines (Mission Planner, "
    "MAVProxy)\n"
    "                    in mGauss: corrected = M * (SCALE * (raw + OFS)); --instance 1..3\n"
    "  px4               CAL_MAGn_XOFF.. XSCALE.. XODIAG.. in gauss, QGroundControl's "
    "tab-separated\n"
    "                    file: corrected = S * (raw - OFF); --instance 0..3, --sysid/--compid\n"
    "  motioncal-eeprom  the 68-byte image MotionCal sends and Adafruit_Sensor_Calibration stores\n"
    "  c-header          static const float arrays and an inline apply function; --name PREFIX\n"
    "  matlab            A, b, expmfs for MATLAB's C = (D - b) * A (A = W')\n\n"
    "ArduPilot, PX4 and the EEPROM hold only a symmetric matrix and need a physical input unit.\n"
    "A non-symmetric W is refused unless --drop-rotation, which exports S of W = R S and reports\n"
    "the angle of the rotation R left out. Values the target would reject give warnings.",
    runExport});

}  // namespace magcal::cli
