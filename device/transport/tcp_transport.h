#pragma once
// TCP client for ser2net-style bridges and Wi-Fi serial adapters: `tcp://HOST:PORT`.
// A reset or a closed connection is reported as DisconnectedError like an unplugged port.
#include <memory>
#include <string>

#include "device/transport/fd_transport.h"

namespace magcal::device {

struct HostPort {
  std::string host;
  int port = 0;
};

/// Parses "tcp://HOST:PORT" (also "[v6addr]:PORT"); throws TransportError naming what is wrong.
HostPort parseTcpUrl(const std::string& url);

class TcpTransport : public FdTransport {
 public:
  /// Connects within timeoutMs; throws TransportError with the resolver's or the socket's reason.
  static std::unique_ptr<TcpTransport> connect(const std::string& url, int timeoutMs = 3000);

 private:
  using FdTransport::FdTransport;
};

/// Two connected in-memory ends (a socket pair): the in-process simulator writes into one,
/// a stream reads the other. Closing one end is seen by the other as a disconnect.
struct TransportPair {
  std::unique_ptr<FdTransport> device, host;
};
TransportPair makeMemoryPipe(const std::string& name);

}  // namespace magcal::device
