// magcal write-cal: write a validated calibration into a device and prove it by reading it back.
#include <iostream>
#include <thread>

#include "app/magcal/arguments.h"
#include "app/magcal/command_registry.h"
#include "app/magcal/commands/device_cli_support.h"
#include "core/common/input_error.h"
#include "core/io/calibration_file.h"
#include "device/writeback/calibration_writer.h"

namespace magcal::cli {
namespace {

int runWriteCal(const std::vector<std::string>& argv) {
  const Arguments args(argv, {"--protocol", "--port", "--calibration", "--baud", "--timeout-ms"},
                       {});
  args.requirePositional(0, "no positional arguments");
  const std::string protocol = args.required("--protocol");
  if (protocol != "motioncal" && protocol != "mahrs")
    throw UsageError("--protocol must be motioncal or mahrs for write-cal, not '" + protocol + "'");
  const std::string port = args.required("--port");
  const std::string path = args.required("--calibration");
  const long timeoutMs = args.integer("--timeout-ms", 1500);
  if (timeoutMs <= 0) throw UsageError("--timeout-ms must be positive");

  const io::CalibrationFile file = io::readCalibrationFile(path);
  const Calibration& cal = file.fit.calibration;
  if (cal.unit != "uT" && file.outputUnit != "uT")
    throw InputError(
        path, 0,
        "calibration is in '" + cal.unit +
            "'; devices apply it to readings in uT (fit with a uT input or --location)");
  device::WriteOptions options;
  options.validationPassed = file.fit.verdict.pass;
  options.answerTimeoutMs = static_cast<int>(timeoutMs);
  if (!options.validationPassed) {
    std::cerr << "magcal write-cal: refused: " << path
              << " did not pass validation, nothing was written to the device\n";
    for (const auto& reason : file.fit.verdict.reasons) std::cerr << "  - " << reason << "\n";
    return kFailure;
  }

  auto stream = openStream(protocol, port, static_cast<int>(args.integer("--baud", 115200)));
  stream->start();
  device::WriteResult result;
  if (protocol == "motioncal") {
    result = device::writeMotionCal(*stream, device::toMotionCal(cal), options);
  } else {
    auto image = device::toMahrsImage(cal);
    image.scale = file.fit.physical.scale;
    const double rad = M_PI / 180.0;
    image.nonOrthogonality = Eigen::Vector3d(file.fit.physical.alphaDeg, file.fit.physical.betaDeg,
                                             file.fit.physical.gammaDeg) *
                             rad;
    if (file.headingModel) {
      std::string blob = file.headingModel->dump();
      image.neuralModel.assign(blob.begin(), blob.end());
    }
    result = device::writeMahrs(*stream, image, options);
  }
  stream->stop();
  for (const auto& step : result.steps) std::cout << "  " << step << "\n";
  if (!result.ok()) {
    std::cerr << "magcal write-cal: failed (" << device::failureName(result.failure)
              << "): " << result.reason << "\n";
    return kFailure;
  }
  std::cout << "calibration written to " << port << " and verified by read-back\n";
  return kOk;
}

}  // namespace

MAGCAL_REGISTER_COMMAND(Command{
    "write-cal", "write a validated calibration into a device, verified by read-back",
    "usage: magcal write-cal --protocol motioncal|mahrs --port PORT --calibration CAL.json\n"
    "                        [--baud N] [--timeout-ms MS]\n\n"
    "Only a calibration whose verdict passed is written. motioncal: the 68-byte packet, confirmed\n"
    "by the board's Cal1:/Cal2: echoes. mahrs: staged, read back and CRC-compared, committed, "
    "then\n"
    "the active slot is read back. Any failure names the step and exits 1; the device keeps its\n"
    "previous calibration.",
    runWriteCal});

}  // namespace magcal::cli
