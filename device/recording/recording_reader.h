#pragma once
// Reads a raw recording back. A truncated last record (the recorder was killed mid-write) is
// not an error: it is skipped and reported in truncatedTail(). Anything else malformed throws
// magcal::InputError naming the file and the byte offset.
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "device/recording/recording_format.h"

namespace magcal::device {

class RecordingReader {
 public:
  explicit RecordingReader(const std::string& path);
  ~RecordingReader();
  RecordingReader(const RecordingReader&) = delete;
  RecordingReader& operator=(const RecordingReader&) = delete;

  [[nodiscard]] const std::vector<RecordedPort>& ports() const { return ports_; }
  [[nodiscard]] const std::string& startedUtc() const { return startedUtc_; }
  /// Next record, or nullopt at the end of the file.
  std::optional<Record> next();
  /// Bytes of an incomplete final record that were ignored (0 for a cleanly closed file).
  [[nodiscard]] std::size_t truncatedTail() const { return truncated_; }

 private:
  std::string path_;
  std::FILE* file_ = nullptr;
  std::vector<RecordedPort> ports_;
  std::string startedUtc_;
  long offset_ = 0;
  std::size_t truncated_ = 0;
};

}  // namespace magcal::device
