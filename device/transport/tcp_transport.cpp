#include "device/transport/tcp_transport.h"

#include <fcntl.h>
#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace magcal::device {

HostPort parseTcpUrl(const std::string& url) {
  const std::string scheme = "tcp://";
  if (url.compare(0, scheme.size(), scheme) != 0)
    throw TransportError(url + ": not a tcp:// address");
  std::string rest = url.substr(scheme.size());
  HostPort hp;
  std::size_t colon;
  if (!rest.empty() && rest[0] == '[') {
    auto close = rest.find(']');
    if (close == std::string::npos || close + 1 >= rest.size() || rest[close + 1] != ':')
      throw TransportError(url + ": expected tcp://[ADDRESS]:PORT");
    hp.host = rest.substr(1, close - 1);
    colon = close + 1;
  } else {
    colon = rest.rfind(':');
    if (colon == std::string::npos || colon == 0)
      throw TransportError(url + ": expected tcp://HOST:PORT");
    hp.host = rest.substr(0, colon);
  }
  std::string port = rest.substr(colon + 1);
  char* end = nullptr;
  long p = std::strtol(port.c_str(), &end, 10);
  if (port.empty() || *end != '\0' || p <= 0 || p > 65535)
    throw TransportError(url + ": port '" + port + "' is not a number in 1..65535");
  hp.port = static_cast<int>(p);
  return hp;
}

std::unique_ptr<TcpTransport> TcpTransport::connect(const std::string& url, int timeoutMs) {
  HostPort hp = parseTcpUrl(url);
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  addrinfo* found = nullptr;
  int rc = ::getaddrinfo(hp.host.c_str(), std::to_string(hp.port).c_str(), &hints, &found);
  if (rc != 0) throw TransportError(url + ": cannot resolve host: " + ::gai_strerror(rc));
  std::string lastProblem = "no address";
  for (addrinfo* a = found; a; a = a->ai_next) {
    int fd = ::socket(a->ai_family, a->ai_socktype | SOCK_NONBLOCK | SOCK_CLOEXEC, a->ai_protocol);
    if (fd < 0) {
      lastProblem = std::strerror(errno);
      continue;
    }
    int r = ::connect(fd, a->ai_addr, a->ai_addrlen);
    if (r != 0 && errno == EINPROGRESS) {
      pollfd p{fd, POLLOUT, 0};
      r = ::poll(&p, 1, timeoutMs);
      if (r == 0) {
        ::close(fd);
        lastProblem = "connection timed out";
        continue;
      }
      int err = 0;
      socklen_t len = sizeof err;
      ::getsockopt(fd, SOL_SOCKET, SO_ERROR, &err, &len);
      r = err == 0 ? 0 : -1;
      errno = err;
    }
    if (r != 0) {
      lastProblem = std::strerror(errno);
      ::close(fd);
      continue;
    }
    int one = 1;
    ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one,
                 sizeof one);  // frames are small, latency matters
    ::setsockopt(fd, SOL_SOCKET, SO_KEEPALIVE, &one, sizeof one);
    ::freeaddrinfo(found);
    return std::unique_ptr<TcpTransport>(new TcpTransport(fd, url));
  }
  ::freeaddrinfo(found);
  throw TransportError(url + ": cannot connect: " + lastProblem);
}

TransportPair makeMemoryPipe(const std::string& name) {
  int fds[2];
  if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, fds) != 0)
    throw TransportError(name + ": socketpair failed: " + std::strerror(errno));
  return {std::make_unique<FdTransport>(fds[0], name + " (device end)"),
          std::make_unique<FdTransport>(fds[1], name)};
}

}  // namespace magcal::device
