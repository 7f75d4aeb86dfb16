#include "device/transport/posix_tty_transport.h"

#include <fcntl.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace magcal::device {
namespace {

speed_t speedFor(int baud) {
  switch (baud) {
    case 1200:
      return B1200;
    case 2400:
      return B2400;
    case 4800:
      return B4800;
    case 9600:
      return B9600;
    case 19200:
      return B19200;
    case 38400:
      return B38400;
    case 57600:
      return B57600;
    case 115200:
      return B115200;
    case 230400:
      return B230400;
    case 460800:
      return B460800;
    case 921600:
      return B921600;
    case 1000000:
      return B1000000;
    case 2000000:
      return B2000000;
    case 3000000:
      return B3000000;
    case 4000000:
      return B4000000;
    default:
      return 0;
  }
}

}  // namespace

std::string makeTtyRaw(int fd, int baud) {
  termios tio{};
  if (::tcgetattr(fd, &tio) != 0) return std::string("not a terminal: ") + std::strerror(errno);
  ::cfmakeraw(&tio);
  tio.c_cflag &= ~(CSIZE | PARENB | CSTOPB | CRTSCTS | HUPCL);
  tio.c_cflag |= CS8 | CLOCAL | CREAD;
  tio.c_iflag &= ~(IXON | IXOFF | IXANY);
  tio.c_cc[VMIN] = 0;
  tio.c_cc[VTIME] = 0;
  if (speed_t speed = speedFor(baud)) {
    ::cfsetispeed(&tio, speed);
    ::cfsetospeed(&tio, speed);
  } else if (baud != 0) {
    return "unsupported baud rate " + std::to_string(baud);
  }
  if (::tcsetattr(fd, TCSANOW, &tio) != 0)
    return std::string("cannot set raw mode: ") + std::strerror(errno);
  return {};
}

std::unique_ptr<PosixTtyTransport> PosixTtyTransport::open(const std::string& path, int baud) {
  int fd = ::open(path.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) throw TransportError(path + ": cannot open: " + std::strerror(errno));
  std::string problem = makeTtyRaw(fd, baud);
  if (!problem.empty()) {
    ::close(fd);
    throw TransportError(path + ": " + problem);
  }
  ::tcflush(fd, TCIFLUSH);  // stale bytes from before we opened would look like garbage
  return std::unique_ptr<PosixTtyTransport>(new PosixTtyTransport(fd, path));
}

}  // namespace magcal::device
