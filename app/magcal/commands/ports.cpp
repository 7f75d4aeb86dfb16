// magcal ports: the serial ports libserialport sees, with their USB details.
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "app/magcal/arguments.h"
#include "app/magcal/command_registry.h"
#include "device/transport/serial_port_transport.h"

namespace magcal::cli {
namespace {

int runPorts(const std::vector<std::string>& argv) {
  const Arguments args(argv, {}, {"--json"});
  args.requirePositional(0, "no positional arguments");
  const auto ports = device::listSerialPorts();
  if (args.flag("--json")) {
    nlohmann::json list = nlohmann::json::array();
    for (const auto& p : ports) {
      nlohmann::json j = {{"name", p.name},           {"description", p.description},
                          {"transport", p.transport}, {"manufacturer", p.manufacturer},
                          {"product", p.product},     {"serial", p.serialNumber}};
      if (p.usbVid) {
        char id[8];
        std::snprintf(id, sizeof id, "%04x", *p.usbVid);
        j["usb_vid"] = id;
        std::snprintf(id, sizeof id, "%04x", *p.usbPid);
        j["usb_pid"] = id;
      }
      list.push_back(j);
    }
    std::cout << list.dump(2) << "\n";
    return kOk;
  }
  if (ports.empty()) {
    std::cout << "no serial ports found (pseudo-terminals are never listed; pass their path to "
                 "--port directly)\n";
    return kOk;
  }
  for (const auto& p : ports) {
    std::printf("%-20s %-9s %s\n", p.name.c_str(), p.transport.c_str(), p.description.c_str());
    if (p.usbVid)
      std::printf("%-20s usb %04x:%04x  manufacturer '%s'  product '%s'  serial '%s'\n", "",
                  *p.usbVid, *p.usbPid, p.manufacturer.c_str(), p.product.c_str(),
                  p.serialNumber.c_str());
  }
  return kOk;
}

}  // namespace

MAGCAL_REGISTER_COMMAND(Command{"ports", "list serial ports with USB VID/PID, maker and serial",
                                "usage: magcal ports [--json]\n\n"
                                "Lists the ports libserialport finds (USB adapters show vendor and "
                                "product id, manufacturer, product and serial number).",
                                runPorts});

}  // namespace magcal::cli
