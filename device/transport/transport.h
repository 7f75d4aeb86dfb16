#pragma once
// One byte-stream interface for every way bytes reach the workstation: real serial ports
// (libserialport), pseudo-terminals and other ttys (termios), TCP bridges, in-memory pipes and
// replayed recordings. Reader threads and codecs only ever see this interface.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace magcal::device {

/// Opening or configuring a port failed; the message names the port and the reason.
class TransportError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The device went away (unplugged, EIO/hang-up, TCP reset or end of a replay). Data already read
/// stays valid; the transport cannot be used any more.
class DisconnectedError : public TransportError {
 public:
  using TransportError::TransportError;
};

class Transport {
 public:
  virtual ~Transport() = default;

  /// Human-readable name, e.g. "/dev/pts/5" or "tcp://localhost:4000".
  [[nodiscard]] virtual std::string name() const = 0;

  /// Waits at most timeoutMs for data and returns how many bytes were stored (0 on timeout).
  /// Throws DisconnectedError when the device vanished, TransportError on other failures.
  virtual std::size_t read(std::uint8_t* buffer, std::size_t capacity, int timeoutMs) = 0;

  /// Writes all bytes or throws (DisconnectedError / TransportError, also on timeout).
  virtual void write(const std::uint8_t* data, std::size_t size, int timeoutMs) = 0;

  /// Releases the port. Safe to call twice; a concurrent read() returns or throws soon after.
  virtual void close() = 0;

  /// True for a device that sends whether or not we read (its reader gets a raised priority);
  /// false for sources that wait for the reader, like a replayed recording.
  [[nodiscard]] virtual bool live() const { return true; }

  void write(const std::string& text, int timeoutMs) {
    write(reinterpret_cast<const std::uint8_t*>(text.data()), text.size(), timeoutMs);
  }
};

}  // namespace magcal::device
