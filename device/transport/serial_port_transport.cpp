#include "device/transport/serial_port_transport.h"

#include <libserialport.h>

namespace magcal::device {
namespace {

std::string lastError() {
  char* message = sp_last_error_message();
  std::string text = message ? message : "unknown error";
  sp_free_error_message(message);
  return text;
}

std::string describe(sp_return code) {
  switch (code) {
    case SP_ERR_ARG:
      return "not a serial port libserialport knows (invalid argument)";
    case SP_ERR_FAIL:
      return lastError();
    case SP_ERR_MEM:
      return "out of memory";
    case SP_ERR_SUPP:
      return "operation not supported";
    default:
      return "error " + std::to_string(static_cast<int>(code));
  }
}

std::string text(const char* s) { return s ? s : ""; }

}  // namespace

std::vector<PortInfo> listSerialPorts() {
  std::vector<PortInfo> ports;
  sp_port** list = nullptr;
  if (sp_list_ports(&list) != SP_OK) return ports;
  for (int i = 0; list[i]; ++i) {
    sp_port* p = list[i];
    PortInfo info;
    info.name = text(sp_get_port_name(p));
    info.description = text(sp_get_port_description(p));
    switch (sp_get_port_transport(p)) {
      case SP_TRANSPORT_USB: {
        info.transport = "usb";
        int vid = 0, pid = 0;
        if (sp_get_port_usb_vid_pid(p, &vid, &pid) == SP_OK) {
          info.usbVid = vid;
          info.usbPid = pid;
        }
        info.manufacturer = text(sp_get_port_usb_manufacturer(p));
        info.product = text(sp_get_port_usb_product(p));
        info.serialNumber = text(sp_get_port_usb_serial(p));
        break;
      }
      case SP_TRANSPORT_BLUETOOTH:
        info.transport = "bluetooth";
        break;
      default:
        info.transport = "native";
    }
    ports.push_back(std::move(info));
  }
  sp_free_port_list(list);
  return ports;
}

SerialPortTransport::SerialPortTransport(int fd, std::string name, sp_port* port)
    : FdTransport(fd, std::move(name)), port_(port) {}

SerialPortTransport::~SerialPortTransport() { releaseNow(); }

void SerialPortTransport::releaseFd(int) {
  sp_close(port_);
  sp_free_port(port_);
}

std::unique_ptr<SerialPortTransport> SerialPortTransport::open(const std::string& path, int baud) {
  sp_port* port = nullptr;
  sp_return rc = sp_get_port_by_name(path.c_str(), &port);
  if (rc != SP_OK) throw TransportError(path + ": " + describe(rc));
  rc = sp_open(port, SP_MODE_READ_WRITE);
  if (rc != SP_OK) {
    std::string why = describe(rc);
    sp_free_port(port);
    throw TransportError(path + ": cannot open: " + why);
  }
  auto fail = [&](const char* what, sp_return code) {
    std::string why = describe(code);
    sp_close(port);
    sp_free_port(port);
    throw TransportError(path + ": cannot set " + what + ": " + why);
  };
  if ((rc = sp_set_baudrate(port, baud)) != SP_OK) fail("baud rate", rc);
  if ((rc = sp_set_bits(port, 8)) != SP_OK) fail("8 data bits", rc);
  if ((rc = sp_set_parity(port, SP_PARITY_NONE)) != SP_OK) fail("no parity", rc);
  if ((rc = sp_set_stopbits(port, 1)) != SP_OK) fail("1 stop bit", rc);
  if ((rc = sp_set_flowcontrol(port, SP_FLOWCONTROL_NONE)) != SP_OK) fail("no flow control", rc);
  int fd = -1;
  if ((rc = sp_get_port_handle(port, &fd)) != SP_OK) fail("handle", rc);
  sp_flush(port, SP_BUF_INPUT);
  return std::unique_ptr<SerialPortTransport>(new SerialPortTransport(fd, path, port));
}

}  // namespace magcal::device
