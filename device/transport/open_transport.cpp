#include "device/transport/open_transport.h"

#include <climits>
#include <cstdlib>

#include "device/transport/posix_tty_transport.h"
#include "device/transport/serial_port_transport.h"
#include "device/transport/tcp_transport.h"

namespace magcal::device {

std::unique_ptr<Transport> openTransport(const std::string& spec, int baud) {
  if (spec.rfind("tcp://", 0) == 0) return TcpTransport::connect(spec);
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
