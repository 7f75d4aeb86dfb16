// TCP client and in-memory pipe: bytes arrive unchanged, a peer that closes or resets the
// connection is reported as a disconnect (within a second), and bad addresses name the problem.
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <thread>

#include "device/transport/open_transport.h"
#include "device/transport/tcp_transport.h"

using namespace magcal::device;

namespace {

/// A one-connection loopback server on an ephemeral port.
struct Server {
  int listener = -1, peer = -1, port = 0;
  Server() {
    listener = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    ::bind(listener, reinterpret_cast<sockaddr*>(&a), sizeof a);
    ::listen(listener, 1);
    socklen_t len = sizeof a;
    ::getsockname(listener, reinterpret_cast<sockaddr*>(&a), &len);
    port = ntohs(a.sin_port);
  }
  void accept() { peer = ::accept(listener, nullptr, nullptr); }
  ~Server() {
    if (peer >= 0) ::close(peer);
    ::close(listener);
  }
  std::string url() const { return "tcp://127.0.0.1:" + std::to_string(port); }
};

std::string readText(Transport& t, std::size_t want) {
  std::string got;
  auto end = std::chrono::steady_clock::now() + std::chrono::seconds(2);
  while (got.size() < want && std::chrono::steady_clock::now() < end) {
    std::uint8_t buf[128];
    std::size_t n = t.read(buf, sizeof buf, 50);
    got.append(reinterpret_cast<char*>(buf), n);
  }
  return got;
}

double secondsUntilDisconnect(Transport& t) {
  auto t0 = std::chrono::steady_clock::now();
  try {
    for (int i = 0; i < 100; ++i) {
      std::uint8_t buf[64];
      t.read(buf, sizeof buf, 100);
    }
  } catch (const DisconnectedError&) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  return 1e9;
}

}  // namespace

TEST(DeviceTransportTcp, ExchangesBytesBothWays) {
  Server server;
  auto client = openTransport(server.url());
  server.accept();
  ASSERT_GE(server.peer, 0);
  const std::string frame("\xFA\xFF\x30\x00\xD1\r\n", 7);
  ASSERT_EQ(::write(server.peer, frame.data(), frame.size()), 7);
  EXPECT_EQ(readText(*client, frame.size()), frame);
  client->write(std::string("GoToConfig"), 1000);
  char buf[16] = {};
  ASSERT_EQ(::read(server.peer, buf, sizeof buf), 10);
  EXPECT_EQ(std::string(buf, 10), "GoToConfig");
}

TEST(DeviceTransportTcp, PeerCloseIsADisconnect) {
  Server server;
  auto client = TcpTransport::connect(server.url());
  server.accept();
  ::close(server.peer);
  server.peer = -1;
  EXPECT_LT(secondsUntilDisconnect(*client), 1.0);
}

TEST(DeviceTransportTcp, ResetIsADisconnectNamingTheReset) {
  Server server;
  auto client = TcpTransport::connect(server.url());
  server.accept();
  client->write(std::string("x"), 1000);  // unread data makes close() send RST
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  linger l{1, 0};
  ::setsockopt(server.peer, SOL_SOCKET, SO_LINGER, &l, sizeof l);
  ::close(server.peer);
  server.peer = -1;
  std::uint8_t buf[8];
  try {
    for (int i = 0; i < 20; ++i) client->read(buf, sizeof buf, 100);
    FAIL() << "reset not seen";
  } catch (const DisconnectedError& e) {
    EXPECT_NE(std::string(e.what()).find("reset"), std::string::npos) << e.what();
  }
}

TEST(DeviceTransportTcp, RefusedConnectionNamesTheAddress) {
  int port;
  {
    Server unused;
    port = unused.port;
  }  // nothing listens there any more
  std::string url = "tcp://127.0.0.1:" + std::to_string(port);
  try {
    TcpTransport::connect(url);
    FAIL();
  } catch (const TransportError& e) {
    EXPECT_NE(std::string(e.what()).find(url), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("refused"), std::string::npos) << e.what();
  }
}

TEST(DeviceTransportTcp, ParsesAndRejectsUrls) {
  EXPECT_EQ(parseTcpUrl("tcp://localhost:4000").host, "localhost");
  EXPECT_EQ(parseTcpUrl("tcp://localhost:4000").port, 4000);
  EXPECT_EQ(parseTcpUrl("tcp://[::1]:23").host, "::1");
  EXPECT_THROW(parseTcpUrl("tcp://localhost"), TransportError);
  EXPECT_THROW(parseTcpUrl("tcp://host:99999"), TransportError);
  EXPECT_THROW(parseTcpUrl("tcp://host:12ab"), TransportError);
}

TEST(DeviceTransportTcp, MemoryPipeCarriesBytesAndReportsTheClosedEnd) {
  auto pipe = makeMemoryPipe("sim");
  pipe.device->write(std::string("Raw:1,2,3\r\n"), 100);
  EXPECT_EQ(readText(*pipe.host, 11), "Raw:1,2,3\r\n");
  pipe.device.reset();  // the in-process simulator stops
  EXPECT_LT(secondsUntilDisconnect(*pipe.host), 1.0);
}
