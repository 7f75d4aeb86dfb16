// magcal write-cal: write a validated calibration into a device and prove it by reading it back.
#include <iostream>

#include "app/magcal/arguments.h"
#include "app/magcal/command_registry.h"
#include "app/magcal/commands/calibration_write.h"
#include "core/io/calibration_file.h"

namespace magcal::cli {
namespace {

int runWriteCal(const std::vector<std::string>& argv) {
  const Arguments args(argv, {"--protocol", "--port", "--calibration", "--baud", "--timeout-ms"},
                       {});
  args.requirePositional(0, "no positional arguments");
  DeviceWriteTarget target;
  target.protocol = args.required("--protocol");
  target.port = args.required("--port");
  const std::string path = args.required("--calibration");
  const long timeoutMs = args.integer("--timeout-ms", 1500);
  if (timeoutMs <= 0) throw UsageError("--timeout-ms must be positive");
  target.answerTimeoutMs = static_cast<int>(timeoutMs);
  target.baud = static_cast<int>(args.integer("--baud", 115200));

  const io::CalibrationFile file = io::readCalibrationFile(path);
  checkWritable(target, file, path);
  if (!file.fit.verdict.pass) {
    std::cerr << "magcal write-cal: refused: " << path
              << " did not pass validation, nothing was written to the device\n";
    for (const auto& reason : file.fit.verdict.reasons) std::cerr << "  - " << reason << "\n";
    return kFailure;
  }
  const device::WriteResult result = writeCalibrationToDevice(target, file);
  for (const auto& step : result.steps) std::cout << "  " << step << "\n";
  if (!result.ok()) {
    std::cerr << "magcal write-cal: failed (" << device::failureName(result.failure)
              << "): " << result.reason << "\n";
    return kFailure;
  }
  std::cout << "calibration written to " << target.port << " and verified by read-back\n";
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
