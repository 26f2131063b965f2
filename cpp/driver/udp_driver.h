// A hand controller on the network (docs/protocol.md): commands go to HOST:PORT, states
// come back to the same socket. Every datagram is decoded and filtered (wire::
// SequenceFilter); only the newest valid, in-time state is handed to the loop. Arrival
// times are the kernel's receive timestamps (SO_TIMESTAMPNS) moved onto the loop's
// clock, so a datagram that came on time but was read late -- the controller itself
// stalled -- is not called late.
#pragma once

#include <array>
#include <string>

#include "driver/hand_driver.h"
#include "driver/udp.h"

namespace vgrasp {

class UdpDriver final : public HandDriver {
 public:
  /// At most this many datagrams are read per cycle (the rest wait for the next one).
  static constexpr int kMaxDrain = 128;

  /// Connects to host:port. `max_age_ns`: the late-packet limit (0: off). Throws InputError / Error.
  UdpDriver(const std::string& host, int port, std::int64_t max_age_ns);
  bool receive(HandState& out, std::int64_t now_ns) noexcept override;
  void send(const HandCommand& c, std::int64_t now_ns) noexcept override;
  const wire::LinkCounters& counters() const noexcept override { return filter_.counters(); }
  const char* name() const noexcept override { return "udp"; }
  std::uint64_t send_failures() const noexcept { return send_failures_; }

 private:
  long receive_one(std::int64_t& realtime_stamp_ns, bool& stamped) noexcept;

  UdpSocket sock_;
  wire::SequenceFilter filter_;
  std::array<std::uint8_t, 512> rx_{};
  std::array<std::uint8_t, wire::kCommandBytes> tx_{};
  std::uint32_t seq_ = 0;
  std::uint64_t send_failures_ = 0;
};

}  // namespace vgrasp
