// Fault injection for the emulated hand controller's links: loss, delay, duplication,
// reordering and corruption, each at a given rate, drawn from a seeded generator so a
// run can be repeated. Bounded: at most kMaxHeld datagrams are held back at once (beyond
// that a delayed or reordered datagram is sent at once and counted as such anyway).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <random>

#include "driver/protocol.h"
#include "driver/udp.h"

namespace vgrasp {

struct FaultRates {
  double loss = 0;        ///< share of datagrams dropped
  double delay = 0;       ///< share held back by delay_ms
  double duplicate = 0;   ///< share sent twice
  double reorder = 0;     ///< share held back until the next datagram has gone
  double corrupt = 0;     ///< share with one bit flipped (after the CRC was computed)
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
    bool reorder = false;
    bool used = false;
  };
  bool chance(double p) noexcept;
  void flip_bit(std::uint8_t* data, std::size_t n) noexcept;
  Held* slot() noexcept;

  UdpSocket& sock_;
  FaultRates rates_;
  std::mt19937_64 rng_;
  std::array<Held, kMaxHeld> held_{};
  FaultCounters c_{};
};

}  // namespace vgrasp
