#pragma once
// Pieces the device sub-commands (stream, record, replay, write-cal, ports) share: opening a port
// with its codec, stopping cleanly on Ctrl-C, printing stream statistics.
#include <memory>
#include <string>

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

/// Multi-line statistics for stderr.
[[nodiscard]] std::string statisticsReport(const device::StreamStats& stats);

}  // namespace magcal::cli
