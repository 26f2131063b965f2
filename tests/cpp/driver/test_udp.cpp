// The UDP socket over loopback: send and receive both ways, nothing pending, truncation,
// a dead peer (no throw), addresses and URLs refused with one-line messages.
#include <arpa/inet.h>
#include <gtest/gtest.h>

#include <array>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "core/errors.h"
#include "driver/udp.h"

using namespace vgrasp;

namespace {

constexpr std::int64_t kSecond = 1'000'000'000;

/// Runs `f`, expecting it to throw E; returns the message.
template <typename E, typename F>
std::string message_of(F f) {
  try {
    f();
  } catch (const E& e) {
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "threw another error: " << e.what();
    return "";
  }
  ADD_FAILURE() << "did not throw";
  return "";
}

std::vector<std::uint8_t> bytes(std::size_t n, std::uint8_t seed) {
  std::vector<std::uint8_t> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = static_cast<std::uint8_t>(seed + 13 * i);
  return v;
}

}  // namespace

TEST(UdpSocket, SendAndReceiveBothWaysOverLoopback) {
  UdpSocket server;
  server.bind("127.0.0.1", 0);
  const int port = server.local_port();
  ASSERT_GT(port, 0);
  UdpSocket client;
  client.connect("localhost", port);

  const std::vector<std::uint8_t> ping = bytes(212, 1);
  ASSERT_TRUE(client.send(ping.data(), ping.size()));
  ASSERT_TRUE(server.wait_readable(kSecond));
  std::array<std::uint8_t, 1024> buf{};
  sockaddr_in from{};
  ASSERT_EQ(server.receive(buf.data(), buf.size(), &from), 212);
  EXPECT_EQ(std::memcmp(buf.data(), ping.data(), ping.size()), 0);
  EXPECT_EQ(ntohs(from.sin_port), client.local_port());
  EXPECT_EQ(ntohl(from.sin_addr.s_addr), 0x7F000001u);

  const std::vector<std::uint8_t> pong = bytes(164, 2);
  ASSERT_TRUE(server.send_to(pong.data(), pong.size(), from));
  ASSERT_TRUE(client.wait_readable(kSecond));
  ASSERT_EQ(client.receive(buf.data(), buf.size()), 164);
  EXPECT_EQ(std::memcmp(buf.data(), pong.data(), pong.size()), 0);
}

TEST(UdpSocket, ReceiveReturnsMinusOneWhenNothingIsPending) {
  UdpSocket s;
  s.bind("127.0.0.1", 0);
  std::array<std::uint8_t, 64> buf{};
  EXPECT_EQ(s.receive(buf.data(), buf.size()), -1);
  EXPECT_FALSE(s.wait_readable(1'000'000));  // 1 ms
  EXPECT_FALSE(s.wait_readable(0));
  EXPECT_EQ(s.receive(buf.data(), buf.size()), -1);
}

TEST(UdpSocket, TruncationIsReportedWithTheTrueSize) {
  UdpSocket server;
  server.bind("127.0.0.1", 0);
  UdpSocket client;
  client.connect("127.0.0.1", server.local_port());
  const std::vector<std::uint8_t> big = bytes(300, 3);
  ASSERT_TRUE(client.send(big.data(), big.size()));
  ASSERT_TRUE(server.wait_readable(kSecond));
  std::array<std::uint8_t, 100> buf{};
  EXPECT_EQ(server.receive(buf.data(), buf.size()), 300);  // > cap: truncated
  EXPECT_EQ(std::memcmp(buf.data(), big.data(), buf.size()), 0);
  EXPECT_EQ(server.receive(buf.data(), buf.size()), -1);  // the rest is gone, not a second datagram
}

TEST(UdpSocket, SendingToAClosedPortReturnsFalseAndNeverThrows) {
  int dead_port = 0;
  {
    UdpSocket gone;
    gone.bind("127.0.0.1", 0);
    dead_port = gone.local_port();
  }
  UdpSocket client;
  client.connect("127.0.0.1", dead_port);
  const std::vector<std::uint8_t> d = bytes(32, 4);
  int refused = 0;
  for (int i = 0; i < 6; ++i) {
    bool ok = true;
    EXPECT_NO_THROW(ok = client.send(d.data(), d.size()));
    if (!ok) ++refused;
  }
  EXPECT_GT(refused, 0) << "the kernel's ICMP port-unreachable should show as a refused send";
  std::array<std::uint8_t, 64> buf{};
  EXPECT_EQ(client.receive(buf.data(), buf.size()), -1);
  EXPECT_FALSE(client.wait_readable(1'000'000));
}

TEST(UdpSocket, AReceiveAfterARefusedSendStillGetsTheData) {
  // The peer dies, our send draws an ICMP error (pending on our socket), the peer comes
  // back on the same port and sends: the pending error must not hide its datagram.
  auto peer = std::make_unique<UdpSocket>();
  peer->bind("127.0.0.1", 0);
  const int port = peer->local_port();
  UdpSocket s;
  s.connect("127.0.0.1", port);
  peer.reset();
  const std::vector<std::uint8_t> d = bytes(16, 5);
  ASSERT_TRUE(s.send(d.data(), d.size()));  // the error it draws is pending now
  UdpSocket back;
  back.bind("127.0.0.1", port);
  back.connect("127.0.0.1", s.local_port());
  ASSERT_TRUE(back.send(d.data(), d.size()));
  ASSERT_TRUE(s.wait_readable(kSecond));
  std::array<std::uint8_t, 64> buf{};
  EXPECT_EQ(s.receive(buf.data(), buf.size()), 16);
}

TEST(UdpSocket, BadAddressesAreInputErrors) {
  UdpSocket s;
  std::string m = message_of<InputError>([&] { s.connect("hand.example.com", 5000); });
  EXPECT_NE(m.find("hand.example.com"), std::string::npos) << m;
  message_of<InputError>([&] { s.bind("300.1.2.3", 0); });
  message_of<InputError>([&] { s.bind("", 0); });
  m = message_of<InputError>([&] { s.connect("127.0.0.1", 0); });
  EXPECT_NE(m.find("127.0.0.1:0"), std::string::npos) << m;
  message_of<InputError>([&] { s.bind("127.0.0.1", 65536); });
  message_of<InputError>([&] { s.bind("127.0.0.1", -1); });
}

TEST(UdpSocket, RefusalsNameTheAddressAndTheReason) {
  UdpSocket a;
  a.bind("127.0.0.1", 0);
  const int port = a.local_port();
  UdpSocket b;
  const std::string m = message_of<Error>([&] { b.bind("127.0.0.1", port); });
  EXPECT_NE(m.find("127.0.0.1:" + std::to_string(port)), std::string::npos) << m;
  EXPECT_NE(m.find(std::strerror(EADDRINUSE)), std::string::npos) << m;
  EXPECT_EQ(m.find('\n'), std::string::npos);
  // An address that is not this host's (TEST-NET-1).
  const std::string n = message_of<Error>([&] { b.bind("192.0.2.1", 5000); });
  EXPECT_NE(n.find("192.0.2.1:5000"), std::string::npos) << n;
}

TEST(UdpSocket, MovedSocketKeepsItsDescriptor) {
  UdpSocket a;
  a.bind("127.0.0.1", 0);
  const int fd = a.fd();
  const int port = a.local_port();
  UdpSocket b(std::move(a));
  EXPECT_EQ(b.fd(), fd);
  EXPECT_EQ(b.local_port(), port);
  UdpSocket c;
  c = std::move(b);
  EXPECT_EQ(c.fd(), fd);
}

TEST(UdpSocket, ReceiveBufferCanBeRaised) {
  UdpSocket s;
  const int before = s.set_receive_buffer(1);  // the kernel's minimum
  const int after = s.set_receive_buffer(1 << 20);
  EXPECT_GT(after, before);
  EXPECT_GT(after, 0);
}

TEST(UdpSocket, ParseUdpUrl) {
  UdpEndpoint e = parse_udp_url("udp://127.0.0.1:47000");
  EXPECT_EQ(e.host, "127.0.0.1");
  EXPECT_EQ(e.port, 47000);
  e = parse_udp_url("udp://localhost:1");
  EXPECT_EQ(e.host, "localhost");
  EXPECT_EQ(e.port, 1);
  EXPECT_EQ(parse_udp_url("udp://10.0.0.2:65535").port, 65535);
  for (const char* bad :
       {"", "sim", "127.0.0.1:5000", "tcp://127.0.0.1:5000", "udp://", "udp://127.0.0.1",
        "udp://127.0.0.1:", "udp://:5000", "udp://127.0.0.1:0", "udp://127.0.0.1:65536", "udp://127.0.0.1:5x",
        "udp://127.0.0.1:-5", "udp://hand:5000", "udp://[::1]:5000", "udp://127.0.0.1:123456"}) {
    const std::string m = message_of<InputError>([&] { parse_udp_url(bad); });
    EXPECT_NE(m.find(std::string("'") + bad + "'"), std::string::npos) << bad << ": " << m;
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;
  }
}
