// Test helpers for the authenticated link: a fixed test key, and both halves of the
// session handshake on plain sockets (the emulator's and UdpDriver's are the real ones;
// these play the other end).
#pragma once

#include <atomic>
#include <cstdint>
#include <thread>

#include "driver/camera_link.h"
#include "driver/protocol.h"
#include "driver/udp.h"

namespace vgrasp::wiretest {

inline wire::MacKey test_key() {
  wire::crypto_init();
  wire::MacKey k;
  for (std::size_t i = 0; i < k.bytes.size(); ++i) k.bytes[i] = static_cast<std::uint8_t>(7 * i + 1);
  return k;
}

/// The controller's half on a connected socket: Hello (repeated every 100 ms) until the
/// matching HelloAck; returns the session key. Fails the test after `timeout_ns`.
inline wire::MacKey client_handshake(UdpSocket& sock, const wire::MacKey& key,
                                     std::int64_t timeout_ns = 3'000'000'000) {
  wire::Hello hello;
  wire::random_nonce(hello.client_nonce);
  const std::int64_t t0 = monotonic_ns();
  std::uint8_t buf[wire::kChunkMaxBytes + 1];
  while (monotonic_ns() - t0 < timeout_ns) {
    hello.h.stamp_ns = monotonic_ns();
    const std::size_t n = wire::encode(hello, key, buf);
    sock.send(buf, n);
    const std::int64_t until = monotonic_ns() + 100'000'000;
    while (monotonic_ns() < until) {
      if (!sock.wait_readable(until - monotonic_ns())) break;
      const long r = sock.receive(buf, sizeof buf);
      if (r < 0) continue;
      wire::HelloAck ack;
      if (wire::decode(buf, static_cast<std::size_t>(r), key, ack) == wire::DecodeError::Ok &&
          ack.client_nonce == hello.client_nonce)
        return wire::derive_session_key(key, ack.client_nonce, ack.server_nonce);
    }
  }
  ADD_FAILURE() << "no HelloAck within the timeout";
  return wire::MacKey{};
}

/// The hand controller's half on a bound socket, in a thread: answers the first authentic
/// Hello; session() joins it and returns the session key and the controller's address.
class HandshakeAnswer {
 public:
  HandshakeAnswer(UdpSocket& hand, const wire::MacKey& key) {
    thread_ = std::thread([this, &hand, key] {
      std::uint8_t buf[512];
      const std::int64_t t0 = monotonic_ns();
      while (monotonic_ns() - t0 < 5'000'000'000) {
        if (!hand.wait_readable(50'000'000)) continue;
        sockaddr_in from{};
        const long r = hand.receive(buf, sizeof buf, &from);
        wire::Hello hello;
        if (r < 0 || wire::decode(buf, static_cast<std::size_t>(r), key, hello) != wire::DecodeError::Ok) continue;
        wire::HelloAck ack;
        ack.client_nonce = hello.client_nonce;
        wire::random_nonce(ack.server_nonce);
        const std::size_t n = wire::encode(ack, key, buf);
        hand.send_to(buf, n, from);
        session_ = wire::derive_session_key(key, ack.client_nonce, ack.server_nonce);
        peer_ = from;
        return;
      }
    });
  }
  ~HandshakeAnswer() {
    if (thread_.joinable()) thread_.join();
  }
  wire::MacKey session() {
    if (thread_.joinable()) thread_.join();
    return session_;
  }
  sockaddr_in peer() {
    if (thread_.joinable()) thread_.join();
    return peer_;
  }

 private:
  std::thread thread_;
  wire::MacKey session_{};
  sockaddr_in peer_{};
};

}  // namespace vgrasp::wiretest
