#include "driver/link.h"

#include <cstdint>

namespace vgrasp::wire {

namespace {

/// a - b modulo 2^64, read as signed: no pair of stamps can overflow.
std::int64_t diff(std::int64_t a, std::int64_t b) noexcept {
  return static_cast<std::int64_t>(static_cast<std::uint64_t>(a) - static_cast<std::uint64_t>(b));
}

std::int64_t abs64(std::int64_t v) noexcept {
  if (v == INT64_MIN) return INT64_MAX;
  return v < 0 ? -v : v;
}

}  // namespace

const char* verdict_name(Verdict v) noexcept {
  switch (v) {
    case Verdict::Accepted:
      return "accepted";
    case Verdict::Corrupt:
      return "corrupt";
    case Verdict::BadVersion:
      return "bad_version";
    case Verdict::WrongType:
      return "wrong_type";
    case Verdict::Duplicate:
      return "duplicate";
    case Verdict::Reordered:
      return "reordered";
    case Verdict::Late:
      return "late";
    case Verdict::Unauthenticated:
      return "unauthenticated";
    case Verdict::SeqJump:
      return "seq_jump";
    case Verdict::OffClock:
      return "off_clock";
  }
  return "unknown";
}

Verdict SequenceFilter::check(std::uint32_t seq, std::int64_t stamp_ns, std::int64_t recv_ns) noexcept {
  ++c_.received;
  // Offset of the sender's clock against ours plus this datagram's transit time.
  const std::int64_t offset = diff(recv_ns, stamp_ns);
  if (!have_) {
    have_ = true;
    newest_ = seq;
    window_ = 1;
    floor_ns_ = offset;
    floor_at_ns_ = recv_ns;
    ++c_.accepted;
    return Verdict::Accepted;
  }
  // The floor as it may have risen since its last update (a sender slower than us).
  const std::int64_t since = diff(recv_ns, floor_at_ns_);
  const std::int64_t floor = floor_ns_ + (since > 0 ? since / (1'000'000 / kMaxDriftPpm) : 0);
  const std::int64_t excess = diff(offset, floor);
  const bool checking = max_age_ns_ > 0;

  const auto d = static_cast<std::int32_t>(seq - newest_);  // serial arithmetic
  if (d <= 0) {
    const std::int64_t back = -static_cast<std::int64_t>(d);
    if (back < 64 && ((window_ >> back) & 1u) != 0) {
      ++c_.duplicate;
      return Verdict::Duplicate;
    }
    // Overtaken by a newer one: late when it also took longer than the age limit (a
    // delayed datagram), reordered when it did not (neighbours swapped on the way).
    if (checking && excess > max_age_ns_) {
      ++c_.late;
      return Verdict::Late;
    }
    ++c_.reordered;
    return Verdict::Reordered;
  }
  if (static_cast<std::uint32_t>(d) > kJumpWindow) {
    const auto from_candidate = static_cast<std::int32_t>(seq - jump_seq_);
    if (!(have_jump_ && from_candidate > 0 && static_cast<std::uint32_t>(from_candidate) <= kJumpWindow)) {
      have_jump_ = true;  // a candidate: acted upon only once the next datagram continues it
      jump_seq_ = seq;
      ++c_.seq_jump;
      return Verdict::SeqJump;
    }
    // Confirmed: the sender really moved on (a long loss); judged like any new datagram.
  }

  if (checking && abs64(excess) > max_age_ns_) {
    // Disagrees with the clock model: a delayed datagram (late), or a step of the sender's
    // clock, or a bad stamp. A run of kStepConfirm that agree with each other is a step.
    if (step_run_ > 0 && abs64(diff(offset, step_first_ns_)) <= max_age_ns_) {
      ++step_run_;
      if (diff(offset, step_min_ns_) < 0) step_min_ns_ = offset;
    } else {
      step_run_ = 1;
      step_first_ns_ = offset;
      step_min_ns_ = offset;
    }
    if (step_run_ < kStepConfirm) {
      if (excess > 0) {
        ++c_.late;
        return Verdict::Late;
      }
      ++c_.off_clock;
      return Verdict::OffClock;
    }
    floor_ns_ = step_min_ns_;  // re-learned: this datagram is accepted below
    floor_at_ns_ = recv_ns;
    ++c_.clock_steps;
  } else {
    floor_ns_ = diff(offset, floor) < 0 ? offset : floor;
    floor_at_ns_ = recv_ns;
  }
  step_run_ = 0;
  have_jump_ = false;
  window_ = d >= 64 ? 1u : (window_ << d) | 1u;
  newest_ = seq;
  ++c_.accepted;
  return Verdict::Accepted;
}

std::int64_t SequenceFilter::age_ns(std::int64_t stamp_ns, std::int64_t now_ns) const noexcept {
  if (!have_) return 0;
  const std::int64_t since = diff(now_ns, floor_at_ns_);
  const std::int64_t floor = floor_ns_ + (since > 0 ? since / (1'000'000 / kMaxDriftPpm) : 0);
  const std::int64_t age = diff(diff(now_ns, stamp_ns), floor);
  return age > 0 ? age : 0;
}

void SequenceFilter::count_decode_error(DecodeError e) noexcept {
  switch (e) {
    case DecodeError::Ok:
      return;  // not an error: the caller should have called check()
    case DecodeError::WrongSize:
    case DecodeError::BadMagic:
    case DecodeError::BadValue:
      ++c_.corrupt;
      break;
    case DecodeError::BadMac:
      ++c_.unauthenticated;
      break;
    case DecodeError::BadVersion:
      ++c_.bad_version;
      break;
    case DecodeError::WrongType:
      ++c_.wrong_type;
      break;
  }
  ++c_.received;
}

void SequenceFilter::reset() noexcept {
  const std::int64_t age = max_age_ns_;
  *this = SequenceFilter(age);
}

}  // namespace vgrasp::wire
