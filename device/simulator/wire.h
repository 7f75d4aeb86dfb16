#pragma once
// The device end of a simulated link: a pseudo-terminal master (the host opens the slave path), a
// TCP server accepting one host at a time, or an in-memory pipe end for the in-process demo.
#include <memory>
#include <string>

#include "device/transport/fd_transport.h"

namespace magcal::sim {

class Wire {
 public:
  virtual ~Wire() = default;
  /// What the host opens: "/dev/pts/7", "tcp://127.0.0.1:4000" or a pipe's name.
  [[nodiscard]] virtual std::string address() const = 0;
  /// The current connection, or nullptr while no host is attached (e.g. TCP before accept).
  virtual device::FdTransport* connection() = 0;
  /// The current host went away (TCP): forget it and wait for the next one.
  virtual void dropConnection() = 0;
  /// Simulated unplug / power loss: the link goes away for good.
  virtual void unplug() = 0;
};

/// openpty() with raw termios on the slave; the slave fd stays open here so the master never
/// sees EIO between two host sessions. Throws TransportError.
std::unique_ptr<Wire> makePtyWire();
/// Listens on 127.0.0.1:port (0 = any free port); throws TransportError.
std::unique_ptr<Wire> makeTcpWire(int port);
/// Wraps one end of device::makeMemoryPipe().
std::unique_ptr<Wire> makeMemoryWire(std::unique_ptr<device::FdTransport> deviceEnd,
                                     std::string name);

}  // namespace magcal::sim
