#include "device/recording/recorder.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <ctime>
#include <nlohmann/json.hpp>

#include "device/transport/transport.h"

namespace magcal::device {
namespace {

void putLe(std::uint8_t* out, std::uint64_t value, int bytes) {
  for (int i = 0; i < bytes; ++i) out[i] = static_cast<std::uint8_t>(value >> (8 * i));
}

std::string utcNow() {
  std::time_t now = std::time(nullptr);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  return text;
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
  if (::write(fd_, text.data(), text.size()) != static_cast<ssize_t>(text.size())) {
    int e = errno;
    ::close(fd_);
    ::unlink(path.c_str());
    throw TransportError(path + ": cannot write recording header: " + std::strerror(e));
  }
  bytes_ = text.size();
  ::fdatasync(fd_);
  lastSync_ = std::chrono::steady_clock::now();
}

Recorder::~Recorder() {
  ::fdatasync(fd_);
  ::close(fd_);
}

void Recorder::chunk(std::uint8_t port, double hostTime, const std::uint8_t* data,
                     std::size_t size) {
  append(Record::Kind::Chunk, port, hostTime, data, size);
}

void Recorder::event(std::uint8_t port, double hostTime, const std::string& text) {
  append(Record::Kind::Event, port, hostTime, reinterpret_cast<const std::uint8_t*>(text.data()),
         text.size());
}

std::uint64_t Recorder::bytesWritten() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return bytes_;
}

void Recorder::append(Record::Kind kind, std::uint8_t port, double hostTime,
                      const std::uint8_t* data, std::size_t size) {
  if (size > kMaxRecordLength) size = kMaxRecordLength;
  std::vector<std::uint8_t> record(kRecordHeaderSize + size);
  std::lock_guard<std::mutex> lock(mutex_);
  if (origin_ < 0) origin_ = hostTime;
  double t = hostTime - origin_;
  std::uint64_t bits;
  std::memcpy(&bits, &t, sizeof bits);
  record[0] = static_cast<std::uint8_t>(kind);
  record[1] = port;
  putLe(&record[4], size, 4);
  putLe(&record[8], bits, 8);
  if (size) std::memcpy(&record[kRecordHeaderSize], data, size);
  std::size_t done = 0;
  while (done < record.size()) {  // O_APPEND + one write keeps records whole in practice
    ssize_t n = ::write(fd_, record.data() + done, record.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw TransportError(path_ + ": recording write failed: " + std::strerror(errno));
    }
    done += static_cast<std::size_t>(n);
  }
  bytes_ += record.size();
  auto now = std::chrono::steady_clock::now();
  if (now - lastSync_ > std::chrono::seconds(1)) {
    ::fdatasync(fd_);
    lastSync_ = now;
  }
}

}  // namespace magcal::device
