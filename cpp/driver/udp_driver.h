// A hand controller on the network (docs/protocol.md): commands go to HOST:PORT, states
// come back to the same socket (connected: the kernel drops datagrams from any other
// source). The constructor runs the session handshake (Hello / HelloAck under the
// long-term key); then every datagram carries a MAC under the session key. Every
// datagram is decoded, authenticated and filtered (wire::SequenceFilter); only the newest
// valid, in-time state is handed to the loop, with its age at the loop's `now`. Arrival
// times for the filter's clock model are the kernel's receive timestamps (SO_TIMESTAMPNS)
// moved onto the loop's clock, so a datagram that came on time but was read late -- the
// controller itself stalled -- is not called late; its age (HandState::age_ns) still
// counts the time it waited in the socket.
#pragma once

#include <array>
#include <string>

#include "driver/hand_driver.h"
#include "driver/udp.h"

namespace vgrasp {

class UdpDriver final : public HandDriver {
 public:
  /// At most this many datagrams are read per cycle. The receive buffer is sized so that
  /// it holds fewer state datagrams than this (kReceiveBufferBytes; Linux doubles the
  /// request for its bookkeeping, and a datagram of 224 bytes takes about 1 KiB of it),
  /// so one drain empties it and the newest state is always the one used.
  static constexpr int kMaxDrain = 256;
  static constexpr int kReceiveBufferBytes = 64 * 1024;
  /// Hello is repeated this often during the handshake.
  static constexpr std::int64_t kHelloRepeatNs = 100'000'000;

  /// Connects to host:port and runs the handshake, waiting up to `handshake_timeout_ns`
  /// for the answer. `max_age_ns`: the late-packet limit (0: off). Throws InputError (bad
  /// address; an answer under another key or of another protocol version) or Error. When
  /// nothing answers, the driver has no session: no state will ever be accepted (the loop
  /// stops on its link timeout, as with a silent hand) and handshake_failure() says why.
  UdpDriver(const std::string& host, int port, std::int64_t max_age_ns, const wire::MacKey& key,
            std::int64_t handshake_timeout_ns = 3'000'000'000);
  bool receive(HandState& out, std::int64_t now_ns) noexcept override;
  void send(const HandCommand& c, std::int64_t now_ns) noexcept override;
  const wire::LinkCounters& counters() const noexcept override { return filter_.counters(); }
  const char* name() const noexcept override { return "udp"; }
  std::uint64_t send_failures() const noexcept { return send_failures_; }
  /// The session's key (the camera channel uses it too).
  const wire::MacKey& session_key() const noexcept { return session_; }
  /// The receive buffer the kernel granted (bytes, as getsockopt reports it).
  int receive_buffer_bytes() const noexcept { return rcvbuf_; }
  /// Empty after a handshake that succeeded; else what went wrong (nothing answered).
  const std::string& handshake_failure() const noexcept { return handshake_failure_; }

 private:
  long receive_one(std::int64_t& realtime_stamp_ns, bool& stamped) noexcept;
  void handshake(const std::string& where, const wire::MacKey& key, std::int64_t timeout_ns);

  UdpSocket sock_;
  wire::SequenceFilter filter_;
  wire::MacKey session_{};
  std::array<std::uint8_t, 512> rx_{};
  std::array<std::uint8_t, wire::kCommandBytes> tx_{};
  std::uint32_t seq_ = 0;
  std::uint64_t send_failures_ = 0;
  int rcvbuf_ = 0;
  std::string handshake_failure_;
};

}  // namespace vgrasp
