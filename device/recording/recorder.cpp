#include "device/recording/recorder.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <ctime>
#include <nlohmann/json.hpp>

#include "device/transport/transport.h"

namespace magcal::device {
namespace {

// A disk slower than the devices for this long is a failure, not a reason to grow without bound:
// 64 MiB is ~15 min of the 2 x 1 kHz rig (~70 kB/s), far beyond any stall seen on a busy machine.
constexpr std::size_t kMaxQueuedBytes = 64u << 20;

void putLe(std::uint8_t* out, std::uint64_t value, int bytes) {
  for (int i = 0; i < bytes; ++i) out[i] = static_cast<std::uint8_t>(value >> (8 * i));
}

std::string utcNow() {
  std::time_t now = std::time(nullptr);
  char text[32];
  std::tm utc{};
  ::gmtime_r(&now, &utc);
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return text;
}

/// Writes all of `data`; returns 0 or the errno of the failing write (EFBIG/ENOSPC/EIO...).
int writeAll(int fd, const std::uint8_t* data, std::size_t size, std::size_t& written) {
  written = 0;
  while (written < size) {
    ssize_t n = ::write(fd, data + written, size - written);
    if (n < 0) {
      if (errno == EINTR) continue;
      return errno;
    }
    if (n == 0) return EIO;
    written += static_cast<std::size_t>(n);
  }
  return 0;
}

}  // namespace

Recorder::Recorder(const std::string& path, const std::vector<RecordedPort>& ports) : path_(path) {
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_APPEND | O_CLOEXEC, 0644);
  if (fd_ < 0) throw TransportError(path + ": cannot create recording: " + std::strerror(errno));
  nlohmann::json header;
  header["started_utc"] = utcNow();
  header["ports"] = nlohmann::json::array();
  for (const auto& p : ports)
    header["ports"].push_back({{"name", p.name}, {"protocol", p.protocol}});
  std::string text = std::string(kRecordingMagic) + header.dump() + "\n";
  std::size_t written = 0;
  int e = writeAll(fd_, reinterpret_cast<const std::uint8_t*>(text.data()), text.size(), written);
  if (e == 0 && ::fdatasync(fd_) != 0 && errno != EINVAL) e = errno;
  if (e != 0) {
    ::close(fd_);
    ::unlink(path.c_str());
    throw TransportError(path + ": cannot write recording header: " + std::strerror(e));
  }
  bytes_ = text.size();
  writer_ = std::thread([this] { writerLoop(); });
}

Recorder::~Recorder() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  writer_.join();
  ::fdatasync(fd_);
  ::close(fd_);
}

void Recorder::chunk(std::uint8_t port, double hostTime, const std::uint8_t* data,
                     std::size_t size) {
  enqueue(Record::Kind::Chunk, port, hostTime, data, size);
}

void Recorder::event(std::uint8_t port, double hostTime, const std::string& text) {
  enqueue(Record::Kind::Event, port, hostTime, reinterpret_cast<const std::uint8_t*>(text.data()),
          text.size());
}

void Recorder::enqueue(Record::Kind kind, std::uint8_t port, double hostTime,
                       const std::uint8_t* data, std::size_t size) {
  if (size > kMaxRecordLength) size = kMaxRecordLength;
  std::uint8_t head[kRecordHeaderSize] = {};
  std::unique_lock<std::mutex> lock(mutex_);
  if (failure_ || stop_) return;
  if (queue_.size() + sizeof head + size > kMaxQueuedBytes) {
    lock.unlock();
    fail("the disk is not keeping up (" + std::to_string(kMaxQueuedBytes >> 20) +
         " MiB waiting to be written)");
    return;
  }
  if (origin_ < 0) origin_ = hostTime;
  // Each port's reader stamps its chunks when it reads them, and two ports' records can reach
  // this queue out of that order: a chunk read just before the first recorded one (another port)
  // would get a negative time, which the reader refuses. It is recorded at the origin instead.
  const double t = std::max(0.0, hostTime - origin_);
  std::uint64_t bits;
  std::memcpy(&bits, &t, sizeof bits);
  head[0] = static_cast<std::uint8_t>(kind);
  head[1] = port;
  putLe(&head[4], size, 4);
  putLe(&head[8], bits, 8);
  queue_.insert(queue_.end(), head, head + sizeof head);
  if (size) queue_.insert(queue_.end(), data, data + size);
  lock.unlock();
  wake_.notify_one();
}

void Recorder::flush() {
  std::unique_lock<std::mutex> lock(mutex_);
  drained_.wait(lock, [&] { return failureReported_ || (queue_.empty() && !writing_); });
}

std::uint64_t Recorder::bytesWritten() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return bytes_;
}

std::optional<std::string> Recorder::failure() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return failure_;
}

void Recorder::setFailureHandler(FailureHandler handler) {
  std::unique_lock<std::mutex> lock(mutex_);
  onFailure_ = std::move(handler);
  if (failure_ && onFailure_) {
    auto message = *failure_;
    auto call = onFailure_;
    lock.unlock();
    call(message);
  }
}

void Recorder::fail(const std::string& reason) {
  std::unique_lock<std::mutex> lock(mutex_);
  if (failure_) return;
  failure_ = path_ + ": recording write failed: " + reason +
             "; recording stopped, the file keeps " + std::to_string(bytes_) +
             " bytes up to the last complete record and replays to there";
  queue_.clear();
  auto call = onFailure_;
  auto message = *failure_;
  lock.unlock();
  if (call) call(message);
  lock.lock();
  failureReported_ = true;  // flush() returns only after the handler has run
  lock.unlock();
  drained_.notify_all();
}

void Recorder::writerLoop() {
  std::vector<std::uint8_t> batch;
  auto lastSync = std::chrono::steady_clock::now();
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    wake_.wait_for(lock, std::chrono::seconds(1), [&] { return stop_ || !queue_.empty(); });
    if (failure_) {
      if (stop_) return;
      continue;
    }
    if (queue_.empty()) {
      if (stop_) return;
      continue;
    }
    batch.swap(queue_);
    queue_.clear();
    writing_ = true;
    lock.unlock();
    std::size_t written = 0;
    const int e = writeAll(fd_, batch.data(), batch.size(), written);
    const auto now = std::chrono::steady_clock::now();
    int syncError = 0;
    if (e == 0 && now - lastSync > std::chrono::seconds(1)) {
      if (::fdatasync(fd_) != 0 && errno != EINVAL) syncError = errno;
      lastSync = now;
    }
    lock.lock();
    writing_ = false;
    if (e == 0) bytes_ += batch.size();
    if (e != 0 || syncError != 0) {
      const std::uint64_t complete = bytes_;
      lock.unlock();
      // Cut a torn tail back to the last complete record, so the file stays clean; if that
      // fails too, RecordingReader still skips a truncated last record.
      if (e != 0 && written > 0 && ::ftruncate(fd_, static_cast<off_t>(complete)) != 0) {
      }
      fail(std::strerror(e != 0 ? e : syncError));
      lock.lock();
    }
    batch.clear();
    drained_.notify_all();
  }
}

}  // namespace magcal::device
