#pragma once
// Crash-safe raw recording of one or more ports: each chunk is appended with a single write()
// straight to the kernel (no user-space buffer to lose), and the file is fdatasync'ed at most once
// a second so a power cut loses little. Thread-safe: one reader thread per port may record.
#include <chrono>
#include <mutex>
#include <string>
#include <vector>

#include "device/recording/recording_format.h"

namespace magcal::device {

class Recorder {
 public:
  /// Creates `path` (refuses to overwrite an existing file) and writes the header.
  /// Throws TransportError naming the path.
  Recorder(const std::string& path, const std::vector<RecordedPort>& ports);
  ~Recorder();
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;

  /// hostTime is a steady-clock time in seconds (as the reader threads stamp chunks).
  void chunk(std::uint8_t port, double hostTime, const std::uint8_t* data, std::size_t size);
  void event(std::uint8_t port, double hostTime, const std::string& text);
  [[nodiscard]] const std::string& path() const { return path_; }
  [[nodiscard]] std::uint64_t bytesWritten() const;

 private:
  void append(Record::Kind kind, std::uint8_t port, double hostTime, const std::uint8_t* data,
              std::size_t size);
  std::string path_;
  int fd_ = -1;
  double origin_ = -1.0;  ///< host time of the first record, so times start near zero
  mutable std::mutex mutex_;
  std::uint64_t bytes_ = 0;
  std::chrono::steady_clock::time_point lastSync_;
};

}  // namespace magcal::device
