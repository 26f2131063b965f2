// The sequence and age filter: new packets accepted, duplicates (immediate and within the
// window), overtaken and far-old packets, wrap-around at 2^32, late packets by the clock
// model under an offset, +-200 ppm of drift over a simulated hour with no spurious
// rejection while a delayed datagram is still caught, clock steps re-learned after
// kStepConfirm datagrams, sequence jumps that need confirming, one bad stamp or sequence
// number that cannot lock the link out, duplicates that change nothing, and counters that
// always add up.
#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <set>
#include <string>

#include "driver/link.h"

using namespace vgrasp::wire;

namespace {

constexpr std::int64_t kMs = 1'000'000;

/// Sum of every verdict counter: must equal `received`.
std::uint64_t verdict_sum(const LinkCounters& c) {
  return c.accepted + c.corrupt + c.bad_version + c.wrong_type + c.duplicate + c.reordered + c.late +
         c.unauthenticated + c.seq_jump + c.off_clock;
}

/// Checks a packet sent at `t` ms and received 0.1 ms later (no age limit concerns).
Verdict at(SequenceFilter& f, std::uint32_t seq, std::int64_t t_ms = 0) {
  return f.check(seq, t_ms * kMs, t_ms * kMs + kMs / 10);
}

}  // namespace

TEST(LinkFilter, FirstPacketAndInOrderAreAccepted) {
  SequenceFilter f;
  EXPECT_FALSE(f.any_accepted());
  EXPECT_EQ(at(f, 1000), Verdict::Accepted);
  EXPECT_TRUE(f.any_accepted());
  for (std::uint32_t s = 1001; s < 1100; ++s) EXPECT_EQ(at(f, s), Verdict::Accepted);
  EXPECT_EQ(f.newest_seq(), 1099u);
  EXPECT_EQ(f.counters().accepted, 100u);
  EXPECT_EQ(f.counters().received, 100u);
}

TEST(LinkFilter, GapsAreAcceptedAsNew) {
  SequenceFilter f;
  EXPECT_EQ(at(f, 1), Verdict::Accepted);
  EXPECT_EQ(at(f, 5), Verdict::Accepted);         // 2..4 lost: nothing to hold against 5
  EXPECT_EQ(at(f, 5 + 1000), Verdict::Accepted);  // a jump of the whole jump window: still new
  EXPECT_EQ(f.newest_seq(), 1005u);
}

TEST(LinkFilter, DuplicateImmediateAndWithinTheWindow) {
  SequenceFilter f;
  EXPECT_EQ(at(f, 7), Verdict::Accepted);
  EXPECT_EQ(at(f, 7), Verdict::Duplicate);  // the newest again
  for (std::uint32_t s = 8; s <= 100; ++s) ASSERT_EQ(at(f, s), Verdict::Accepted);
  EXPECT_EQ(at(f, 100), Verdict::Duplicate);
  EXPECT_EQ(at(f, 90), Verdict::Duplicate);
  EXPECT_EQ(at(f, 37), Verdict::Duplicate);  // 63 back: the window's oldest
  EXPECT_EQ(at(f, 36), Verdict::Reordered);  // 64 back: beyond the window, can no longer tell
  EXPECT_EQ(f.counters().duplicate, 4u);
  EXPECT_EQ(f.newest_seq(), 100u);
}

TEST(LinkFilter, OvertakenPacketIsReorderedAndNotActedUpon) {
  SequenceFilter f;
  EXPECT_EQ(at(f, 1), Verdict::Accepted);
  EXPECT_EQ(at(f, 3), Verdict::Accepted);
  EXPECT_EQ(at(f, 2), Verdict::Reordered);  // came after 3: too old to act upon
  EXPECT_EQ(at(f, 2), Verdict::Reordered);  // it was never accepted, so its copy is no duplicate
  EXPECT_EQ(at(f, 1), Verdict::Duplicate);
  EXPECT_EQ(at(f, 4), Verdict::Accepted);
  EXPECT_EQ(f.newest_seq(), 4u);
  EXPECT_EQ(f.counters().reordered, 2u);
}

TEST(LinkFilter, FarOldPacketIsReordered) {
  SequenceFilter f;
  EXPECT_EQ(at(f, 1), Verdict::Accepted);
  EXPECT_EQ(at(f, 100000), Verdict::SeqJump);   // far ahead: held as a candidate
  EXPECT_EQ(at(f, 100001), Verdict::Accepted);  // continued: the jump is confirmed
  EXPECT_EQ(at(f, 1), Verdict::Reordered);      // accepted once, but far outside the window
  EXPECT_EQ(at(f, 99999), Verdict::Reordered);
  // Half the sequence space away is "older" (serial arithmetic cannot tell; old is the safe side).
  EXPECT_EQ(at(f, 100001u + 0x80000000u), Verdict::Reordered);
  EXPECT_EQ(at(f, 100001u + 0x7FFFFFFFu), Verdict::SeqJump);
}

TEST(LinkFilter, ASequenceJumpBeyondTheWindowNeedsTheNextDatagramToConfirmIt) {
  SequenceFilter f;
  for (std::uint32_t s = 1; s <= 10; ++s) ASSERT_EQ(at(f, s, s), Verdict::Accepted);
  // One datagram far ahead (a bug, a forged number): not acted upon ...
  EXPECT_EQ(at(f, 10 + SequenceFilter::kJumpWindow + 1, 11), Verdict::SeqJump);
  // ... and the sender's sequence goes on as if it had not come: nobody is locked out.
  for (std::uint32_t s = 11; s <= 20; ++s) ASSERT_EQ(at(f, s, s + 1), Verdict::Accepted) << s;
  EXPECT_EQ(f.newest_seq(), 20u);
  // A real jump (the sender lost or skipped numbers) is confirmed by the datagram after it.
  EXPECT_EQ(at(f, 5000, 40), Verdict::SeqJump);
  EXPECT_EQ(at(f, 5001, 41), Verdict::Accepted);
  EXPECT_EQ(f.newest_seq(), 5001u);
  EXPECT_EQ(at(f, 21, 42), Verdict::Reordered);  // the old sequence is now the past
  // A confirmation must continue the candidate, within the window.
  EXPECT_EQ(at(f, 9000, 43), Verdict::SeqJump);
  EXPECT_EQ(at(f, 9000 + SequenceFilter::kJumpWindow + 1, 44), Verdict::SeqJump);
  EXPECT_EQ(f.newest_seq(), 5001u);
  EXPECT_EQ(f.counters().seq_jump, 4u);
}

TEST(LinkFilter, PlusMinus200PpmDriftOverOneSimulatedHourNoSpuriousRejectionAndDelaysCaught) {
  // 1 kHz for an hour, the sender's clock (1 + e) times ours, e = +-200 ppm (and 0), an
  // arbitrary offset, transit 40 us plus jitter up to 1.5 ms (a tail to 4 ms). Every 10 s
  // one datagram is delayed by 30 ms (overtaken by 30 later ones): each must be late; no
  // other datagram may be rejected, the model must never think the clock stepped.
  for (const double ppm : {200.0, -200.0, 0.0}) {
    SequenceFilter f(10 * kMs);
    std::mt19937_64 rng(static_cast<std::uint64_t>(ppm + 1000));
    std::uniform_int_distribution<std::int64_t> jitter(0, 1'500'000);
    constexpr std::int64_t kN = 3'600'000;
    constexpr std::int64_t kOffset = 123'456'789'000LL;
    std::uint64_t delayed = 0, caught = 0, rejected_other = 0;
    std::int64_t held_seq = -1, held_stamp = 0, held_due = 0;
    for (std::int64_t i = 0; i < kN; ++i) {
      const std::int64_t t = i * kMs;  // our clock when sent
      const auto stamp = static_cast<std::int64_t>(static_cast<double>(t) * (1.0 + ppm * 1e-6)) + kOffset;
      std::int64_t transit = 40'000 + jitter(rng);
      if (rng() % 1000 == 0) transit += 2'500'000;
      const auto seq = static_cast<std::uint32_t>(i + 1);
      if (i % 10'000 == 5'000) {  // held back 30 ms
        held_seq = seq;
        held_stamp = stamp;
        held_due = t + 30 * kMs;
        ++delayed;
        continue;
      }
      if (f.check(seq, stamp, t + transit) != Verdict::Accepted) ++rejected_other;
      if (held_seq >= 0 && t >= held_due) {
        const Verdict v = f.check(static_cast<std::uint32_t>(held_seq), held_stamp, held_due);
        if (v == Verdict::Late) ++caught;
        held_seq = -1;
      }
    }
    EXPECT_EQ(rejected_other, 0u) << ppm << " ppm";
    EXPECT_EQ(caught, delayed) << ppm << " ppm";
    EXPECT_EQ(delayed, 360u);
    EXPECT_EQ(f.counters().clock_steps, 0u);
    EXPECT_EQ(f.counters().off_clock, 0u);
    EXPECT_EQ(f.counters().late, delayed);
  }
}

TEST(LinkFilter, ANewDatagramDelayedBeyondTheLimitIsStillLateUnderDrift) {
  // 100 s at -200 ppm (the sender slow: the old minimum-offset filter called everything
  // late after 50 s here), then a datagram that took 25 ms: late.
  SequenceFilter f(10 * kMs);
  std::int64_t t = 0;
  std::uint32_t seq = 1;
  for (; t < 100'000 * kMs; t += kMs, ++seq) {
    const auto stamp = static_cast<std::int64_t>(static_cast<double>(t) * (1.0 - 200e-6));
    ASSERT_EQ(f.check(seq, stamp, t + 100'000), Verdict::Accepted) << t / kMs << " ms";
  }
  const auto stamp = static_cast<std::int64_t>(static_cast<double>(t) * (1.0 - 200e-6));
  EXPECT_EQ(f.check(seq, stamp, t + 25 * kMs), Verdict::Late);
}

TEST(LinkFilter, AClockStepIsRelearnedAfterStepConfirmDatagramsEitherWay) {
  for (const std::int64_t step : {-1'000 * kMs, 2'000 * kMs}) {
    SequenceFilter f(10 * kMs);
    std::uint32_t seq = 1;
    std::int64_t t = 0;
    for (; t < 100 * kMs; t += kMs) ASSERT_EQ(f.check(seq++, t, t + 50'000), Verdict::Accepted);
    // The sender's clock jumps by `step`: the first kStepConfirm - 1 disagree ...
    const Verdict want = step < 0 ? Verdict::Late : Verdict::OffClock;
    for (int k = 0; k < SequenceFilter::kStepConfirm - 1; ++k, t += kMs)
      EXPECT_EQ(f.check(seq++, t + step, t + 50'000), want) << k;
    // ... the kStepConfirm-th confirms the step and is accepted, and so is what follows.
    for (int k = 0; k < 100; ++k, t += kMs) ASSERT_EQ(f.check(seq++, t + step, t + 50'000), Verdict::Accepted) << k;
    EXPECT_EQ(f.counters().clock_steps, 1u);
    EXPECT_EQ(f.age_ns(t + step, t + 50'000), 0);
  }
}

TEST(LinkFilter, OneBadTimestampDoesNotLockTheLinkOut) {
  for (const std::int64_t bad :
       {std::int64_t{9'000'000'000'000'000'000LL}, std::int64_t{-8'000'000'000'000'000'000LL}, std::int64_t{0}}) {
    SequenceFilter f(10 * kMs);
    std::uint32_t seq = 1;
    std::int64_t t = 5'000 * kMs;
    for (int k = 0; k < 50; ++k, t += kMs) ASSERT_EQ(f.check(seq++, t, t + 50'000), Verdict::Accepted);
    EXPECT_NE(f.check(seq++, bad, t + 50'000), Verdict::Accepted);  // wildly off: not acted upon
    t += kMs;
    for (int k = 0; k < 50; ++k, t += kMs) ASSERT_EQ(f.check(seq++, t, t + 50'000), Verdict::Accepted) << k;
    EXPECT_EQ(f.counters().clock_steps, 0u);
  }
}

TEST(LinkFilter, DuplicatesAndRejectedDatagramsChangeNothing) {
  SequenceFilter f(10 * kMs);
  for (std::uint32_t s = 1; s <= 20; ++s) ASSERT_EQ(f.check(s, s * kMs, s * kMs + kMs), Verdict::Accepted);
  const std::int64_t age = f.age_ns(20 * kMs, 21 * kMs);
  // A duplicate, an overtaken datagram and a late one, each with a stamp that would lower
  // (or raise) the model a lot if it were learned from:
  EXPECT_EQ(f.check(20, 500 * kMs, 21 * kMs), Verdict::Duplicate);
  EXPECT_EQ(f.check(3, 900 * kMs, 21 * kMs), Verdict::Duplicate);
  EXPECT_EQ(f.check(21, -500 * kMs, 21 * kMs), Verdict::Late);
  EXPECT_EQ(f.age_ns(20 * kMs, 21 * kMs), age);
  EXPECT_EQ(f.newest_seq(), 20u);
  EXPECT_EQ(f.check(21, 21 * kMs, 22 * kMs), Verdict::Accepted);
}

TEST(LinkFilter, AgeIsMeasuredAgainstNow) {
  SequenceFilter f(10 * kMs);
  ASSERT_EQ(f.check(1, 1000 * kMs, 1000 * kMs + 100'000), Verdict::Accepted);  // offset + 0.1 ms transit
  EXPECT_EQ(f.age_ns(1000 * kMs, 1000 * kMs + 100'000), 0);                    // read as it came
  // Read 100 ms later (the reader stalled): 100 ms old, although it came on time.
  const std::int64_t age = f.age_ns(1000 * kMs, 1100 * kMs + 100'000);
  EXPECT_GE(age, 100 * kMs - 100'000);
  EXPECT_LE(age, 100 * kMs);
}

TEST(LinkFilter, WrapAroundAtTwoToThe32) {
  SequenceFilter f;
  for (std::uint32_t s : {0xFFFFFFFDu, 0xFFFFFFFEu, 0xFFFFFFFFu, 0u, 1u, 2u})
    EXPECT_EQ(at(f, s), Verdict::Accepted) << s;
  EXPECT_EQ(f.newest_seq(), 2u);
  EXPECT_EQ(at(f, 0xFFFFFFFFu), Verdict::Duplicate);  // 3 back across the wrap
  EXPECT_EQ(at(f, 0u), Verdict::Duplicate);
  EXPECT_EQ(at(f, 0xFFFFFFFCu), Verdict::Reordered);  // never accepted
  EXPECT_EQ(at(f, 3u), Verdict::Accepted);

  SequenceFilter g;
  EXPECT_EQ(at(g, 0xFFFFFFF0u), Verdict::Accepted);
  EXPECT_EQ(at(g, 5u), Verdict::Accepted);            // 21 ahead, across the wrap
  EXPECT_EQ(at(g, 0xFFFFFFFFu), Verdict::Reordered);  // overtaken across the wrap
  EXPECT_EQ(at(g, 0xFFFFFFF0u), Verdict::Duplicate);
}

TEST(LinkFilter, LateByAgeUnderAClockOffset) {
  // The sender's clock runs 5 s behind the receiver's (stamps are ~5 s before arrival);
  // deliveries take 0.1 ms except where said. Limit: 10 ms slower than the fastest.
  constexpr std::int64_t kOffset = 5'000 * kMs;
  SequenceFilter f(10 * kMs);
  const auto send = [&](std::uint32_t seq, std::int64_t sent_ms, double transit_ms) {
    const std::int64_t stamp = sent_ms * kMs;
    return f.check(seq, stamp, stamp + kOffset + static_cast<std::int64_t>(transit_ms * kMs));
  };
  // The first packet was slow (6 ms): the estimate starts high...
  EXPECT_EQ(send(1, 0, 6.0), Verdict::Accepted);
  // ...so with only that estimate a 15 ms transit would look 9 ms late: in time.
  // Faster packets lower the estimate to 0.1 ms;
  EXPECT_EQ(send(2, 1, 0.1), Verdict::Accepted);
  EXPECT_EQ(send(3, 2, 0.1), Verdict::Accepted);
  // then 15 ms is 14.9 ms slower than the fastest: late, counted, not acted upon.
  EXPECT_EQ(send(4, 3, 15.0), Verdict::Late);
  EXPECT_EQ(f.newest_seq(), 3u);                   // a late packet does not advance the sequence
  EXPECT_EQ(send(5, 4, 10.0), Verdict::Accepted);  // 9.9 ms slower: within the limit
  EXPECT_EQ(send(6, 5, 10.2), Verdict::Late);      // 10.1 ms slower: over it
  EXPECT_EQ(send(6, 6, 0.1), Verdict::Accepted);   // a fresh copy of 6 in time is acted upon
  EXPECT_EQ(f.counters().late, 2u);
  EXPECT_EQ(f.counters().accepted, 5u);

  // A sender whose clock is ahead (negative offsets) works the same.
  SequenceFilter g(10 * kMs);
  EXPECT_EQ(g.check(1, 9'000 * kMs, 1 * kMs), Verdict::Accepted);
  EXPECT_EQ(g.check(2, 9'001 * kMs, 2 * kMs), Verdict::Accepted);
  EXPECT_EQ(g.check(3, 9'002 * kMs, 3 * kMs + 11 * kMs), Verdict::Late);
}

TEST(LinkFilter, AgeLimitOffAcceptsAnyDelay) {
  SequenceFilter f(0);
  EXPECT_EQ(f.check(1, 0, kMs / 10), Verdict::Accepted);
  EXPECT_EQ(f.check(2, kMs, 10'000 * kMs), Verdict::Accepted);
  EXPECT_EQ(f.counters().late, 0u);
}

TEST(LinkFilter, OvertakenPacketsAreLateWhenSlowAndDuplicatesWhateverTheirAge) {
  SequenceFilter f(kMs);
  EXPECT_EQ(f.check(10, 0, 0), Verdict::Accepted);
  EXPECT_EQ(f.check(11, kMs, kMs), Verdict::Accepted);
  EXPECT_EQ(f.check(10, 0, 50 * kMs), Verdict::Duplicate);
  EXPECT_EQ(f.check(9, 0, 50 * kMs), Verdict::Late);      // delayed 50 ms and overtaken
  EXPECT_EQ(f.check(8, 0, kMs / 2), Verdict::Reordered);  // overtaken, but within the limit
  EXPECT_EQ(f.counters().late, 1u);
  EXPECT_EQ(f.counters().reordered, 1u);
}

TEST(LinkFilter, DecodeErrorsAreCountedByKind) {
  SequenceFilter f;
  f.count_decode_error(DecodeError::WrongSize);
  f.count_decode_error(DecodeError::BadMagic);
  f.count_decode_error(DecodeError::BadMac);
  f.count_decode_error(DecodeError::BadValue);
  f.count_decode_error(DecodeError::BadVersion);
  f.count_decode_error(DecodeError::WrongType);
  f.count_decode_error(DecodeError::WrongType);
  f.count_decode_error(DecodeError::Ok);  // not an error: nothing counted
  const LinkCounters& c = f.counters();
  EXPECT_EQ(c.corrupt, 3u);
  EXPECT_EQ(c.unauthenticated, 1u);
  EXPECT_EQ(c.bad_version, 1u);
  EXPECT_EQ(c.wrong_type, 2u);
  EXPECT_EQ(c.received, 7u);
  EXPECT_FALSE(f.any_accepted());  // errors never touch the sequence state
}

TEST(LinkFilter, CountersAddUpToReceived) {
  // A random mixture of fresh, repeated, old, late and undecodable datagrams.
  std::mt19937_64 rng(7);
  SequenceFilter f(5 * kMs);
  std::uint32_t next = 0xFFFFFF00u;  // crosses the wrap
  std::uint64_t by_verdict[10] = {};
  std::uint64_t errors = 0;
  for (int i = 0; i < 20000; ++i) {
    const int what = static_cast<int>(rng() % 10);
    const std::int64_t t = static_cast<std::int64_t>(i) * kMs;
    if (what == 0) {
      f.count_decode_error(static_cast<DecodeError>(1 + rng() % 6));
      ++errors;
      continue;
    }
    std::uint32_t seq = what < 6 ? next++ : next - static_cast<std::uint32_t>(rng() % 100);
    const std::int64_t transit = (rng() % 8 == 0) ? static_cast<std::int64_t>(rng() % (20 * kMs)) : kMs / 10;
    ++by_verdict[static_cast<int>(f.check(seq, t, t + transit))];
  }
  const LinkCounters& c = f.counters();
  EXPECT_EQ(c.received, 20000u);
  EXPECT_EQ(verdict_sum(c), c.received);
  EXPECT_EQ(c.accepted, by_verdict[static_cast<int>(Verdict::Accepted)]);
  EXPECT_EQ(c.duplicate, by_verdict[static_cast<int>(Verdict::Duplicate)]);
  EXPECT_EQ(c.reordered, by_verdict[static_cast<int>(Verdict::Reordered)]);
  EXPECT_EQ(c.late, by_verdict[static_cast<int>(Verdict::Late)]);
  EXPECT_EQ(c.corrupt + c.bad_version + c.wrong_type + c.unauthenticated, errors);
  // Each kind actually occurred.
  EXPECT_GT(c.accepted, 0u);
  EXPECT_GT(c.duplicate, 0u);
  EXPECT_GT(c.reordered, 0u);
  EXPECT_GT(c.late, 0u);
}

TEST(LinkFilter, ResetForgetsEverything) {
  SequenceFilter f(kMs);
  EXPECT_EQ(f.check(100, 0, 0), Verdict::Accepted);
  f.count_decode_error(DecodeError::BadMac);
  f.reset();
  EXPECT_FALSE(f.any_accepted());
  EXPECT_EQ(f.counters().received, 0u);
  EXPECT_EQ(f.counters().unauthenticated, 0u);
  // A restarted sender's low sequence numbers and new clock offset are accepted afresh.
  EXPECT_EQ(f.check(1, 0, 3'000 * kMs), Verdict::Accepted);
  EXPECT_EQ(f.check(2, kMs, 3'001 * kMs), Verdict::Accepted);
}

TEST(LinkFilter, VerdictNamesAreDistinct) {
  std::set<std::string> names;
  for (Verdict v : {Verdict::Accepted, Verdict::Corrupt, Verdict::BadVersion, Verdict::WrongType, Verdict::Duplicate,
                    Verdict::Reordered, Verdict::Late, Verdict::Unauthenticated, Verdict::SeqJump, Verdict::OffClock})
    names.insert(verdict_name(v));
  EXPECT_EQ(names.size(), 10u);
}
