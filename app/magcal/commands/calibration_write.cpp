#include "app/magcal/commands/calibration_write.h"

#include <cmath>

#include "app/magcal/arguments.h"
#include "app/magcal/commands/device_cli_support.h"
#include "core/common/input_error.h"
#include "device/writeback/calibration_writer.h"

namespace magcal::cli {

void checkWritable(const DeviceWriteTarget& target, const io::CalibrationFile& file,
                   const std::string& source) {
  if (target.protocol != "motioncal" && target.protocol != "mahrs")
    throw UsageError("--protocol must be motioncal or mahrs for a write, not '" + target.protocol +
                     "'");
  const Calibration& cal = file.fit.calibration;
  if (cal.unit != "uT" && file.outputUnit != "uT")
    throw InputError(
        source, 0,
        "calibration is in '" + cal.unit +
            "'; devices apply it to readings in uT (fit with a uT input or --location)");
}

device::WriteResult writeCalibrationToDevice(const DeviceWriteTarget& target,
                                             const io::CalibrationFile& file) {
  const Calibration& cal = file.fit.calibration;
  device::WriteOptions options;
  options.validationPassed = file.fit.verdict.pass;
  options.answerTimeoutMs = target.answerTimeoutMs;
  auto stream = openStream(target.protocol, target.port, target.baud);
  stream->start();
  device::WriteResult result;
  if (target.protocol == "motioncal") {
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
  return result;
}

}  // namespace magcal::cli
