// Fault injection over loopback, seen by a receiver that decodes and filters like the
// driver does: loss at about its rate, duplicates, reordering and corruption counted by
// the filter as exactly what the link did, delays released by flush at their due time,
// the hold-back bound, determinism for a seed, and the rates' validation.
#include <arpa/inet.h>
#include <gtest/gtest.h>

#include <array>
#include <bitset>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "core/errors.h"
#include "driver/fault.h"
#include "driver/link.h"
#include "driver/protocol.h"
#include "driver/udp.h"

using namespace vgrasp;
using namespace vgrasp::wire;

namespace {

constexpr std::int64_t kMs = 1'000'000;
const MacKey kKey = [] {
  crypto_init();
  MacKey k;
  k.bytes[0] = 9;
  return k;
}();

/// A sender and a receiver on loopback; the receiver decodes states and filters them.
struct Rig {
  UdpSocket rx, tx;
  sockaddr_in to{};
  SequenceFilter filter;
  std::vector<std::uint32_t> accepted_seqs;
  std::vector<std::uint32_t> arrivals;  ///< every decoded datagram's seq, in arrival order
  std::array<std::uint8_t, kChunkMaxBytes + 1> buf{};
  std::uint32_t next_seq = 1;

  Rig() {
    rx.bind("127.0.0.1", 0);
    rx.set_receive_buffer(4 << 20);
    to.sin_family = AF_INET;
    to.sin_port = htons(static_cast<std::uint16_t>(rx.local_port()));
    to.sin_addr.s_addr = htonl(0x7F000001u);
  }

  /// Encodes the next state into `out`.
  std::size_t next_state(std::uint8_t* out, std::int64_t now_ns) {
    State s;
    s.h.seq = next_seq++;
    s.h.stamp_ns = now_ns;
    s.joints[0] = 0.5;
    return encode(s, kKey, out);
  }

  /// Reads what is pending; with `wait_ns`, waits that long for stragglers first.
  int drain(std::int64_t wait_ns = 0) {
    int n = 0;
    for (;;) {
      const long got = rx.receive(buf.data(), buf.size());
      if (got < 0) {
        if (wait_ns > 0 && rx.wait_readable(wait_ns)) continue;
        return n;
      }
      ++n;
      State s;
      const DecodeError e = decode(buf.data(), static_cast<std::size_t>(got), kKey, s);
      if (e != DecodeError::Ok) {
        filter.count_decode_error(e);
        continue;
      }
      arrivals.push_back(s.h.seq);
      if (filter.check(s.h.seq, s.h.stamp_ns, s.h.stamp_ns) == Verdict::Accepted) accepted_seqs.push_back(s.h.seq);
    }
  }

  /// Offers `count` states through `link`, reading as it goes; returns the datagrams read.
  int run(FaultyLink& link, int count) {
    int got = 0;
    std::array<std::uint8_t, kStateBytes> out{};
    for (int i = 0; i < count; ++i) {
      const std::size_t n = next_state(out.data(), i * kMs);
      link.send_to(out.data(), n, to, i * kMs);
      got += drain();
    }
    return got + drain(20 * kMs);
  }
};

std::uint64_t verdict_sum(const LinkCounters& c) {
  return c.accepted + c.corrupt + c.bad_version + c.wrong_type + c.duplicate + c.reordered + c.late +
         c.unauthenticated + c.seq_jump + c.off_clock;
}

}  // namespace

TEST(FaultyLink, NoFaultsPassesEverything) {
  Rig r;
  FaultyLink link(r.tx, FaultRates{}, 1);
  EXPECT_EQ(r.run(link, 200), 200);
  EXPECT_EQ(r.filter.counters().accepted, 200u);
  EXPECT_EQ(link.counters().offered, 200u);
  EXPECT_EQ(link.counters().sent, 200u);
}

TEST(FaultyLink, LossDropsAboutItsShare) {
  Rig r;
  FaultRates rates;
  rates.loss = 0.3;
  FaultyLink link(r.tx, rates, 11);
  const int n = 2000;
  const int got = r.run(link, n);
  const FaultCounters& c = link.counters();
  EXPECT_EQ(c.offered, static_cast<std::uint64_t>(n));
  EXPECT_EQ(c.dropped + c.sent, c.offered);
  EXPECT_EQ(static_cast<std::uint64_t>(got), c.sent);  // loopback loses nothing of its own
  EXPECT_EQ(r.filter.counters().accepted, c.sent);     // a gap is no reason to refuse what comes
  const double share = static_cast<double>(c.dropped) / n;
  EXPECT_GT(share, 0.26);  // 2000 draws: sigma about 0.01
  EXPECT_LT(share, 0.34);
}

TEST(FaultyLink, DeterministicForASeed) {
  FaultRates rates;
  rates.loss = 0.2;
  rates.duplicate = 0.1;
  rates.reorder = 0.1;
  rates.corrupt = 0.05;
  std::vector<std::uint32_t> seqs[3];
  LinkCounters counts[3];
  const std::uint64_t seeds[3] = {5, 5, 6};
  for (int k = 0; k < 3; ++k) {
    Rig r;
    FaultyLink link(r.tx, rates, seeds[k]);
    r.run(link, 300);
    seqs[k] = r.accepted_seqs;
    counts[k] = r.filter.counters();
  }
  EXPECT_EQ(seqs[0], seqs[1]);
  EXPECT_EQ(counts[0].duplicate, counts[1].duplicate);
  EXPECT_EQ(counts[0].reordered, counts[1].reordered);
  EXPECT_EQ(counts[0].corrupt, counts[1].corrupt);
  EXPECT_NE(seqs[0], seqs[2]);
}

TEST(FaultyLink, DuplicatesAreCountedByTheFilter) {
  Rig r;
  FaultRates rates;
  rates.duplicate = 0.25;
  FaultyLink link(r.tx, rates, 3);
  const int got = r.run(link, 400);
  const FaultCounters& c = link.counters();
  EXPECT_GT(c.duplicated, 60u);
  EXPECT_EQ(c.sent, c.offered + c.duplicated);
  EXPECT_EQ(static_cast<std::uint64_t>(got), c.sent);
  EXPECT_EQ(r.filter.counters().duplicate, c.duplicated);
  EXPECT_EQ(r.filter.counters().accepted, 400u);
}

TEST(FaultyLink, ReorderedAreCountedByTheFilter) {
  Rig r;
  FaultRates rates;
  rates.reorder = 0.2;
  FaultyLink link(r.tx, rates, 4);
  r.run(link, 400);
  // Offer more until nothing is held back any more (the last one went straight out, and
  // every held one right after it).
  std::array<std::uint8_t, kStateBytes> out{};
  while (link.counters().sent < link.counters().offered) {
    const std::size_t n = r.next_state(out.data(), 0);
    link.send_to(out.data(), n, r.to, 0);
  }
  r.drain(20 * kMs);
  const FaultCounters& c = link.counters();
  EXPECT_GT(c.reordered, 50u);
  EXPECT_EQ(r.filter.counters().reordered, c.reordered);
  EXPECT_EQ(r.filter.counters().accepted, c.offered - c.reordered);
  EXPECT_EQ(r.filter.counters().duplicate, 0u);
}

TEST(FaultyLink, CorruptionIsCaughtAndCounted) {
  Rig r;
  FaultRates rates;
  rates.corrupt = 0.2;
  FaultyLink link(r.tx, rates, 5);
  const int got = r.run(link, 500);
  const FaultCounters& c = link.counters();
  const LinkCounters& f = r.filter.counters();
  EXPECT_GT(c.corrupted, 60u);
  EXPECT_EQ(static_cast<std::uint64_t>(got), c.offered);
  // A flipped bit in the version or type byte shows as such (those are checked before the CRC).
  EXPECT_EQ(f.corrupt + f.unauthenticated + f.bad_version + f.wrong_type, c.corrupted);
  EXPECT_GE(f.unauthenticated, c.corrupted * 9 / 10);  // a flipped bit past the type byte fails the MAC
  EXPECT_EQ(f.accepted, c.offered - c.corrupted);
  EXPECT_EQ(verdict_sum(f), f.received);
}

TEST(FaultyLink, DelayedDatagramsLeaveAtTheirDueTime) {
  Rig r;
  FaultRates rates;
  rates.delay = 1.0;
  rates.delay_ms = 10;
  FaultyLink link(r.tx, rates, 6);
  std::array<std::uint8_t, kStateBytes> out{};
  link.send_to(out.data(), r.next_state(out.data(), 0), r.to, 0);          // seq 1, due at 10 ms
  link.send_to(out.data(), r.next_state(out.data(), kMs), r.to, 1 * kMs);  // seq 2, due at 11 ms
  EXPECT_EQ(r.drain(5 * kMs), 0);
  link.flush(9'999'999);
  EXPECT_EQ(r.drain(5 * kMs), 0);
  link.flush(10 * kMs);
  EXPECT_EQ(r.drain(20 * kMs), 1);
  EXPECT_EQ(r.accepted_seqs, std::vector<std::uint32_t>({1}));
  link.flush(12 * kMs);
  EXPECT_EQ(r.drain(20 * kMs), 1);
  EXPECT_EQ(r.accepted_seqs, std::vector<std::uint32_t>({1, 2}));
  EXPECT_EQ(link.counters().delayed, 2u);
  EXPECT_EQ(link.counters().sent, 2u);
}

TEST(FaultyLink, DelayedDatagramsOvertakenByLaterOnesAreReordered) {
  Rig r;
  FaultRates rates;
  rates.delay = 1.0;
  rates.delay_ms = 3;
  FaultyLink link(r.tx, rates, 7);
  std::array<std::uint8_t, kStateBytes> out{};
  link.send_to(out.data(), r.next_state(out.data(), 0), r.to, 0);  // seq 1: due at 3 ms
  FaultyLink plain(r.tx, FaultRates{}, 7);
  plain.send_to(out.data(), r.next_state(out.data(), kMs), r.to, kMs);  // seq 2 at once
  link.flush(3 * kMs);
  r.drain(20 * kMs);
  EXPECT_EQ(r.accepted_seqs, std::vector<std::uint32_t>({2}));
  EXPECT_EQ(r.filter.counters().reordered, 1u);
}

TEST(FaultyLink, AReorderedDatagramGoesRightAfterTheNextOne) {
  Rig r;
  FaultRates rates;
  rates.reorder = 0.4;
  FaultyLink link(r.tx, rates, 8);
  r.run(link, 200);
  std::array<std::uint8_t, kStateBytes> out{};
  while (link.counters().sent < link.counters().offered) link.send_to(out.data(), r.next_state(out.data(), 0), r.to, 0);
  r.drain(20 * kMs);
  const std::vector<std::uint32_t>& a = r.arrivals;
  ASSERT_EQ(a.size(), link.counters().offered);
  // Arrivals come in blocks: one datagram that went straight out, then -- in their own
  // order -- every datagram held since the previous such one.
  std::uint32_t last_direct = 0;
  std::size_t i = 0;
  int blocks_with_held = 0;
  while (i < a.size()) {
    const std::uint32_t d = a[i++];
    ASSERT_GT(d, last_direct) << "arrival " << i - 1;
    for (std::uint32_t held = last_direct + 1; held < d; ++held, ++i) {
      ASSERT_LT(i, a.size());
      ASSERT_EQ(a[i], held) << "arrival " << i;
    }
    blocks_with_held += d > last_direct + 1 ? 1 : 0;
    last_direct = d;
  }
  EXPECT_GT(blocks_with_held, 20);
  EXPECT_EQ(r.filter.counters().reordered, link.counters().reordered);
}

TEST(FaultyLink, HoldingIsBounded) {
  Rig r;
  FaultRates rates;
  rates.delay = 1.0;
  rates.delay_ms = 1000;
  auto link = std::make_unique<FaultyLink>(r.tx, rates, 9);
  std::array<std::uint8_t, kStateBytes> out{};
  const int n = static_cast<int>(FaultyLink::kMaxHeld) + 6;
  for (int i = 0; i < n; ++i) link->send_to(out.data(), r.next_state(out.data(), 0), r.to, 0);
  EXPECT_EQ(link->counters().delayed, static_cast<std::uint64_t>(n));
  EXPECT_EQ(link->counters().sent, 6u);  // no room to hold these: sent at once
  EXPECT_EQ(r.drain(20 * kMs), 6);
  link->flush(1000 * kMs);
  EXPECT_EQ(r.drain(20 * kMs), static_cast<int>(FaultyLink::kMaxHeld));
  EXPECT_EQ(link->counters().sent, static_cast<std::uint64_t>(n));
}

TEST(FaultyLink, FilterReceivedAppliesLossAndCorruption) {
  UdpSocket unused;
  std::array<std::uint8_t, kStateBytes> good{};
  State s;
  encode(s, kKey, good.data());

  FaultRates lose_all;
  lose_all.loss = 1.0;
  FaultyLink lossy(unused, lose_all, 1);
  std::array<std::uint8_t, kStateBytes> b = good;
  EXPECT_FALSE(lossy.filter_received(b.data(), b.size()));
  EXPECT_EQ(lossy.counters().dropped, 1u);

  FaultRates flip_all;
  flip_all.corrupt = 1.0;
  FaultyLink flipper(unused, flip_all, 2);
  for (int i = 0; i < 50; ++i) {
    b = good;
    ASSERT_TRUE(flipper.filter_received(b.data(), b.size()));
    int bits = 0;
    for (std::size_t k = 0; k < b.size(); ++k) bits += static_cast<int>(std::bitset<8>(b[k] ^ good[k]).count());
    EXPECT_EQ(bits, 1);
    State back;
    EXPECT_NE(decode(b.data(), b.size(), kKey, back), DecodeError::Ok);
  }
  EXPECT_EQ(flipper.counters().corrupted, 50u);

  FaultRates some;
  some.loss = 0.5;
  FaultyLink half(unused, some, 3);
  int kept = 0;
  for (int i = 0; i < 1000; ++i) {
    b = good;
    kept += half.filter_received(b.data(), b.size()) ? 1 : 0;
  }
  EXPECT_GT(kept, 430);
  EXPECT_LT(kept, 570);
}

TEST(FaultyLink, RatesAreValidated) {
  FaultRates r;
  r.loss = 1.5;
  try {
    r.validate();
    FAIL() << "accepted a loss of 1.5";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "faults: loss must be within 0..1, got 1.5");
  }
  const auto refuses = [](FaultRates bad, const std::string& field) {
    try {
      bad.validate();
      ADD_FAILURE() << field << " accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
  };
  FaultRates b;
  b.delay = -0.1;
  refuses(b, "delay");
  b = FaultRates{};
  b.duplicate = std::numeric_limits<double>::quiet_NaN();
  refuses(b, "duplicate");
  b = FaultRates{};
  b.reorder = 2;
  refuses(b, "reorder");
  b = FaultRates{};
  b.corrupt = -1;
  refuses(b, "corrupt");
  b = FaultRates{};
  b.delay_ms = -1;
  refuses(b, "delay_ms");
  EXPECT_NO_THROW(FaultRates{}.validate());
  FaultRates edge;
  edge.loss = 1;
  edge.corrupt = 0;
  edge.delay_ms = 0;
  EXPECT_NO_THROW(edge.validate());
  UdpSocket s;
  EXPECT_THROW(FaultyLink(s, r, 1), InputError);
}
