// Seeded fuzzing of everything a datagram from the network meets before it can act:
// decode (size, magic, version, type), the MAC check, the link filter and the camera's
// frame reassembly. Cases: valid datagrams; random bit flips, truncation, extension and
// random bytes (must never decode: the MAC or an earlier check catches them); another
// key; version 1; and semantic mutations with the MAC made right again (the case of a
// key holder gone wrong: must decode only into valid values). Invariants: every accepted
// datagram is valid, the filter never accepts a sequence number that is not newer, its
// counters add up, the reassembler's memory never changes and it completes only frames
// within its limits -- and a true frame interleaved with hostile chunks comes out bit-exact.
//
// 10^5 cases by default (about a second); more, or another seed, from the environment:
//   VGRASP_FUZZ_CASES=1000000 VGRASP_FUZZ_SEED=7 build/cpp/vgrasp_tests --gtest_filter='WireFuzz.*'
// (under ASan and UBSan: the same in build/asan, see scripts/test.sh).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include "driver/camera_link.h"
#include "driver/link.h"
#include "driver/protocol.h"

using namespace vgrasp;
using namespace vgrasp::wire;

namespace {

std::uint64_t env_u64(const char* name, std::uint64_t fallback) {
  const char* v = std::getenv(name);
  if (v == nullptr || *v == '\0') return fallback;
  return std::strtoull(v, nullptr, 10);
}

MacKey key_from(std::uint64_t seed) {
  crypto_init();
  MacKey k;
  std::mt19937_64 r(seed);
  for (auto& b : k.bytes) b = static_cast<std::uint8_t>(r());
  return k;
}

struct Fuzzer {
  std::mt19937_64 rng;
  MacKey key, other;
  explicit Fuzzer(std::uint64_t seed) : rng(seed), key(key_from(seed ^ 0xABCDEF)), other(key_from(seed ^ 0x123457)) {}

  std::uint64_t u(std::uint64_t n) { return n == 0 ? 0 : rng() % n; }
  double any_double() {
    switch (u(6)) {
      case 0:
        return std::numeric_limits<double>::quiet_NaN();
      case 1:
        return u(2) ? std::numeric_limits<double>::infinity() : -std::numeric_limits<double>::infinity();
      case 2: {
        const std::uint64_t bits = rng();
        double d;
        std::memcpy(&d, &bits, 8);
        return d;
      }
      default:
        return std::uniform_real_distribution<double>(-10, 10)(rng);
    }
  }
  Header header() {
    Header h;
    h.seq = static_cast<std::uint32_t>(rng());
    h.stamp_ns = static_cast<std::int64_t>(rng());
    return h;
  }
};

bool finite_state(const State& s) {
  for (double v : s.joints)
    if (!std::isfinite(v)) return false;
  for (double v : s.touch_n)
    if (!std::isfinite(v)) return false;
  return std::isfinite(s.lift_mm);
}

bool valid_command(const Command& c) {
  for (double v : c.joints)
    if (!std::isfinite(v)) return false;
  return std::isfinite(c.lift_mm) && (c.mode == Mode::Run || c.mode == Mode::Hold || c.mode == Mode::Open);
}

bool valid_chunk(const FrameChunkHeader& c, std::size_t n) {
  const std::uint64_t px = static_cast<std::uint64_t>(c.width) * c.height;
  return c.width > 0 && c.height > 0 && c.chunk_count > 0 && c.chunk_index < c.chunk_count && c.length > 0 &&
         static_cast<std::uint64_t>(c.offset) + c.length <= px && kChunkHeaderBytes + c.length + kMacBytes == n;
}

/// Damages bytes without re-MACing: flips, truncation, extension or random bytes (always
/// a change: flips that cancel out are flipped again).
void damage(Fuzzer& f, std::vector<std::uint8_t>& b) {
  const std::vector<std::uint8_t> before = b;
  switch (f.u(4)) {
    case 0: {
      const int flips = 1 + static_cast<int>(f.u(8));
      for (int i = 0; i < flips; ++i) {
        const std::size_t bit = f.u(b.size() * 8);
        b[bit / 8] = static_cast<std::uint8_t>(b[bit / 8] ^ (1u << (bit % 8)));
      }
      break;
    }
    case 1:
      b.resize(f.u(b.size()));
      break;
    case 2:
      b.resize(b.size() + 1 + f.u(64), static_cast<std::uint8_t>(f.rng()));
      break;
    default: {
      b.resize(f.u(kChunkMaxBytes + 32));
      for (auto& x : b) x = static_cast<std::uint8_t>(f.rng());
      if (b.size() >= 4 && f.u(2)) {  // our magic and version, to get past the first checks
        b[0] = 'V';
        b[1] = 'G';
        b[2] = kVersion;
        b[3] = static_cast<std::uint8_t>(1 + f.u(6));
      }
    }
  }
  if (b == before) b.push_back(0);
}

/// Re-MACs after a deliberate change.
void remac(std::vector<std::uint8_t>& b, const MacKey& key) {
  if (b.size() >= kMacBytes) mac(key, b.data(), b.size() - kMacBytes, b.data() + b.size() - kMacBytes);
}

}  // namespace

TEST(WireFuzz, DecodeMacFilterAndReassemblyHoldTheirInvariants) {
  const std::uint64_t cases = env_u64("VGRASP_FUZZ_CASES", 100000);
  const std::uint64_t seed = env_u64("VGRASP_FUZZ_SEED", 1);
  Fuzzer f(seed);
  SequenceFilter filter(10'000'000);
  std::uint32_t next_seq = static_cast<std::uint32_t>(f.rng());
  bool have_newest = false;
  std::uint32_t newest = 0;
  std::int64_t now = 1'000'000'000;
  FrameAssembler assembler(64, 48);
  const std::size_t capacity = assembler.capacity_bytes();
  std::uint64_t accepted_states = 0, damaged_decoded = 0, chunks_taken = 0, frames_completed = 0;
  std::vector<std::uint8_t> b;
  std::vector<std::uint8_t> payload(kChunkPayloadMax);

  for (std::uint64_t i = 0; i < cases; ++i) {
    const int kind = static_cast<int>(f.u(4));      // state, command, request+hello, chunk
    const int mutation = static_cast<int>(f.u(6));  // 0 valid, 1 damaged, 2 other key, 3 v1, 4-5 semantic + re-MAC
    now += 1 + static_cast<std::int64_t>(f.u(2'000'000));
    b.assign(kChunkMaxBytes, 0);
    if (kind == 0) {
      State s;
      s.h = f.header();
      if (f.u(4) != 0) s.h.seq = next_seq++;  // mostly a sender's sequence; else any number
      if (f.u(4) != 0) s.h.stamp_ns = now - 50'000 - static_cast<std::int64_t>(f.u(20'000'000));
      for (auto& v : s.joints) v = mutation >= 4 ? f.any_double() : 0.25;
      for (auto& v : s.touch_n) v = mutation >= 4 ? f.any_double() : 1.0;
      s.lift_mm = mutation >= 4 ? f.any_double() : 3.0;
      b.resize(encode(s, mutation == 2 ? f.other : f.key, b.data()));
      if (mutation == 1) damage(f, b);
      if (mutation == 3) b[2] = 1;
      State out;
      const DecodeError e = decode(b.data(), b.size(), f.key, out);
      if (mutation == 0) {
        ASSERT_EQ(e, DecodeError::Ok);
      }
      if (mutation == 1 || mutation == 2 || mutation == 3) {
        if (e == DecodeError::Ok) ++damaged_decoded;
        continue;
      }
      if (e != DecodeError::Ok) {
        filter.count_decode_error(e);
        continue;
      }
      ASSERT_TRUE(finite_state(out)) << "case " << i;
      const Verdict v = filter.check(out.h.seq, out.h.stamp_ns, now);
      if (v == Verdict::Accepted) {
        if (have_newest) {
          ASSERT_GT(static_cast<std::int32_t>(out.h.seq - newest), 0) << "case " << i;
        }
        newest = out.h.seq;
        have_newest = true;
        ++accepted_states;
        ASSERT_GE(filter.age_ns(out.h.stamp_ns, now), 0);
      }
      // A replay of what was just accepted changes nothing.
      if (v == Verdict::Accepted && f.u(4) == 0) {
        ASSERT_EQ(filter.check(out.h.seq, out.h.stamp_ns, now), Verdict::Duplicate);
        ASSERT_EQ(filter.newest_seq(), newest);
      }
    } else if (kind == 1) {
      Command c;
      c.h = f.header();
      c.mode = mutation >= 4 ? static_cast<Mode>(f.u(256)) : Mode::Run;
      for (auto& v : c.joints) v = mutation >= 4 ? f.any_double() : 0.1;
      c.lift_mm = mutation >= 4 ? f.any_double() : 0;
      b.resize(encode(c, mutation == 2 ? f.other : f.key, b.data()));
      if (mutation >= 4 && f.u(2)) {  // raw mode byte, reserved bytes, then the MAC made right
        b[16] = static_cast<std::uint8_t>(f.rng());
        b[17] = static_cast<std::uint8_t>(f.rng());
        remac(b, f.key);
      }
      if (mutation == 1) damage(f, b);
      if (mutation == 3) b[2] = 1;
      Command out;
      const DecodeError e = decode(b.data(), b.size(), f.key, out);
      if (mutation == 0) {
        ASSERT_EQ(e, DecodeError::Ok);
      }
      if (mutation >= 1 && mutation <= 3) {
        if (e == DecodeError::Ok) ++damaged_decoded;
        continue;
      }
      if (e == DecodeError::Ok) {
        ASSERT_TRUE(valid_command(out)) << "case " << i;
      }
    } else if (kind == 2) {
      if (f.u(2)) {
        FrameRequest r;
        r.h = f.header();
        r.request_id = mutation >= 4 ? static_cast<std::uint32_t>(f.u(3)) : 1 + static_cast<std::uint32_t>(f.u(100));
        b.resize(encode(r, mutation == 2 ? f.other : f.key, b.data()));
        if (mutation == 1) damage(f, b);
        if (mutation == 3) b[2] = 1;
        FrameRequest out;
        const DecodeError e = decode(b.data(), b.size(), f.key, out);
        if (mutation == 0) {
          ASSERT_EQ(e, DecodeError::Ok);
        }
        if (mutation >= 1 && mutation <= 3 && e == DecodeError::Ok) ++damaged_decoded;
        if (e == DecodeError::Ok) {
          ASSERT_NE(out.request_id, 0u);
        }
      } else {
        Hello h;
        h.h = f.header();
        random_nonce(h.client_nonce);
        b.resize(encode(h, mutation == 2 ? f.other : f.key, b.data()));
        if (mutation == 1) damage(f, b);
        if (mutation == 3) b[2] = 1;
        Hello out;
        const DecodeError e = decode(b.data(), b.size(), f.key, out);
        if (mutation == 0) {
          ASSERT_EQ(e, DecodeError::Ok);
        }
        if (mutation >= 1 && mutation <= 3 && e == DecodeError::Ok) ++damaged_decoded;
        HelloAck ack;  // a Hello is never taken for its answer
        ASSERT_NE(decode(b.data(), b.size(), f.key, ack), DecodeError::Ok);
      }
    } else {
      // A chunk for the reassembler: small frames near the limits, hostile geometry when
      // semantic (the MAC is right, as from a key holder gone wrong).
      FrameChunkHeader ch;
      ch.h = f.header();
      ch.request_id = 1 + static_cast<std::uint32_t>(f.u(3));
      ch.frame_id = static_cast<std::uint32_t>(f.u(3));
      ch.width = static_cast<std::uint16_t>(mutation >= 4 ? f.u(70000) : 1 + f.u(64));
      ch.height = static_cast<std::uint16_t>(mutation >= 4 ? f.u(70000) : 1 + f.u(48));
      const std::uint64_t total = static_cast<std::uint64_t>(ch.width) * ch.height;
      const std::uint64_t count = total == 0 ? 1 : (total + kChunkPayloadMax - 1) / kChunkPayloadMax;
      ch.chunk_count = static_cast<std::uint16_t>(mutation >= 4 && f.u(2) ? f.u(70000) : count);
      ch.chunk_index = static_cast<std::uint16_t>(f.u(ch.chunk_count == 0 ? 1 : ch.chunk_count));
      ch.offset = static_cast<std::uint32_t>(mutation >= 4 && f.u(2) ? f.rng() : ch.chunk_index * kChunkPayloadMax);
      const std::uint64_t rest = total > ch.offset ? total - ch.offset : 1;
      ch.length = static_cast<std::uint32_t>(mutation >= 4 && f.u(2) ? 1 + f.u(kChunkPayloadMax)
                                                                     : std::min<std::uint64_t>(kChunkPayloadMax, rest));
      if (ch.length == 0 || ch.length > kChunkPayloadMax) ch.length = 1;
      for (std::uint32_t k = 0; k < ch.length; ++k) payload[k] = static_cast<std::uint8_t>(f.rng());
      b.resize(encode(ch, payload.data(), mutation == 2 ? f.other : f.key, b.data()));
      if (mutation == 1) damage(f, b);
      if (mutation == 3) b[2] = 1;
      FrameChunkHeader out;
      const std::uint8_t* p = nullptr;
      const DecodeError e = decode(b.data(), b.size(), f.key, out, p);
      if (mutation >= 1 && mutation <= 3) {
        if (e == DecodeError::Ok) ++damaged_decoded;
        continue;
      }
      if (e != DecodeError::Ok) continue;
      ASSERT_TRUE(valid_chunk(out, b.size())) << "case " << i;
      ASSERT_EQ(p, b.data() + kChunkHeaderBytes);
      if (f.u(50) == 0) assembler.begin(1 + static_cast<std::uint32_t>(f.u(3)));
      const FrameAssembler::Offer o = assembler.offer(out, p);
      if (o == FrameAssembler::Offer::Taken || o == FrameAssembler::Offer::Complete) ++chunks_taken;
      if (o == FrameAssembler::Offer::Complete) {
        ++frames_completed;
        ASSERT_LE(assembler.width(), 64);
        ASSERT_LE(assembler.height(), 48);
        ASSERT_GT(assembler.width() * assembler.height(), 0);
      }
      ASSERT_EQ(assembler.capacity_bytes(), capacity) << "case " << i;
    }
  }
  const LinkCounters& c = filter.counters();
  EXPECT_EQ(c.received, c.accepted + c.corrupt + c.bad_version + c.wrong_type + c.duplicate + c.reordered + c.late +
                            c.unauthenticated + c.seq_jump + c.off_clock);
  EXPECT_EQ(damaged_decoded, 0u);           // nothing damaged, foreign-keyed or of version 1 ever decoded
  EXPECT_GT(accepted_states, cases / 200);  // the filter's accepting path ran (most stamps are off)
  EXPECT_GT(c.seq_jump + c.reordered, 0u);
  EXPECT_GT(chunks_taken, 0u);
  EXPECT_GT(frames_completed, 0u);
  std::printf("[          ] %llu cases (seed %llu): %llu states accepted, %llu chunks taken, %llu frames\n",
              static_cast<unsigned long long>(cases), static_cast<unsigned long long>(seed),
              static_cast<unsigned long long>(accepted_states), static_cast<unsigned long long>(chunks_taken),
              static_cast<unsigned long long>(frames_completed));
}

TEST(WireFuzz, ATrueFrameAmongHostileChunksComesOutBitExact) {
  Fuzzer f(env_u64("VGRASP_FUZZ_SEED", 1) + 99);
  const std::uint64_t rounds = std::max<std::uint64_t>(env_u64("VGRASP_FUZZ_CASES", 100000) / 500, 20);
  FrameAssembler assembler(320, 240);
  const std::size_t capacity = assembler.capacity_bytes();
  std::vector<std::uint8_t> frame, buf(kChunkMaxBytes), junk(kChunkPayloadMax);
  for (std::uint64_t r = 0; r < rounds; ++r) {
    const int w = 1 + static_cast<int>(f.u(320)), h = 1 + static_cast<int>(f.u(240));
    const std::uint64_t total = static_cast<std::uint64_t>(w) * h;
    frame.resize(total);
    for (auto& x : frame) x = static_cast<std::uint8_t>(f.rng());
    const auto count = static_cast<std::uint16_t>((total + kChunkPayloadMax - 1) / kChunkPayloadMax);
    std::vector<std::uint16_t> order(count);
    for (std::uint16_t k = 0; k < count; ++k) order[k] = k;
    std::shuffle(order.begin(), order.end(), f.rng);
    const auto id = static_cast<std::uint32_t>(r + 1);
    assembler.begin(id);
    FrameAssembler::Offer last = FrameAssembler::Offer::Taken;
    for (std::uint16_t k : order) {
      // Hostile chunks first: overlapping, oversized, of another request, duplicates.
      for (int j = 0; j < 3; ++j) {
        FrameChunkHeader bad;
        bad.request_id = f.u(3) ? id : id + 1;
        bad.width = static_cast<std::uint16_t>(f.u(2) ? w : 1 + f.u(65535));
        bad.height = static_cast<std::uint16_t>(f.u(2) ? h : 1 + f.u(65535));
        bad.chunk_count = count;
        bad.chunk_index = k;
        bad.offset = static_cast<std::uint32_t>(k * kChunkPayloadMax + 1 + f.u(100));
        bad.length = 1 + static_cast<std::uint32_t>(f.u(100));
        for (std::uint32_t q = 0; q < bad.length; ++q) junk[q] = static_cast<std::uint8_t>(f.rng());
        FrameChunkHeader d;
        const std::uint8_t* p = nullptr;
        const std::size_t n = encode(bad, junk.data(), f.key, buf.data());
        if (decode(buf.data(), n, f.key, d, p) == DecodeError::Ok) {
          const FrameAssembler::Offer o = assembler.offer(d, p);
          ASSERT_NE(o, FrameAssembler::Offer::Complete);
          ASSERT_NE(o, FrameAssembler::Offer::Taken) << "an overlapping or foreign chunk was taken";
        }
      }
      FrameChunkHeader ch;
      ch.request_id = id;
      ch.frame_id = 7;
      ch.width = static_cast<std::uint16_t>(w);
      ch.height = static_cast<std::uint16_t>(h);
      ch.chunk_count = count;
      ch.chunk_index = k;
      ch.offset = static_cast<std::uint32_t>(k * kChunkPayloadMax);
      ch.length = static_cast<std::uint32_t>(std::min<std::uint64_t>(kChunkPayloadMax, total - ch.offset));
      FrameChunkHeader d;
      const std::uint8_t* p = nullptr;
      const std::size_t n = encode(ch, frame.data() + ch.offset, f.key, buf.data());
      ASSERT_EQ(decode(buf.data(), n, f.key, d, p), DecodeError::Ok);
      last = assembler.offer(d, p);
      ASSERT_EQ(assembler.offer(d, p), FrameAssembler::Offer::Duplicate);
    }
    ASSERT_EQ(last, FrameAssembler::Offer::Complete);
    ASSERT_EQ(assembler.width(), w);
    ASSERT_EQ(assembler.height(), h);
    ASSERT_EQ(std::memcmp(assembler.pixels(), frame.data(), total), 0) << "round " << r;
    ASSERT_EQ(assembler.capacity_bytes(), capacity);
  }
}
