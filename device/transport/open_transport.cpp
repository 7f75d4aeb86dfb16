#include "device/transport/open_transport.h"

#include <climits>
#include <cstdlib>

#include "core/common/input_error.h"
#include "device/transport/posix_tty_transport.h"
#include "device/transport/replay_transport.h"
#include "device/transport/serial_port_transport.h"
#include "device/transport/tcp_transport.h"

namespace magcal::device {

std::unique_ptr<Transport> openTransport(const std::string& spec, int baud) {
  if (spec.rfind("tcp://", 0) == 0) return TcpTransport::connect(spec);
  if (spec.rfind("replay:", 0) == 0) {
    // replay:PATH[#PORT][@SPEED], e.g. replay:session.rec#1@0 (port 1, as fast as possible).
    std::string rest = spec.substr(7);
    double speed = 1.0;
    std::size_t port = 0;
    if (auto at = rest.rfind('@'); at != std::string::npos) {
      char* end = nullptr;
      speed = std::strtod(rest.c_str() + at + 1, &end);
      if (*end != '\0' || speed < 0) throw TransportError(spec + ": speed must be a number >= 0");
      rest.resize(at);
    }
    if (auto hash = rest.rfind('#'); hash != std::string::npos) {
      char* end = nullptr;
      long p = std::strtol(rest.c_str() + hash + 1, &end, 10);
      if (*end != '\0' || p < 0) throw TransportError(spec + ": port index must be a number >= 0");
      port = static_cast<std::size_t>(p);
      rest.resize(hash);
    }
    try {
      return std::make_unique<ReplayTransport>(rest, port, speed);
    } catch (const InputError& e) {
      throw TransportError(e.what());
    }
  }
  char resolved[PATH_MAX];
  std::string path = ::realpath(spec.c_str(), resolved) ? std::string(resolved) : spec;
  // ptys are not in sysfs, so libserialport cannot even create a port object for them.
  if (path.rfind("/dev/pts/", 0) == 0) return PosixTtyTransport::open(spec, baud);
  try {
    return SerialPortTransport::open(path, baud);
  } catch (const TransportError& serialProblem) {
    try {
      return PosixTtyTransport::open(spec, baud);
    } catch (const TransportError& ttyProblem) {
      throw TransportError(std::string(serialProblem.what()) +
                           "; as a plain tty: " + ttyProblem.what());
    }
  }
}

}  // namespace magcal::device
