#pragma once
// Real serial ports (USB CDC/FTDI/CP210x, UARTs) through libserialport: 8N1, the requested baud
// and flow control explicitly off after sp_open (sp_open keeps whatever IXON state the tty had,
// which would swallow 0x11/0x13 bytes of binary frames). Reading polls libserialport's own fd.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "device/transport/fd_transport.h"

struct sp_port;

namespace magcal::device {

struct PortInfo {
  std::string name;         ///< e.g. /dev/ttyUSB0
  std::string description;  ///< libserialport's one-line description
  std::string transport;    ///< "native", "usb", "bluetooth"
  std::optional<int> usbVid, usbPid;
  std::string manufacturer, product, serialNumber;
};

/// Every serial port libserialport sees (ptys are never listed: they are not in sysfs).
std::vector<PortInfo> listSerialPorts();

class SerialPortTransport : public FdTransport {
 public:
  /// Throws TransportError with libserialport's reason when the port cannot be opened/configured.
  static std::unique_ptr<SerialPortTransport> open(const std::string& path, int baud);
  ~SerialPortTransport() override;

 protected:
  void releaseFd(int fd) override;

 private:
  SerialPortTransport(int fd, std::string name, sp_port* port);
  sp_port* port_;
};

}  // namespace magcal::device
