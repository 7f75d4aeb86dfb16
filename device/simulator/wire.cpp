#include "device/simulator/wire.h"

#include <fcntl.h>
#include <netinet/in.h>
#include <poll.h>
#include <pty.h>
#include <sys/socket.h>
#include <termios.h>
#include <unistd.h>

#include <netinet/tcp.h>
#include <cerrno>
#include <cstring>

#include "device/transport/posix_tty_transport.h"

namespace magcal::sim {
using device::FdTransport;
using device::Transport;
using device::TransportError;

namespace {

class PtyWire : public Wire {
 public:
  PtyWire() {
    int master = -1;
    char name[256];
    termios raw{};
    ::cfmakeraw(&raw);
    raw.c_cflag |= CLOCAL | CREAD;
    if (::openpty(&master, &slave_, name, &raw, nullptr) != 0)
      throw TransportError(std::string("openpty failed: ") + std::strerror(errno));
    std::string problem = device::makeTtyRaw(slave_, 115200);
    if (!problem.empty()) throw TransportError(std::string(name) + ": " + problem);
    ::fcntl(master, F_SETFD, FD_CLOEXEC);
    ::fcntl(slave_, F_SETFD, FD_CLOEXEC);
    path_ = name;
    master_ = std::make_unique<FdTransport>(master, path_ + " (master)");
  }
  ~PtyWire() override {
    if (slave_ >= 0) ::close(slave_);
  }
  std::string address() const override { return path_; }
  FdTransport* connection() override { return master_.get(); }
  void dropConnection() override {}
  void unplug() override {
    master_.reset();  // the slave's reader sees EIO / hang-up
    if (slave_ >= 0) ::close(slave_);
    slave_ = -1;
  }

 private:
  std::string path_;
  int slave_ = -1;
  std::unique_ptr<FdTransport> master_;
};

class TcpWire : public Wire {
 public:
  explicit TcpWire(int port) {
    listener_ = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC | SOCK_NONBLOCK, 0);
    int one = 1;
    ::setsockopt(listener_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    a.sin_port = htons(static_cast<std::uint16_t>(port));
    if (::bind(listener_, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0 ||
        ::listen(listener_, 1) != 0) {
      int e = errno;
      ::close(listener_);
      throw TransportError("tcp port " + std::to_string(port) +
                           ": cannot listen: " + std::strerror(e));
    }
    socklen_t len = sizeof a;
    ::getsockname(listener_, reinterpret_cast<sockaddr*>(&a), &len);
    port_ = ntohs(a.sin_port);
  }
  ~TcpWire() override {
    if (listener_ >= 0) ::close(listener_);
  }
  std::string address() const override { return "tcp://127.0.0.1:" + std::to_string(port_); }
  FdTransport* connection() override {
    if (!client_ && listener_ >= 0) {
      int fd = ::accept4(listener_, nullptr, nullptr, SOCK_CLOEXEC | SOCK_NONBLOCK);
      if (fd >= 0) {
        int one = 1;
        ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
        client_ = std::make_unique<FdTransport>(fd, address() + " (client)");
      }
    }
    return client_.get();
  }
  void dropConnection() override { client_.reset(); }
  void unplug() override {
    client_.reset();
    if (listener_ >= 0) ::close(listener_);
    listener_ = -1;
  }

 private:
  int listener_ = -1, port_ = 0;
  std::unique_ptr<FdTransport> client_;
};

class MemoryWire : public Wire {
 public:
  MemoryWire(std::unique_ptr<FdTransport> end, std::string name)
      : end_(std::move(end)), name_(std::move(name)) {}
  std::string address() const override { return name_; }
  FdTransport* connection() override { return end_.get(); }
  void dropConnection() override { end_.reset(); }
  void unplug() override { end_.reset(); }

 private:
  std::unique_ptr<FdTransport> end_;
  std::string name_;
};

}  // namespace

std::unique_ptr<Wire> makePtyWire() { return std::make_unique<PtyWire>(); }
std::unique_ptr<Wire> makeTcpWire(int port) { return std::make_unique<TcpWire>(port); }
std::unique_ptr<Wire> makeMemoryWire(std::unique_ptr<FdTransport> end, std::string name) {
  return std::make_unique<MemoryWire>(std::move(end), std::move(name));
}

}  // namespace magcal::sim
