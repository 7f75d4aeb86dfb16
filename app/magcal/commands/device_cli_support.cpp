#include "app/magcal/commands/device_cli_support.h"

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <stdexcept>

#include <unistd.h>

#include "device/transport/open_transport.h"

namespace magcal::cli {
namespace {
volatile std::sig_atomic_t stopFlag = 0;
void onStop(int) { stopFlag = 1; }
}  // namespace

void installStopHandlers() {
  std::signal(SIGINT, onStop);
  std::signal(SIGTERM, onStop);
  std::signal(SIGPIPE, SIG_IGN);
}

bool stopRequested() { return stopFlag != 0; }

std::unique_ptr<device::StreamReader> openStream(const std::string& protocol,
                                                 const std::string& port, int baud,
                                                 device::StreamOptions options) {
  auto decoder = codec::makeDecoder(protocol);  // first: a typo in --protocol is bad input
  return std::make_unique<device::StreamReader>(device::openTransport(port, baud),
                                                std::move(decoder), std::move(options));
}

std::string statisticsReport(const device::StreamStats& s) {
  char text[1024];
  double span = s.lastDataTime > s.firstDataTime ? s.lastDataTime - s.firstDataTime : 0.0;
  double meanRate = span > 0 && s.samples > 1 ? static_cast<double>(s.samples - 1) / span : 0.0;
  std::snprintf(
      text, sizeof text,
      "port %s (%s): %s\n"
      "  bytes %llu, frames %llu, samples %llu, rate %.1f Hz (mean %.1f Hz over %.2f s)\n"
      "  checksum errors %llu, resyncs %llu (%llu bytes skipped), malformed %llu\n"
      "  counter gaps %llu (%llu frames lost), queue overflow %llu\n",
      s.port.c_str(), s.protocol.c_str(), device::stateName(s.state),
      static_cast<unsigned long long>(s.bytes), static_cast<unsigned long long>(s.frames),
      static_cast<unsigned long long>(s.samples), s.rateHz, meanRate, span,
      static_cast<unsigned long long>(s.checksumErrors), static_cast<unsigned long long>(s.resyncs),
      static_cast<unsigned long long>(s.skippedBytes), static_cast<unsigned long long>(s.malformed),
      static_cast<unsigned long long>(s.counterGaps), static_cast<unsigned long long>(s.lostFrames),
      static_cast<unsigned long long>(s.queueOverflow));
  std::string out = text;
  if (s.state == device::StreamState::Vanished)
    out += "  device vanished: " + s.disconnectReason + " (data received before is kept)\n";
  return out;
}

SampleOutput::SampleOutput(const std::optional<std::string>& path) {
  if (path) csv_ = std::make_unique<device::SampleCsvWriter>(*path);
}

namespace {

/// Writes `text` to standard output with write(2), so a failure's errno is the real reason.
void writeStdout(const std::string& text) {
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(1, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0)
      throw std::runtime_error("standard output: cannot write the CSV: " +
                               std::string(std::strerror(n < 0 ? errno : EIO)));
    done += static_cast<std::size_t>(n);
  }
}

}  // namespace

void SampleOutput::write(const std::vector<Sample>& samples) {
  std::string text;
  for (const auto& s : samples) {
    if (csv_) {
      csv_->write(s);
      continue;
    }
    if (!stdoutColumns_) {
      stdoutColumns_ = device::CsvColumns::of(s);
      text += stdoutColumns_->header() + "\n";
    }
    text += device::csvRow(s, *stdoutColumns_) + "\n";
  }
  if (!text.empty()) writeStdout(text);
}

void SampleOutput::close() {
  if (csv_) csv_->close();
}

}  // namespace magcal::cli
