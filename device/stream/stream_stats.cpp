#include "device/stream/stream_stats.h"

#include <cstdio>

namespace magcal::device {

const char* stateName(StreamState state) {
  switch (state) {
    case StreamState::Starting:
      return "starting";
    case StreamState::Running:
      return "running";
    case StreamState::Vanished:
      return "vanished";
    case StreamState::Stopped:
      return "stopped";
  }
  return "?";
}

std::string summary(const StreamStats& s) {
  char text[512];
  std::snprintf(text, sizeof text,
                "%s %s: %s, %llu bytes, %llu frames, %llu samples, %.1f Hz, %llu checksum errors, "
                "%llu resyncs (%llu bytes skipped), %llu counter gaps (%llu frames lost)",
                s.port.c_str(), s.protocol.c_str(), stateName(s.state),
                static_cast<unsigned long long>(s.bytes), static_cast<unsigned long long>(s.frames),
                static_cast<unsigned long long>(s.samples), s.rateHz,
                static_cast<unsigned long long>(s.checksumErrors),
                static_cast<unsigned long long>(s.resyncs),
                static_cast<unsigned long long>(s.skippedBytes),
                static_cast<unsigned long long>(s.counterGaps),
                static_cast<unsigned long long>(s.lostFrames));
  std::string out = text;
  if (s.preConnectFrames > 0)
    out += ", " + std::to_string(s.preConnectFrames) +
           " counter values skipped before connecting (not lost)";
  if (s.state == StreamState::Vanished) out += "; device vanished: " + s.disconnectReason;
  return out;
}

}  // namespace magcal::device
