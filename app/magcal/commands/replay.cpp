// magcal replay: play one port of a raw recording through its codec, at the original timing or
// as fast as possible, into the same CSV `magcal stream` writes.
#include <iostream>

#include "app/magcal/arguments.h"
#include "app/magcal/command_registry.h"
#include "app/magcal/commands/device_cli_support.h"
#include "core/common/input_error.h"
#include "device/stream/sample_csv.h"
#include "device/transport/replay_transport.h"

namespace magcal::cli {
namespace {

int runReplay(const std::vector<std::string>& argv) {
  const Arguments args(argv, {"--port-index", "--speed", "--protocol", "--output", "-o"},
                       {"--fast"});
  args.requirePositional(1, "the recording SESSION");
  const std::string path = args.positional()[0];
  const long index = args.integer("--port-index", 0);
  if (index < 0) throw UsageError("--port-index must not be negative");
  double speed = args.flag("--fast") ? 0.0 : args.number("--speed", 1.0);
  if (speed < 0) throw UsageError("--speed must not be negative (0 = as fast as possible)");
  auto output = args.value("--output");
  if (!output) output = args.value("-o");

  auto transport =
      std::make_unique<device::ReplayTransport>(path, static_cast<std::size_t>(index), speed);
  std::string protocol = args.value("--protocol", transport->reader().ports()[index].protocol);
  if (protocol.empty())
    throw InputError(
        path, 0,
        "port " + std::to_string(index) + " was recorded without a protocol; give --protocol");
  installStopHandlers();
  device::StreamOptions options;
  options.preConnect.windowS = 0;  // a recording's gaps all count; fast replays squeeze host time
  device::StreamReader stream(std::move(transport), codec::makeDecoder(protocol), options);
  SampleOutput out(output);
  stream.start();
  while (!stopRequested() && stream.running()) out.write(stream.samples().waitAndTake(100));
  stream.stop();
  out.write(stream.samples().takeAll());
  out.close();
  auto stats = stream.stats();
  std::cerr << statisticsReport(stats);
  // The end of a recording is the expected way for a replay to finish.
  return kOk;
}

}  // namespace

MAGCAL_REGISTER_COMMAND(Command{
    "replay", "play a raw recording back through its codec into CSV",
    "usage: magcal replay SESSION [--port-index N] [--speed K | --fast] [--protocol P]\n"
    "                     [--output FILE.csv]\n\n"
    "Replays port N (default 0) of a recording made by 'magcal record' at its original timing\n"
    "(--speed 1), K times faster, or as fast as possible (--fast). A truncated last record, as a\n"
    "killed recorder leaves, is skipped. CSV columns as for 'magcal stream'.",
    runReplay});

}  // namespace magcal::cli
