// What a receiver does with a datagram that decoded cleanly: act on it only if it is new
// (a higher sequence number than any accepted), not a duplicate, not an old packet
// overtaken by a newer one, and not late. Everything else is counted, never acted upon.
// Allocation-free and O(1): used inside the real-time cycle.
#pragma once

#include <cstdint>

#include "driver/protocol.h"

namespace vgrasp::wire {

/// Per-link counters: every datagram received lands in exactly one of the verdicts.
struct LinkCounters {
  std::uint64_t received = 0;     ///< datagrams read from the socket
  std::uint64_t accepted = 0;     ///< new, valid, in time: acted upon
  std::uint64_t corrupt = 0;      ///< wrong size, bad magic or CRC, non-finite value, unknown mode
  std::uint64_t bad_version = 0;  ///< another protocol version
  std::uint64_t wrong_type = 0;   ///< a datagram of another type on this channel
  std::uint64_t duplicate = 0;    ///< a sequence number already accepted
  std::uint64_t reordered = 0;    ///< older than the newest accepted (overtaken), not seen before, within the age limit
  std::uint64_t late = 0;         ///< not a duplicate, and slower than the age limit (new or overtaken)
};

enum class Verdict { Accepted, Corrupt, BadVersion, WrongType, Duplicate, Reordered, Late };
const char* verdict_name(Verdict v) noexcept;

/// Sequence and age filter for one direction of a link.
///
/// Sequence numbers are compared in serial arithmetic (wrap-around after 2^32). A window of
/// the last 64 sequence numbers tells duplicates from reordered packets.
///
/// Age: the sender's clock is not the receiver's, so the filter estimates the offset as
/// the smallest (receive time - stamp) seen -- the fastest delivery -- and calls a packet
/// late when it took more than `max_age_ns` longer than that. max_age_ns <= 0 disables it.
class SequenceFilter {
 public:
  explicit SequenceFilter(std::int64_t max_age_ns = 0) noexcept : max_age_ns_(max_age_ns) {}

  /// Classifies a decoded datagram received at `recv_ns` (receiver's clock) and counts it.
  Verdict check(std::uint32_t seq, std::int64_t stamp_ns, std::int64_t recv_ns) noexcept;
  /// Counts a datagram that did not decode (WrongSize, BadMagic, BadCrc, BadValue: corrupt;
  /// BadVersion: bad_version; WrongType: wrong_type). Ok counts nothing: use check().
  void count_decode_error(DecodeError e) noexcept;

  const LinkCounters& counters() const noexcept { return c_; }
  bool any_accepted() const noexcept { return have_; }
  std::uint32_t newest_seq() const noexcept { return newest_; }
  void reset() noexcept;

 private:
  std::int64_t max_age_ns_;
  LinkCounters c_{};
  bool have_ = false;
  std::uint32_t newest_ = 0;
  std::uint64_t window_ = 0;  ///< bit k: newest_ - k was accepted
  bool have_offset_ = false;
  std::int64_t min_offset_ns_ = 0;
};

}  // namespace vgrasp::wire
