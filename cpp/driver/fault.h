// Fault injection for the emulated hand controller's links: loss, delay, duplication,
// reordering and corruption, each at a given rate, drawn from a seeded generator so a
// run can be repeated (a rate of 0 draws nothing). Per datagram, in this order: loss
// (dropped, nothing else); corruption (one bit flipped in a copy); duplication (it goes
// out twice, wherever it goes); delay (held until now + delay_ms, sent by flush) or else
// reorder (held until the next datagram has been sent, then sent right after it); else
// sent at once. docs/protocol.md has the details. Bounded: at most kMaxHeld datagrams are
// held back at once (beyond that a delayed or reordered datagram is sent at once and
// counted as such anyway); a datagram over wire::kChunkMaxBytes passes unfaulted.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <random>

#include "driver/protocol.h"
#include "driver/udp.h"

namespace vgrasp {

struct FaultRates {
  double loss = 0;       ///< share of datagrams dropped
  double delay = 0;      ///< share held back by delay_ms
  double duplicate = 0;  ///< share sent twice
  double reorder = 0;    ///< share held back until the next datagram has gone
  double corrupt = 0;    ///< share with one bit flipped (after the MAC was computed)
  double delay_ms = 10;
  bool any() const noexcept { return loss > 0 || delay > 0 || duplicate > 0 || reorder > 0 || corrupt > 0; }
  /// Throws InputError naming the first rate outside [0, 1] or a negative delay.
  void validate() const;
};

struct FaultCounters {
  std::uint64_t offered = 0, sent = 0, dropped = 0, delayed = 0, duplicated = 0, reordered = 0, corrupted = 0;
};

/// Sends datagrams through the faults. Not thread-safe; one per direction.
class FaultyLink {
 public:
  static constexpr std::size_t kMaxHeld = 64;

  FaultyLink(UdpSocket& socket, const FaultRates& rates, std::uint64_t seed);

  /// Offers one datagram for `to` at time `now_ns`.
  void send_to(const std::uint8_t* data, std::size_t n, const sockaddr_in& to, std::int64_t now_ns) noexcept;
  /// Sends the delayed datagrams that are due at `now_ns`; call once per step.
  void flush(std::int64_t now_ns) noexcept;
  /// For a received datagram: applies loss (returns false: drop it) and corruption (in place).
  bool filter_received(std::uint8_t* data, std::size_t n) noexcept;

  const FaultCounters& counters() const noexcept { return c_; }
  const FaultRates& rates() const noexcept { return rates_; }

 private:
  struct Held {
    std::array<std::uint8_t, wire::kChunkMaxBytes> bytes;
    std::size_t n = 0;
    sockaddr_in to{};
    std::int64_t due_ns = 0;  ///< for delayed; reordered ones wait for the next send
    std::uint64_t order = 0;  ///< offer order: held datagrams leave in it among equals
    int copies = 1;           ///< 2 when it is also duplicated
    bool reorder = false;
    bool used = false;
  };
  bool chance(double p) noexcept;
  void flip_bit(std::uint8_t* data, std::size_t n) noexcept;
  Held* slot() noexcept;
  /// Sends `copies` copies now; then, unless they were themselves held for reordering,
  /// the datagrams held for reordering (they have now been overtaken).
  void transmit(const std::uint8_t* data, std::size_t n, const sockaddr_in& to, int copies, bool release) noexcept;
  void release_reordered() noexcept;

  UdpSocket& sock_;
  FaultRates rates_;
  std::mt19937_64 rng_;
  std::array<Held, kMaxHeld> held_{};
  FaultCounters c_{};
  std::uint64_t next_order_ = 0;
  std::array<std::uint8_t, wire::kChunkMaxBytes> scratch_{};  ///< the corrupted copy
};

}  // namespace vgrasp
