#pragma once
// Crash-safe raw recording of one or more ports. chunk()/event() only copy the record into a
// queue, so a reader thread never waits on the disk; a writer thread appends queued records with
// write() straight to the kernel (no stdio buffer) and fdatasyncs at most once a second.
// A write that fails (full disk, EIO, file size limit) never throws into a reader thread: the
// file is cut back to its last complete record (so it replays up to there), recording stops,
// and failure() / the failure handler say which file and why.
#include <chrono>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "device/recording/recording_format.h"

namespace magcal::device {

class Recorder {
 public:
  /// Called once with a message naming the file and the reason, on the thread that met the
  /// failure (the writer thread; a reader thread when the queue limit is hit).
  using FailureHandler = std::function<void(const std::string& message)>;

  /// Creates `path` (refuses to overwrite an existing file) and writes the header.
  /// Throws TransportError naming the path and the reason.
  Recorder(const std::string& path, const std::vector<RecordedPort>& ports);
  ~Recorder();  ///< writes what is queued, syncs, closes
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;

  /// hostTime is a steady-clock time in seconds (as the reader threads stamp chunks).
  /// Never blocks on the disk and never throws; ignored once the recording has failed.
  void chunk(std::uint8_t port, double hostTime, const std::uint8_t* data, std::size_t size);
  void event(std::uint8_t port, double hostTime, const std::string& text);
  /// Waits until everything queued so far is written, or the recording failed and its handler
  /// has run.
  void flush();

  [[nodiscard]] const std::string& path() const { return path_; }
  /// Bytes of complete records in the file.
  [[nodiscard]] std::uint64_t bytesWritten() const;
  /// Set once a write failed: e.g. "x.rec: recording write failed: No space left on device ...".
  [[nodiscard]] std::optional<std::string> failure() const;
  /// Installs the handler; called at once if the recording has already failed.
  void setFailureHandler(FailureHandler handler);

 private:
  void enqueue(Record::Kind kind, std::uint8_t port, double hostTime, const std::uint8_t* data,
               std::size_t size);
  void writerLoop();
  void fail(const std::string& reason);
  std::string path_;
  int fd_ = -1;
  double origin_ = -1.0;  ///< host time of the first record, so times start near zero

  mutable std::mutex mutex_;  // guards everything below
  std::condition_variable wake_, drained_;
  std::vector<std::uint8_t> queue_;  ///< encoded records not yet written
  bool writing_ = false, stop_ = false, failureReported_ = false;
  std::uint64_t bytes_ = 0;
  std::optional<std::string> failure_;
  FailureHandler onFailure_;
  std::thread writer_;
};

}  // namespace magcal::device
