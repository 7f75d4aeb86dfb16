// magcal apply: apply a calibration file to a recording; writes the input columns plus
// mx_cal, my_cal, mz_cal.
#include <iomanip>
#include <iostream>

#include "app/magcal/arguments.h"
#include "app/magcal/command_registry.h"
#include "app/magcal/commands/cli_support.h"
#include "core/common/input_error.h"
#include "core/io/atomic_write.h"
#include "core/io/calibration_file.h"
#include "core/io/magnetometer_reader.h"

namespace magcal::cli {
namespace {

int runApply(const std::vector<std::string>& argv) {
  const Arguments args(argv, {"-o", "--output"}, {});
  args.requirePositional(2, "CAL.json and INPUT");
  const std::string calPath = args.positional()[0], input = args.positional()[1];
  const std::string output = args.value("-o").value_or(args.value("--output").value_or(""));
  if (output.empty()) throw UsageError("option -o OUT.csv is required");
  const auto cal = io::readCalibrationFile(calPath);
  io::ReadOptions readOptions;
  readOptions.minSamples = 1;
  readOptions.checkGeometry = false;  // a stationary recording is fine to correct
  const auto data = io::readMagnetometerFile(input, readOptions);

  // Same physical unit as the calibration expects? Convert when both are known.
  double inputScale = 1.0;
  const auto calUnit = io::microteslaPerUnit(cal.fit.calibration.unit);
  const auto dataUnit = io::microteslaPerUnit(data.unit);
  if (calUnit && dataUnit) {
    inputScale = *dataUnit / *calUnit;
  } else if (cal.fit.calibration.unit != data.unit && data.unit != "unknown" &&
             cal.fit.calibration.unit != "unknown") {
    throw InputError(input, 0,
                     "unit " + data.unit + " does not match the calibration's input unit " +
                         cal.fit.calibration.unit);
  }
  const Calibration& c = cal.fit.calibration;
  io::writeFileAtomically(output, [&](std::ostream& out) {
    for (const auto& name : data.table.columns) out << csvCell(name) << ',';
    out << "mx_cal,my_cal,mz_cal\n" << std::setprecision(9);
    for (std::size_t i = 0; i < data.mag.size(); ++i) {
      for (const auto& cell : data.table.rows[i].cells) out << csvCell(cell) << ',';
      const Eigen::Vector3d m = c.apply(data.mag[i] * inputScale);
      out << m.x() << ',' << m.y() << ',' << m.z() << '\n';
    }
  });
  std::cerr << "magcal apply: " << data.mag.size() << " samples from " << input << " -> " << output
            << " (calibrated unit " << cal.outputUnit << ")\n";
  return kOk;
}

}  // namespace

MAGCAL_REGISTER_COMMAND(Command{
    "apply", "apply a calibration file to a recording",
    "usage: magcal apply CAL.json INPUT -o OUT.csv\n"
    "  OUT.csv holds every input column plus mx_cal,my_cal,mz_cal = W (raw - hard_iron).\n"
    "  INPUT may be in another known unit than the calibration (uT, mG, G, nT): it is converted.",
    runApply});

}  // namespace magcal::cli
