// What a receiver does with a datagram that decoded cleanly (its MAC matched): act on it
// only if it is new (a higher sequence number than any accepted, by at most a window, or
// confirmed by the datagram after it), not a duplicate, not an old datagram overtaken by
// a newer one, and in time by the link's clock model. Everything else is counted, never
// acted upon. Allocation-free and O(1): used inside the real-time cycle.
#pragma once

#include <cstdint>

#include "driver/protocol.h"

namespace vgrasp::wire {

/// Per-link counters: every datagram received lands in exactly one of the verdicts.
struct LinkCounters {
  std::uint64_t received = 0;     ///< datagrams read from the socket
  std::uint64_t accepted = 0;     ///< new, valid, in time: acted upon
  std::uint64_t corrupt = 0;      ///< wrong size, bad magic, non-finite value, unknown mode
  std::uint64_t bad_version = 0;  ///< another protocol version
  std::uint64_t wrong_type = 0;   ///< a datagram of another type on this channel
  std::uint64_t duplicate = 0;    ///< a sequence number already accepted
  std::uint64_t reordered = 0;    ///< older than the newest accepted (overtaken), not seen before, within the age limit
  std::uint64_t late = 0;         ///< not a duplicate, and slower than the age limit (new or overtaken)
  std::uint64_t unauthenticated = 0;  ///< the MAC did not match (forged, corrupted, another key or session)
  std::uint64_t seq_jump = 0;         ///< a sequence number too far ahead, not (yet) confirmed by the next one
  std::uint64_t off_clock = 0;        ///< stamped earlier than the clock model allows by more than the age limit
  std::uint64_t clock_steps = 0;      ///< times the clock model was re-learned (confirmed step); not a verdict
};

enum class Verdict {
  Accepted,
  Corrupt,
  BadVersion,
  WrongType,
  Duplicate,
  Reordered,
  Late,
  Unauthenticated,
  SeqJump,
  OffClock
};
const char* verdict_name(Verdict v) noexcept;

/// Sequence and age filter for one direction of a link (docs/protocol.md, "Link filter").
///
/// Sequence numbers are compared in serial arithmetic (wrap-around after 2^32). A window of
/// the last 64 sequence numbers tells duplicates from reordered datagrams. A datagram more
/// than kJumpWindow ahead of the newest is held as a candidate and not acted upon; the
/// next datagram that continues it (at most kJumpWindow after it) confirms the jump.
///
/// Clock model: the sender's clock runs at (1 + e) times ours plus an offset, |e| up to
/// kMaxDriftPpm. The filter keeps a floor F of (receive time - stamp), the offset plus the
/// fastest transit: each accepted datagram lowers it to its own value when smaller, and
/// between datagrams it may rise by kMaxDriftPpm of the time passed, so a sender slower
/// than us is tracked, not called late. A datagram whose (receive - stamp) is more than
/// max_age_ns above F is late; more than max_age_ns below F, off-clock. kStepConfirm such
/// datagrams in a row that agree with each other (within max_age_ns) are a step of the
/// sender's clock: F is re-learned from them and the last of them is accepted. Only
/// datagrams that passed every other check change F. max_age_ns <= 0 disables the age
/// checks (F is still tracked for age_ns()).
class SequenceFilter {
 public:
  static constexpr std::uint32_t kJumpWindow = 1000;  ///< 1 s of datagrams at 1 kHz
  static constexpr int kStepConfirm = 8;
  static constexpr std::int64_t kMaxDriftPpm = 250;  ///< allowance; the design bound is +-200 ppm

  explicit SequenceFilter(std::int64_t max_age_ns = 0) noexcept : max_age_ns_(max_age_ns) {}

  /// Classifies a decoded, authenticated datagram received at `recv_ns` (receiver's
  /// clock) and counts it.
  Verdict check(std::uint32_t seq, std::int64_t stamp_ns, std::int64_t recv_ns) noexcept;
  /// Counts a datagram that did not decode (WrongSize, BadMagic, BadValue: corrupt;
  /// BadMac: unauthenticated; BadVersion: bad_version; WrongType: wrong_type). Ok counts
  /// nothing: use check().
  void count_decode_error(DecodeError e) noexcept;

  /// The estimated age at `now_ns` of a datagram the sender stamped `stamp_ns`: now minus
  /// its send time on our clock by the model (the fastest transit counts as 0); >= 0.
  std::int64_t age_ns(std::int64_t stamp_ns, std::int64_t now_ns) const noexcept;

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
  bool have_jump_ = false;
  std::uint32_t jump_seq_ = 0;
  std::int64_t floor_ns_ = 0;       ///< F
  std::int64_t floor_at_ns_ = 0;    ///< receive time F was last updated
  int step_run_ = 0;                ///< disagreeing datagrams in a row
  std::int64_t step_min_ns_ = 0;    ///< their smallest (receive - stamp)
  std::int64_t step_first_ns_ = 0;  ///< the first one's (receive - stamp)
};

}  // namespace vgrasp::wire
