#include "driver/link.h"

namespace vgrasp::wire {

const char* verdict_name(Verdict v) noexcept {
  switch (v) {
    case Verdict::Accepted: return "accepted";
    case Verdict::Corrupt: return "corrupt";
    case Verdict::BadVersion: return "bad_version";
    case Verdict::WrongType: return "wrong_type";
    case Verdict::Duplicate: return "duplicate";
    case Verdict::Reordered: return "reordered";
    case Verdict::Late: return "late";
  }
  return "unknown";
}

Verdict SequenceFilter::check(std::uint32_t seq, std::int64_t stamp_ns, std::int64_t recv_ns) noexcept {
  ++c_.received;
  // Offset of the sender's clock against ours plus this packet's transit time; the
  // smallest seen is the best estimate of the offset alone. Computed modulo 2^64 so that
  // no pair of stamps can overflow.
  const auto offset =
      static_cast<std::int64_t>(static_cast<std::uint64_t>(recv_ns) - static_cast<std::uint64_t>(stamp_ns));
  if (!have_offset_ || offset < min_offset_ns_) {
    min_offset_ns_ = offset;
    have_offset_ = true;
  }

  if (!have_) {
    have_ = true;
    newest_ = seq;
    window_ = 1;
    ++c_.accepted;
    return Verdict::Accepted;
  }

  const auto d = static_cast<std::int32_t>(seq - newest_);  // serial arithmetic
  const auto age = static_cast<std::int64_t>(static_cast<std::uint64_t>(offset) -
                                             static_cast<std::uint64_t>(min_offset_ns_));  // >= 0
  const bool too_old = max_age_ns_ > 0 && age > max_age_ns_;
  if (d > 0) {
    if (too_old) {
      ++c_.late;
      return Verdict::Late;
    }
    window_ = d >= 64 ? 1u : (window_ << d) | 1u;
    newest_ = seq;
    ++c_.accepted;
    return Verdict::Accepted;
  }
  const std::int64_t back = -static_cast<std::int64_t>(d);
  if (back < 64 && ((window_ >> back) & 1u) != 0) {
    ++c_.duplicate;
    return Verdict::Duplicate;
  }
  // Overtaken by a newer one: late when it also took longer than the age limit (a
  // delayed datagram), reordered when it did not (neighbours swapped on the way).
  if (too_old) {
    ++c_.late;
    return Verdict::Late;
  }
  ++c_.reordered;
  return Verdict::Reordered;
}

void SequenceFilter::count_decode_error(DecodeError e) noexcept {
  switch (e) {
    case DecodeError::Ok: return;  // not an error: the caller should have called check()
    case DecodeError::WrongSize:
    case DecodeError::BadMagic:
    case DecodeError::BadCrc:
    case DecodeError::BadValue: ++c_.corrupt; break;
    case DecodeError::BadVersion: ++c_.bad_version; break;
    case DecodeError::WrongType: ++c_.wrong_type; break;
  }
  ++c_.received;
}

void SequenceFilter::reset() noexcept {
  c_ = LinkCounters{};
  have_ = false;
  newest_ = 0;
  window_ = 0;
  have_offset_ = false;
  min_offset_ns_ = 0;
}

}  // namespace vgrasp::wire
