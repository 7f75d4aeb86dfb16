#pragma once
// Turns what a user typed into a transport: `tcp://HOST:PORT`, `replay:FILE[#PORT][@SPEED]`, a
// pseudo-terminal, or a serial port (libserialport first, termios when libserialport refuses it,
// e.g. socat links).
#include <memory>
#include <string>

#include "device/transport/transport.h"

namespace magcal::device {

/// Throws TransportError naming the port and why every way of opening it failed.
std::unique_ptr<Transport> openTransport(const std::string& spec, int baud = 115200);

}  // namespace magcal::device
