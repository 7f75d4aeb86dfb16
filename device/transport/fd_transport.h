#pragma once
// Shared poll()-based reading and writing for transports that end in a file descriptor (ttys,
// sockets, socket pairs, libserialport's handle). close() wakes a blocked reader through an
// eventfd instead of closing the descriptor under it, so no other thread can ever see a reused fd.
#include <atomic>
#include <string>

#include "device/transport/transport.h"

namespace magcal::device {

class FdTransport : public Transport {
 public:
  /// Takes ownership of fd (non-blocking is set here). `name` appears in every error message.
  FdTransport(int fd, std::string name);
  ~FdTransport() override;
  FdTransport(const FdTransport&) = delete;
  FdTransport& operator=(const FdTransport&) = delete;

  [[nodiscard]] std::string name() const override { return name_; }
  std::size_t read(std::uint8_t* buffer, std::size_t capacity, int timeoutMs) override;
  void write(const std::uint8_t* data, std::size_t size, int timeoutMs) override;
  using Transport::write;
  void close() override;
  /// Writes what fits now without waiting; returns the count (0 when the peer's buffer is full).
  /// Throws DisconnectedError / TransportError like write().
  std::size_t writeSome(const std::uint8_t* data, std::size_t size);

  [[nodiscard]] int fd() const { return fd_; }

 protected:
  /// Releases the descriptor; libserialport overrides it to call sp_close.
  virtual void releaseFd(int fd);
  /// Called from the destructor of derived classes that override releaseFd.
  void releaseNow();

 private:
  [[noreturn]] void failRead(int error) const;
  int fd_;
  int wake_;
  std::string name_;
  std::atomic<bool> closed_{false};
  bool released_ = false;
};

}  // namespace magcal::device
