// magcal stream: decode a live stream into CSV and print the stream statistics at the end.
#include <chrono>
#include <iostream>

#include "app/magcal/arguments.h"
#include "app/magcal/command_registry.h"
#include "app/magcal/commands/device_cli_support.h"
#include "device/stream/sample_csv.h"
#include "device/stream/xsens_setup.h"

namespace magcal::cli {
namespace {

int runStream(const std::vector<std::string>& argv) {
  const Arguments args(argv,
                       {"--protocol", "--port", "--baud", "--duration", "--output", "-o", "--rate"},
                       {"--configure"});
  args.requirePositional(0, "no positional arguments");
  const std::string protocol = args.required("--protocol");
  const std::string port = args.required("--port");
  const long baud = args.integer("--baud", 115200);
  const double duration = args.number("--duration", 0.0);
  if (baud <= 0) throw UsageError("--baud must be positive");
  if (duration < 0) throw UsageError("--duration must not be negative");
  auto output = args.value("--output");
  if (!output) output = args.value("-o");

  installStopHandlers();
  auto stream = openStream(protocol, port, static_cast<int>(baud));
  SampleOutput out(output);
  stream->start();
  if (args.flag("--configure")) {
    if (protocol != "xsens") throw UsageError("--configure is only for --protocol xsens");
    const long rate = args.integer("--rate", 100);
    if (rate <= 0 || rate > 2000) throw UsageError("--rate must be in 1..2000 Hz");
    auto setup =
        device::configureXsens(*stream, device::referenceOutputs(static_cast<std::uint16_t>(rate)));
    for (const auto& p : setup.problems) std::cerr << "magcal stream: " << p << "\n";
    for (const auto& n : setup.notes) std::cerr << "magcal stream: note: " << n << "\n";
    if (!setup.ok) {
      stream->stop();
      return kFailure;
    }
    std::cerr << "configured Xsens device " << std::hex << setup.deviceId << std::dec
              << (setup.productCode.empty() ? "" : " (" + setup.productCode + ")")
              << (setup.firmwareRevision.empty() ? "" : ", firmware " + setup.firmwareRevision)
              << ": " << setup.applied.size() << " outputs acknowledged as requested\n";
  }
  const auto t0 = std::chrono::steady_clock::now();
  while (!stopRequested()) {
    out.write(stream->samples().waitAndTake(100));
    if (!stream->running()) break;  // vanished
    if (duration > 0 &&
        std::chrono::steady_clock::now() - t0 >= std::chrono::duration<double>(duration))
      break;
  }
  stream->stop();
  out.write(stream->samples().takeAll());
  out.close();
  const auto stats = stream->stats();
  std::cerr << statisticsReport(stats);
  return stats.state == device::StreamState::Vanished ? kFailure : kOk;
}

}  // namespace

MAGCAL_REGISTER_COMMAND(Command{
    "stream", "decode a live serial/pty/TCP stream into CSV, with statistics",
    "usage: magcal stream --protocol xsens|motioncal|nmea|mahrs --port PORT [--baud N]\n"
    "                     [--duration S] [--output FILE.csv] [--configure [--rate HZ]]\n\n"
    "PORT is a device path (/dev/ttyUSB0, /dev/pts/5) or tcp://HOST:PORT. Without --duration,\n"
    "streams until Ctrl-C. Without --output, CSV goes to stdout. Columns (present only when the\n"
    "protocol carries them): t (host monotonic s), t_device (s), counter, mag_x..z (uT, Xsens "
    "a.u.),\n"
    "acc_x..z (m/s^2), gyr_x..z (rad/s), roll_deg,pitch_deg,yaw_deg, qw,qx,qy,qz (body to ENU),\n"
    "heading_deg, status. Statistics go to stderr. Exit 1 if the device vanished (the CSV keeps\n"
    "what arrived before). --configure (Xsens): GoToConfig, ReqDID, SetOutputConfiguration\n"
    "(counter, time, quaternion, acc, gyro, field, status at --rate, ack compared),\n"
    "GoToMeasurement before streaming.",
    runStream});

}  // namespace magcal::cli
