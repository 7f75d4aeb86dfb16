#pragma once
// Any tty libserialport cannot open (pseudo-terminals /dev/pts/N, socat links, USB gadgets), opened
// with plain termios: raw mode, 8N1, no hardware or software flow control, CLOCAL so a missing
// carrier never blocks.
#include <memory>
#include <string>

#include "device/transport/fd_transport.h"

namespace magcal::device {

/// Puts an open tty into raw 8N1 mode with no flow control at the given baud (ignored by ptys).
/// Returns an empty string on success, otherwise what failed.
std::string makeTtyRaw(int fd, int baud);

class PosixTtyTransport : public FdTransport {
 public:
  /// Opens and configures `path`; throws TransportError naming the path and the reason.
  static std::unique_ptr<PosixTtyTransport> open(const std::string& path, int baud);

 private:
  using FdTransport::FdTransport;
};

}  // namespace magcal::device
