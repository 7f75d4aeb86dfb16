#pragma once
// What a raw recording holds, decoded offline exactly as a replay would deliver it: per port the
// protocol, the samples up to the port's first recorded disconnect, and the duration. The live
// dashboard shows it after recording, and the replay test compares against it.
#include <string>
#include <vector>

namespace magcal::ui {

struct RecordedPortSummary {
  std::string name, protocol;
  std::size_t samples = 0;
  double firstTime = 0, lastTime = 0;  ///< s since the recording started
  bool endedByDisconnect = false;
};

struct RecordingSummary {
  std::string path;
  std::vector<RecordedPortSummary> ports;
  std::size_t truncatedTail = 0;  ///< bytes of a torn last record (recorder killed)
};

/// Throws magcal::InputError naming the file (and byte offset) when it is not a valid recording.
[[nodiscard]] RecordingSummary summarizeRecording(const std::string& path);

}  // namespace magcal::ui
