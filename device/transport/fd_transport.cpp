#include "device/transport/fd_transport.h"

#include <fcntl.h>
#include <poll.h>
#include <sys/eventfd.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>

namespace magcal::device {

FdTransport::FdTransport(int fd, std::string name)
    : fd_(fd), wake_(::eventfd(0, EFD_CLOEXEC | EFD_NONBLOCK)), name_(std::move(name)) {
  if (wake_ < 0) throw TransportError(name_ + ": eventfd failed: " + std::strerror(errno));
  int flags = ::fcntl(fd_, F_GETFL);
  if (flags >= 0) ::fcntl(fd_, F_SETFL, flags | O_NONBLOCK);
}

FdTransport::~FdTransport() {
  releaseNow();
  ::close(wake_);
}

void FdTransport::releaseFd(int fd) { ::close(fd); }

void FdTransport::releaseNow() {
  if (released_) return;
  released_ = true;
  releaseFd(fd_);
}

void FdTransport::close() {
  if (closed_.exchange(true)) return;
  std::uint64_t one = 1;
  [[maybe_unused]] auto n = ::write(wake_, &one, sizeof one);
}

void FdTransport::failRead(int error) const {
  switch (error) {
    case EIO:
      throw DisconnectedError(name_ + ": I/O error, the device was unplugged or hung up");
    case ECONNRESET:
      throw DisconnectedError(name_ + ": connection reset by peer");
    case EPIPE:
    case ENXIO:
    case ENODEV:
      throw DisconnectedError(name_ + ": device is gone (" + std::strerror(error) + ")");
    default:
      throw TransportError(name_ + ": read failed: " + std::strerror(error));
  }
}

std::size_t FdTransport::read(std::uint8_t* buffer, std::size_t capacity, int timeoutMs) {
  if (closed_) throw DisconnectedError(name_ + ": port was closed");
  pollfd fds[2] = {{fd_, POLLIN, 0}, {wake_, POLLIN, 0}};
  int ready = ::poll(fds, 2, timeoutMs);
  if (ready < 0) {
    if (errno == EINTR) return 0;
    throw TransportError(name_ + ": poll failed: " + std::strerror(errno));
  }
  if (closed_) throw DisconnectedError(name_ + ": port was closed");
  if (ready == 0) return 0;
  if (fds[0].revents & POLLNVAL) throw DisconnectedError(name_ + ": descriptor is no longer valid");
  // Read even on POLLHUP: bytes still buffered before the hang-up belong to the caller.
  ssize_t n = ::read(fd_, buffer, capacity);
  if (n > 0) return static_cast<std::size_t>(n);
  if (n == 0) {
    if (capacity == 0) return 0;
    throw DisconnectedError(name_ + ": end of stream, the other side closed the connection");
  }
  if (errno == EAGAIN || errno == EINTR) {
    if (fds[0].revents & (POLLHUP | POLLERR))
      throw DisconnectedError(name_ + ": hang-up, the device was unplugged or closed");
    return 0;
  }
  failRead(errno);
}

void FdTransport::write(const std::uint8_t* data, std::size_t size, int timeoutMs) {
  using Clock = std::chrono::steady_clock;
  const auto deadline = Clock::now() + std::chrono::milliseconds(timeoutMs);
  std::size_t done = 0;
  while (done < size) {
    if (closed_) throw DisconnectedError(name_ + ": port was closed");
    ssize_t n = ::send(fd_, data + done, size - done, MSG_NOSIGNAL);
    if (n < 0 && errno == ENOTSOCK) n = ::write(fd_, data + done, size - done);
    if (n > 0) {
      done += static_cast<std::size_t>(n);
      continue;
    }
    if (n < 0 && errno != EAGAIN && errno != EINTR) {
      int e = errno;
      if (e == EIO || e == EPIPE || e == ECONNRESET || e == ENXIO || e == ENODEV)
        throw DisconnectedError(name_ + ": write failed, device is gone (" + std::strerror(e) +
                                ")");
      throw TransportError(name_ + ": write failed: " + std::strerror(e));
    }
    auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now());
    if (left.count() <= 0)
      throw TransportError(name_ + ": write timed out after " + std::to_string(timeoutMs) +
                           " ms with " + std::to_string(size - done) + " bytes pending");
    pollfd fds[2] = {{fd_, POLLOUT, 0}, {wake_, POLLIN, 0}};
    ::poll(fds, 2, static_cast<int>(left.count()));
  }
}

}  // namespace magcal::device

namespace magcal::device {

std::size_t FdTransport::writeSome(const std::uint8_t* data, std::size_t size) {
  if (closed_) throw DisconnectedError(name_ + ": port was closed");
  ssize_t n = ::send(fd_, data, size, MSG_NOSIGNAL | MSG_DONTWAIT);
  if (n < 0 && errno == ENOTSOCK) n = ::write(fd_, data, size);
  if (n >= 0) return static_cast<std::size_t>(n);
  int e = errno;
  if (e == EAGAIN || e == EINTR) return 0;
  if (e == EIO || e == EPIPE || e == ECONNRESET || e == ENXIO || e == ENODEV)
    throw DisconnectedError(name_ + ": write failed, device is gone (" + std::strerror(e) + ")");
  throw TransportError(name_ + ": write failed: " + std::strerror(e));
}

}  // namespace magcal::device
