// The termios transport on real pseudo-terminals: bytes pass unchanged in raw mode (CR, XON/XOFF,
// binary), and a vanished device or a close() is reported as a disconnect within a second.
#include <gtest/gtest.h>
#include <pty.h>
#include <unistd.h>

#include <chrono>
#include <thread>
#include <vector>

#include "device/transport/open_transport.h"
#include "device/transport/posix_tty_transport.h"
#include "device/transport/serial_port_transport.h"

using namespace magcal::device;

namespace {

struct Pty {
  int master = -1, slave = -1;
  std::string path;
  Pty() {
    char name[128];
    EXPECT_EQ(::openpty(&master, &slave, name, nullptr, nullptr), 0);
    path = name;
  }
  ~Pty() {
    if (master >= 0) ::close(master);
    if (slave >= 0) ::close(slave);
  }
};

std::vector<std::uint8_t> readAll(Transport& t, std::size_t want, int timeoutMs = 2000) {
  std::vector<std::uint8_t> got;
  auto end = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeoutMs);
  std::uint8_t buf[256];
  while (got.size() < want && std::chrono::steady_clock::now() < end) {
    std::size_t n = t.read(buf, sizeof buf, 50);
    got.insert(got.end(), buf, buf + n);
  }
  return got;
}

}  // namespace

TEST(DeviceTransportPty, PassesBinaryAndLineEndingsUnchanged) {
  Pty pty;  // the slave starts in cooked mode: open() must make it raw
  auto port = PosixTtyTransport::open(pty.path, 115200);
  const std::vector<std::uint8_t> sent = {'R',  'a',  'w',  ':',  '1',  '\r', '\n',
                                          0xFA, 0xFF, 0x36, 0x00, 0x11, 0x13, 0x03,
                                          0x04, 0x1A, 0x7F, 0xCB, '\r'};
  ASSERT_EQ(::write(pty.master, sent.data(), sent.size()), static_cast<ssize_t>(sent.size()));
  EXPECT_EQ(readAll(*port, sent.size()), sent);

  // And the other way: nothing is echoed or translated towards the device.
  port->write(sent.data(), sent.size(), 1000);
  std::vector<std::uint8_t> back(sent.size());
  std::size_t got = 0;
  while (got < back.size()) {
    ssize_t n = ::read(pty.master, back.data() + got, back.size() - got);
    ASSERT_GT(n, 0);
    got += static_cast<std::size_t>(n);
  }
  EXPECT_EQ(back, sent);
}

TEST(DeviceTransportPty, TimeoutReturnsZeroBytes) {
  Pty pty;
  auto port = PosixTtyTransport::open(pty.path, 115200);
  std::uint8_t buf[16];
  auto t0 = std::chrono::steady_clock::now();
  EXPECT_EQ(port->read(buf, sizeof buf, 100), 0u);
  EXPECT_GE(std::chrono::steady_clock::now() - t0, std::chrono::milliseconds(90));
}

TEST(DeviceTransportPty, VanishedDeviceIsReportedWithinASecond) {
  Pty pty;
  auto port = PosixTtyTransport::open(pty.path, 115200);
  const char hello[] = "last bytes";
  ASSERT_GT(::write(pty.master, hello, 10), 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ::close(pty.master);  // the simulated device goes away
  pty.master = -1;
  ::close(pty.slave);
  pty.slave = -1;
  std::vector<std::uint8_t> got;
  auto t0 = std::chrono::steady_clock::now();
  std::string reason;
  try {
    for (;;) {
      std::uint8_t buf[64];
      std::size_t n = port->read(buf, sizeof buf, 200);
      got.insert(got.end(), buf, buf + n);
      ASSERT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(1));
    }
  } catch (const DisconnectedError& e) {
    reason = e.what();
  }
  EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(1));
  EXPECT_NE(reason.find(pty.path), std::string::npos) << reason;
  // On Linux a hang-up discards unread bytes on a pty; whatever did arrive must be intact.
  EXPECT_TRUE(got.empty() || std::string(got.begin(), got.end()) == "last bytes");
}

TEST(DeviceTransportPty, CloseWakesABlockedReader) {
  Pty pty;
  auto port = PosixTtyTransport::open(pty.path, 115200);
  std::thread closer([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    port->close();
  });
  auto t0 = std::chrono::steady_clock::now();
  std::uint8_t buf[8];
  EXPECT_THROW(port->read(buf, sizeof buf, 5000), DisconnectedError);
  EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(1));
  closer.join();
}

TEST(DeviceTransportPty, OpenTransportPicksTermiosForPtys) {
  Pty pty;
  auto port = openTransport(pty.path, 115200);  // libserialport would refuse a pty
  ASSERT_EQ(::write(pty.master, "\x11\x13", 2), 2);
  auto got = readAll(*port, 2);
  EXPECT_EQ(got, (std::vector<std::uint8_t>{0x11, 0x13}));
}

TEST(DeviceTransportPty, MissingPortNamesPathAndReason) {
  try {
    openTransport("/dev/does-not-exist-42", 115200);
    FAIL() << "opened a port that does not exist";
  } catch (const TransportError& e) {
    std::string what = e.what();
    EXPECT_NE(what.find("/dev/does-not-exist-42"), std::string::npos) << what;
    EXPECT_NE(what.find("No such file"), std::string::npos) << what;
  }
}

TEST(DeviceTransportPty, RegularFileIsNotATerminal) {
  char path[] = "/tmp/magcal-notatty-XXXXXX";
  int fd = ::mkstemp(path);
  ASSERT_GE(fd, 0);
  ::close(fd);
  try {
    PosixTtyTransport::open(path, 115200);
    FAIL() << "a regular file was accepted as a tty";
  } catch (const TransportError& e) {
    EXPECT_NE(std::string(e.what()).find("not a terminal"), std::string::npos) << e.what();
  }
  ::unlink(path);
}

TEST(DeviceTransportPty, LibserialportRefusesPtysWithAReason) {
  Pty pty;
  try {
    SerialPortTransport::open(pty.path, 115200);
    FAIL() << "libserialport opened a pty";
  } catch (const TransportError& e) {
    EXPECT_NE(std::string(e.what()).find(pty.path), std::string::npos) << e.what();
  }
  for (const auto& port : listSerialPorts()) {  // whatever this machine has, never a pty
    EXPECT_EQ(port.name.rfind("/dev/", 0), 0u) << port.name;
    EXPECT_EQ(port.name.find("/dev/pts/"), std::string::npos) << port.name;
  }
}
