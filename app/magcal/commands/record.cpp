// magcal record: raw bytes of one or two ports with host timestamps, crash-safe.
#include <chrono>
#include <iostream>

#include "app/magcal/arguments.h"
#include "app/magcal/command_registry.h"
#include "app/magcal/commands/device_cli_support.h"
#include "device/recording/recorder.h"
#include "device/transport/open_transport.h"

namespace magcal::cli {
namespace {

/// Records without decoding when no protocol is given: counts bytes only.
class PassThrough : public codec::Decoder {
 public:
  std::string_view protocol() const override { return "raw"; }
  void feed(const std::uint8_t*, std::size_t size, double) override { stats_.bytes += size; }
  void finish() override {}
  void reset() override {}
};

int runRecord(const std::vector<std::string>& argv) {
  const Arguments args(
      argv,
      {"--port", "--port2", "--protocol", "--protocol2", "--baud", "--duration", "-o", "--output"},
      {});
  args.requirePositional(0, "no positional arguments");
  std::vector<std::pair<std::string, std::string>> ports = {
      {args.required("--port"), args.value("--protocol", "")}};
  if (auto p2 = args.value("--port2")) ports.emplace_back(*p2, args.value("--protocol2", ""));
  auto output = args.value("-o");
  if (!output) output = args.value("--output");
  if (!output) throw UsageError("option -o SESSION is required");
  const double duration = args.number("--duration", 0.0);
  const int baud = static_cast<int>(args.integer("--baud", 115200));

  std::vector<device::RecordedPort> header;
  std::vector<std::unique_ptr<codec::Decoder>> decoders;
  for (const auto& [port, protocol] : ports) {
    header.push_back({port, protocol});
    decoders.push_back(protocol.empty() ? std::make_unique<PassThrough>()
                                        : codec::makeDecoder(protocol));
  }
  std::vector<std::unique_ptr<device::Transport>> transports;
  for (const auto& [port, protocol] : ports)
    transports.push_back(device::openTransport(port, baud));
  installStopHandlers();
  device::Recorder recorder(*output, header);
  std::vector<std::unique_ptr<device::StreamReader>> streams;
  for (std::size_t i = 0; i < ports.size(); ++i) {
    device::StreamOptions o;
    o.recorder = &recorder;
    o.recorderPort = static_cast<std::uint8_t>(i);
    streams.push_back(std::make_unique<device::StreamReader>(std::move(transports[i]),
                                                             std::move(decoders[i]), o));
  }
  for (auto& s : streams) s->start();
  std::cerr << "recording " << ports.size() << " port(s) into " << *output << "\n";
  const auto t0 = std::chrono::steady_clock::now();
  while (!stopRequested()) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    for (auto& s : streams) (void)s->samples().takeAll();  // decoded only for the statistics
    if (recorder.failure()) break;
    bool anyRunning = false;
    for (auto& s : streams) anyRunning = anyRunning || s->running();
    if (!anyRunning) break;
    if (duration > 0 &&
        std::chrono::steady_clock::now() - t0 >= std::chrono::duration<double>(duration))
      break;
  }
  bool vanished = false;
  for (auto& s : streams) {
    s->stop();
    auto st = s->stats();
    vanished = vanished || st.state == device::StreamState::Vanished;
    std::cerr << statisticsReport(st);
  }
  recorder.flush();
  if (auto failure = recorder.failure()) {
    std::cerr << "magcal record: " << *failure << "\n";
    return kFailure;
  }
  std::cerr << "wrote " << recorder.bytesWritten() << " bytes to " << *output << "\n";
  return vanished ? kFailure : kOk;
}

}  // namespace

MAGCAL_REGISTER_COMMAND(Command{
    "record", "record the raw bytes of one or two ports with host timestamps (crash-safe)",
    "usage: magcal record --port PORT [--protocol P] [--port2 PORT --protocol2 P] [--baud N]\n"
    "                     [--duration S] -o SESSION\n\n"
    "Every chunk is appended with its monotonic host time as it arrives (written to the kernel\n"
    "within milliseconds by a writer thread, synced each second), so a killed recorder leaves a\n"
    "readable file. SESSION must not exist. A write that fails (full disk, I/O error) stops the\n"
    "recording with exit status 1; the file keeps every complete record written before.\n"
    "Protocols are optional: given, the streams are also decoded for the statistics and replay\n"
    "knows them. Play back with 'magcal replay'.",
    runRecord});

}  // namespace magcal::cli
