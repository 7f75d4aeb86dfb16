#pragma once
// Pieces the device sub-commands (stream, record, replay, write-cal, ports) share: opening a port
// with its codec, stopping cleanly on Ctrl-C, printing stream statistics.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "device/stream/sample_csv.h"
#include "device/stream/stream_reader.h"

namespace magcal::cli {

/// Installs SIGINT/SIGTERM handlers; stopRequested() turns true when one arrives.
void installStopHandlers();
[[nodiscard]] bool stopRequested();

/// Opens PORT (device path or tcp://HOST:PORT) with the codec of `protocol`.
/// Unknown protocol: InputError (exit 2); a port that cannot be opened: TransportError (exit 1).
std::unique_ptr<device::StreamReader> openStream(const std::string& protocol,
                                                 const std::string& port, int baud,
                                                 device::StreamOptions options = {});

/// Where decoded samples go: a CSV file (written atomically) or, without one, CSV on stdout with
/// the columns of the first sample.
class SampleOutput {
 public:
  explicit SampleOutput(const std::optional<std::string>& path);
  void write(const std::vector<Sample>& samples);
  void close();

 private:
  std::unique_ptr<device::SampleCsvWriter> csv_;
  std::optional<device::CsvColumns> stdoutColumns_;
};

/// Multi-line statistics for stderr.
[[nodiscard]] std::string statisticsReport(const device::StreamStats& stats);

}  // namespace magcal::cli
