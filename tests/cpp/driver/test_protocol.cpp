// The wire protocol, version 2: every datagram round-trips bit for bit, lies where
// docs/protocol.md says (its MAC is keyed BLAKE2b-128, recomputed here with libsodium
// directly), and every kind of damage -- size, magic, version (a version-1 datagram
// too), type, any single bit, another key, a non-finite number, an unknown mode, an
// inconsistent chunk -- is recognised.
#include <gtest/gtest.h>
#include <sodium.h>

#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <set>
#include <string>
#include <vector>

#include "driver/protocol.h"

using namespace vgrasp;
using namespace vgrasp::wire;

namespace {

const MacKey kKey = [] {
  crypto_init();
  MacKey k;
  for (std::size_t i = 0; i < k.bytes.size(); ++i) k.bytes[i] = static_cast<std::uint8_t>(i * 29 + 3);
  return k;
}();

/// The documented MAC, computed here without the code under test: BLAKE2b, 16-byte output,
/// keyed with the 32-byte key, over the n bytes.
std::array<std::uint8_t, 16> blake2b_mac(const std::uint8_t* data, std::size_t n, const MacKey& key = kKey) {
  std::array<std::uint8_t, 16> out{};
  crypto_generichash(out.data(), out.size(), data, n, key.bytes.data(), key.bytes.size());
  return out;
}

bool mac_at(const std::uint8_t* buf, std::size_t n) {
  const auto want = blake2b_mac(buf, n - 16);
  return std::memcmp(want.data(), buf + n - 16, 16) == 0;
}

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// Doubles whose bit patterns a careless encoding would not keep.
constexpr double kAwkward[] = {0.0,
                               -0.0,
                               1.0 / 3.0,
                               -2.5e-310 /* subnormal */,
                               4.9406564584124654e-324,
                               1.7976931348623157e308,
                               -1e-300,
                               3.14159265358979323846};

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

std::uint32_t le32(const std::uint8_t* p) {
  return static_cast<std::uint32_t>(p[0]) | static_cast<std::uint32_t>(p[1]) << 8 |
         static_cast<std::uint32_t>(p[2]) << 16 | static_cast<std::uint32_t>(p[3]) << 24;
}

/// Rewrites the MAC after a deliberate change, so that the change, not the MAC, is tested.
void restamp(std::uint8_t* buf, std::size_t n) {
  const auto t = blake2b_mac(buf, n - 16);
  std::memcpy(buf + n - 16, t.data(), 16);
}

State sample_state() {
  State s;
  s.h.seq = 0xA1B2C3D4u;
  s.h.stamp_ns = -1234567890123456789LL;
  s.hand_time_ns = 987654321012345678LL;
  s.status = kStatusRunning | kStatusStepLate;
  s.late_steps = 77;
  s.command_seq = 0xFFFFFFFEu;
  for (std::size_t i = 0; i < 16; ++i) s.joints[i] = kAwkward[i % 8] * (i < 8 ? 1.0 : -1.0);
  for (std::size_t i = 0; i < 4; ++i) s.touch_n[i] = 0.125 * static_cast<double>(i) + 1e-17;
  s.lift_mm = -0.0;
  return s;
}

Command sample_command(Mode mode = Mode::Run) {
  Command c;
  c.h.seq = 42;
  c.h.stamp_ns = 5'000'000'123LL;
  c.mode = mode;
  c.heartbeat = 0xDEADBEEFu;
  for (std::size_t i = 0; i < 16; ++i) c.joints[i] = kAwkward[(i + 3) % 8] + static_cast<double>(i);
  c.lift_mm = 12.75;
  return c;
}

FrameChunkHeader sample_chunk(std::uint32_t length) {
  FrameChunkHeader c;
  c.h.seq = 9;
  c.h.stamp_ns = 111;
  c.request_id = 5;
  c.frame_id = 17;
  c.width = 640;
  c.height = 480;
  c.chunk_index = 3;
  c.chunk_count = 38;
  c.offset = 3 * 8192;
  c.length = length;
  c.hand_time_ns = 222;
  return c;
}

std::vector<std::uint8_t> pattern(std::size_t n) {
  std::vector<std::uint8_t> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = static_cast<std::uint8_t>(i * 131 + 7);
  return v;
}

void expect_same(const State& a, const State& b) {
  EXPECT_EQ(a.h.type, Type::State);
  EXPECT_EQ(a.h.seq, b.h.seq);
  EXPECT_EQ(a.h.stamp_ns, b.h.stamp_ns);
  EXPECT_EQ(a.hand_time_ns, b.hand_time_ns);
  EXPECT_EQ(a.status, b.status);
  EXPECT_EQ(a.late_steps, b.late_steps);
  EXPECT_EQ(a.command_seq, b.command_seq);
  for (std::size_t i = 0; i < 16; ++i) EXPECT_TRUE(same_bits(a.joints[i], b.joints[i])) << "joint " << i;
  for (std::size_t i = 0; i < 4; ++i) EXPECT_TRUE(same_bits(a.touch_n[i], b.touch_n[i])) << "touch " << i;
  EXPECT_TRUE(same_bits(a.lift_mm, b.lift_mm));
}

}  // namespace

// --- round trips and layout ----------------------------------------------------------------

TEST(WireProtocol, MacIsKeyedBlake2b128AndDependsOnTheKey) {
  const std::uint8_t msg[] = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};
  std::uint8_t tag[kMacBytes];
  mac(kKey, msg, sizeof msg, tag);
  const auto want = blake2b_mac(msg, sizeof msg);
  EXPECT_EQ(std::memcmp(tag, want.data(), kMacBytes), 0);
  MacKey other = kKey;
  other.bytes[31] ^= 1;
  std::uint8_t tag2[kMacBytes];
  mac(other, msg, sizeof msg, tag2);
  EXPECT_NE(std::memcmp(tag, tag2, kMacBytes), 0);
  // The insecure key is the all-zero one.
  for (std::uint8_t b : insecure_key().bytes) EXPECT_EQ(b, 0);
}

TEST(WireProtocol, SessionKeyIsKeyedBlake2b256OfLabelAndNonces) {
  Nonce c{}, s{};
  for (std::size_t i = 0; i < c.size(); ++i) {
    c[i] = static_cast<std::uint8_t>(i);
    s[i] = static_cast<std::uint8_t>(0xF0 + i);
  }
  std::vector<std::uint8_t> msg = {'v', 'g', 'r', 'a', 's', 'p', '-', 's', 'e', 's', 's', 'i', 'o', 'n', '-', 'v', '2'};
  msg.insert(msg.end(), c.begin(), c.end());
  msg.insert(msg.end(), s.begin(), s.end());
  std::array<std::uint8_t, 32> want{};
  crypto_generichash(want.data(), 32, msg.data(), msg.size(), kKey.bytes.data(), 32);
  EXPECT_EQ(derive_session_key(kKey, c, s).bytes, want);
  EXPECT_NE(derive_session_key(kKey, s, c).bytes, want);
}

TEST(WireProtocol, HelloAndHelloAckRoundTripAndAreAsLongAsEachOther) {
  Hello h;
  h.h.stamp_ns = 77;
  random_nonce(h.client_nonce);
  std::array<std::uint8_t, kHelloBytes> b{};
  ASSERT_EQ(encode(h, kKey, b.data()), kHelloBytes);
  EXPECT_EQ(b[3], static_cast<std::uint8_t>(Type::Hello));
  EXPECT_TRUE(mac_at(b.data(), b.size()));
  for (std::size_t i = 32; i < 48; ++i) EXPECT_EQ(b[i], 0);
  Hello hb;
  ASSERT_EQ(decode(b.data(), b.size(), kKey, hb), DecodeError::Ok);
  EXPECT_EQ(hb.client_nonce, h.client_nonce);
  EXPECT_EQ(hb.h.stamp_ns, 77);
  HelloAck a;
  a.client_nonce = h.client_nonce;
  random_nonce(a.server_nonce);
  std::array<std::uint8_t, kHelloAckBytes> ab{};
  ASSERT_EQ(encode(a, kKey, ab.data()), kHelloAckBytes);
  EXPECT_EQ(ab[3], static_cast<std::uint8_t>(Type::HelloAck));
  EXPECT_EQ(std::memcmp(&ab[16], a.client_nonce.data(), 16), 0);
  EXPECT_EQ(std::memcmp(&ab[32], a.server_nonce.data(), 16), 0);
  HelloAck back;
  ASSERT_EQ(decode(ab.data(), ab.size(), kKey, back), DecodeError::Ok);
  EXPECT_EQ(back.server_nonce, a.server_nonce);
  // A HelloAck is no Hello (and an answer is never longer than its question).
  EXPECT_EQ(decode(ab.data(), ab.size(), kKey, hb), DecodeError::WrongType);
  EXPECT_LE(kHelloAckBytes, kHelloBytes);
}

TEST(WireProtocol, AnotherKeyIsBadMacForEveryType) {
  MacKey other = kKey;
  other.bytes[0] ^= 0x80;
  std::vector<std::uint8_t> b(kChunkMaxBytes);
  State s;
  encode(sample_state(), other, b.data());
  EXPECT_EQ(decode(b.data(), kStateBytes, kKey, s), DecodeError::BadMac);
  Command c;
  encode(sample_command(), other, b.data());
  EXPECT_EQ(decode(b.data(), kCommandBytes, kKey, c), DecodeError::BadMac);
  FrameRequest r;
  r.request_id = 1;
  encode(r, other, b.data());
  EXPECT_EQ(decode(b.data(), kFrameRequestBytes, kKey, r), DecodeError::BadMac);
  Hello h;
  encode(h, other, b.data());
  EXPECT_EQ(decode(b.data(), kHelloBytes, kKey, h), DecodeError::BadMac);
  const std::vector<std::uint8_t> payload = pattern(100);
  const std::size_t n = encode(sample_chunk(100), payload.data(), other, b.data());
  FrameChunkHeader ch;
  const std::uint8_t* p = nullptr;
  EXPECT_EQ(decode(b.data(), n, kKey, ch, p), DecodeError::BadMac);
}

TEST(WireProtocol, AVersionOneDatagramIsBadVersionNotCorrupt) {
  // Version 1's Command: 164 bytes, version byte 1, a CRC-32 at the end.
  std::vector<std::uint8_t> v1(164, 0);
  v1[0] = 'V';
  v1[1] = 'G';
  v1[2] = 1;
  v1[3] = static_cast<std::uint8_t>(Type::Command);
  v1[16] = 1;
  Command c;
  EXPECT_EQ(decode(v1.data(), v1.size(), kKey, c), DecodeError::BadVersion);
  EXPECT_EQ(peek_version(v1.data(), v1.size()), 1);
  std::vector<std::uint8_t> v1s(212, 0);
  v1s[0] = 'V';
  v1s[1] = 'G';
  v1s[2] = 1;
  v1s[3] = 1;
  State s;
  EXPECT_EQ(decode(v1s.data(), v1s.size(), kKey, s), DecodeError::BadVersion);
}

TEST(WireProtocol, StateRoundTripsBitExact) {
  const State s = sample_state();
  std::array<std::uint8_t, kStateBytes> buf{};
  ASSERT_EQ(encode(s, kKey, buf.data()), kStateBytes);
  State back;
  ASSERT_EQ(decode(buf.data(), buf.size(), kKey, back), DecodeError::Ok);
  expect_same(back, s);
}

TEST(WireProtocol, CommandRoundTripsBitExactInEveryMode) {
  for (Mode m : {Mode::Run, Mode::Hold, Mode::Open}) {
    const Command c = sample_command(m);
    std::array<std::uint8_t, kCommandBytes> buf{};
    ASSERT_EQ(encode(c, kKey, buf.data()), kCommandBytes);
    Command back;
    ASSERT_EQ(decode(buf.data(), buf.size(), kKey, back), DecodeError::Ok);
    EXPECT_EQ(back.h.type, Type::Command);
    EXPECT_EQ(back.h.seq, c.h.seq);
    EXPECT_EQ(back.h.stamp_ns, c.h.stamp_ns);
    EXPECT_EQ(back.mode, m);
    EXPECT_EQ(back.heartbeat, c.heartbeat);
    for (std::size_t i = 0; i < 16; ++i) EXPECT_TRUE(same_bits(back.joints[i], c.joints[i]));
    EXPECT_TRUE(same_bits(back.lift_mm, c.lift_mm));
  }
}

TEST(WireProtocol, FrameRequestRoundTrips) {
  FrameRequest r;
  r.h.seq = 0xFFFFFFFFu;
  r.h.stamp_ns = std::numeric_limits<std::int64_t>::min();
  r.request_id = 0x01020304u;
  std::array<std::uint8_t, kFrameRequestBytes> buf{};
  ASSERT_EQ(encode(r, kKey, buf.data()), kFrameRequestBytes);
  FrameRequest back;
  ASSERT_EQ(decode(buf.data(), buf.size(), kKey, back), DecodeError::Ok);
  EXPECT_EQ(back.h.type, Type::FrameRequest);
  EXPECT_EQ(back.h.seq, r.h.seq);
  EXPECT_EQ(back.h.stamp_ns, r.h.stamp_ns);
  EXPECT_EQ(back.request_id, r.request_id);
  EXPECT_EQ(back.reserved, 0u);
}

TEST(WireProtocol, FrameChunkRoundTripsFromOneByteToFull) {
  for (std::uint32_t length : {1u, 1000u, static_cast<std::uint32_t>(kChunkPayloadMax)}) {
    const FrameChunkHeader c = sample_chunk(length);
    const std::vector<std::uint8_t> payload = pattern(length);
    std::vector<std::uint8_t> buf(kChunkMaxBytes);
    const std::size_t n = encode(c, payload.data(), kKey, buf.data());
    ASSERT_EQ(n, kChunkHeaderBytes + length + kMacBytes);
    FrameChunkHeader back;
    const std::uint8_t* got = nullptr;
    ASSERT_EQ(decode(buf.data(), n, kKey, back, got), DecodeError::Ok);
    EXPECT_EQ(back.h.type, Type::FrameChunk);
    EXPECT_EQ(back.h.seq, c.h.seq);
    EXPECT_EQ(back.h.stamp_ns, c.h.stamp_ns);
    EXPECT_EQ(back.request_id, c.request_id);
    EXPECT_EQ(back.frame_id, c.frame_id);
    EXPECT_EQ(back.width, c.width);
    EXPECT_EQ(back.height, c.height);
    EXPECT_EQ(back.chunk_index, c.chunk_index);
    EXPECT_EQ(back.chunk_count, c.chunk_count);
    EXPECT_EQ(back.offset, c.offset);
    EXPECT_EQ(back.length, length);
    EXPECT_EQ(back.hand_time_ns, c.hand_time_ns);
    ASSERT_EQ(got, buf.data() + kChunkHeaderBytes);
    EXPECT_EQ(std::memcmp(got, payload.data(), length), 0);
  }
}

TEST(WireProtocol, LayoutIsTheDocumentedOne) {
  State s = sample_state();
  s.h.seq = 0x04030201u;
  s.h.stamp_ns = 0x0C0B0A0908070605LL;
  s.joints[0] = 1.0;  // 0x3FF0000000000000
  s.lift_mm = -2.0;   // 0xC000000000000000
  std::array<std::uint8_t, kStateBytes> b{};
  encode(s, kKey, b.data());
  EXPECT_EQ(b[0], 'V');
  EXPECT_EQ(b[1], 'G');
  EXPECT_EQ(b[2], 2);
  EXPECT_EQ(b[3], static_cast<std::uint8_t>(Type::State));
  for (int i = 0; i < 12; ++i) EXPECT_EQ(b[4 + i], i + 1) << "byte " << 4 + i;  // seq, stamp little-endian
  EXPECT_EQ(le32(&b[24]), s.status);
  EXPECT_EQ(le32(&b[28]), s.late_steps);
  EXPECT_EQ(le32(&b[32]), s.command_seq);
  EXPECT_EQ(le32(&b[36]), 0u);
  for (int i = 0; i < 6; ++i) EXPECT_EQ(b[40 + i], 0);
  EXPECT_EQ(b[46], 0xF0);
  EXPECT_EQ(b[47], 0x3F);
  EXPECT_EQ(b[207], 0xC0);
  EXPECT_TRUE(mac_at(b.data(), 224));  // bytes 208..223

  Command c = sample_command(Mode::Open);
  std::array<std::uint8_t, kCommandBytes> cb{};
  encode(c, kKey, cb.data());
  EXPECT_EQ(cb[3], static_cast<std::uint8_t>(Type::Command));
  EXPECT_EQ(cb[16], static_cast<std::uint8_t>(Mode::Open));
  EXPECT_EQ(cb[17] | cb[18] | cb[19], 0);
  EXPECT_EQ(le32(&cb[20]), c.heartbeat);
  EXPECT_TRUE(mac_at(cb.data(), 176));  // bytes 160..175

  FrameRequest r;
  r.request_id = 0xAABBCCDDu;
  std::array<std::uint8_t, kFrameRequestBytes> rb{};
  encode(r, kKey, rb.data());
  EXPECT_EQ(rb[3], static_cast<std::uint8_t>(Type::FrameRequest));
  EXPECT_EQ(le32(&rb[16]), r.request_id);
  EXPECT_TRUE(mac_at(rb.data(), 40));  // bytes 24..39

  const FrameChunkHeader ch = sample_chunk(10);
  const std::vector<std::uint8_t> payload = pattern(10);
  std::vector<std::uint8_t> chb(kChunkMaxBytes);
  const std::size_t n = encode(ch, payload.data(), kKey, chb.data());
  EXPECT_EQ(chb[3], static_cast<std::uint8_t>(Type::FrameChunk));
  EXPECT_EQ(le32(&chb[16]), ch.request_id);
  EXPECT_EQ(le32(&chb[20]), ch.frame_id);
  EXPECT_EQ(chb[24] | chb[25] << 8, 640);
  EXPECT_EQ(chb[26] | chb[27] << 8, 480);
  EXPECT_EQ(chb[28] | chb[29] << 8, 3);
  EXPECT_EQ(chb[30] | chb[31] << 8, 38);
  EXPECT_EQ(le32(&chb[32]), ch.offset);
  EXPECT_EQ(le32(&chb[36]), 10u);
  EXPECT_EQ(chb[40], 222);
  EXPECT_EQ(std::memcmp(&chb[48], payload.data(), 10), 0);
  EXPECT_TRUE(mac_at(chb.data(), 74));  // bytes 58..73
  EXPECT_EQ(n, 74u);
}

TEST(WireProtocol, PeekType) {
  std::array<std::uint8_t, kStateBytes> b{};
  encode(sample_state(), kKey, b.data());
  EXPECT_EQ(peek_type(b.data(), b.size()), static_cast<std::uint8_t>(Type::State));
  EXPECT_EQ(peek_type(b.data(), 4), static_cast<std::uint8_t>(Type::State));
  EXPECT_EQ(peek_type(b.data(), 3), 0);
}

TEST(WireProtocol, DecodeErrorNamesAreDistinct) {
  std::set<std::string> names;
  for (DecodeError e : {DecodeError::Ok, DecodeError::WrongSize, DecodeError::BadMagic, DecodeError::BadVersion,
                        DecodeError::WrongType, DecodeError::BadMac, DecodeError::BadValue})
    names.insert(decode_error_name(e));
  EXPECT_EQ(names.size(), 7u);
  EXPECT_STREQ(decode_error_name(DecodeError::BadMac), "bad_mac");
}

// --- damage ---------------------------------------------------------------------------------

TEST(WireProtocol, WrongSizeShortAndLong) {
  std::vector<std::uint8_t> b(kChunkMaxBytes + 16, 0);
  encode(sample_state(), kKey, b.data());
  State s;
  for (std::size_t n : {std::size_t{0}, std::size_t{1}, std::size_t{15}, kStateBytes - 1, kStateBytes + 1})
    EXPECT_EQ(decode(b.data(), n, kKey, s), DecodeError::WrongSize) << n;

  encode(sample_command(), kKey, b.data());
  Command c;
  for (std::size_t n : {std::size_t{0}, kCommandBytes - 1, kCommandBytes + 1, kStateBytes})
    EXPECT_EQ(decode(b.data(), n, kKey, c), DecodeError::WrongSize) << n;

  FrameRequest r;
  encode(r, kKey, b.data());
  for (std::size_t n : {std::size_t{0}, kFrameRequestBytes - 1, kFrameRequestBytes + 1})
    EXPECT_EQ(decode(b.data(), n, kKey, r), DecodeError::WrongSize) << n;

  FrameChunkHeader ch;
  const std::uint8_t* p = nullptr;
  const std::vector<std::uint8_t> payload = pattern(100);
  const std::size_t n = encode(sample_chunk(100), payload.data(), kKey, b.data());
  for (std::size_t m : {std::size_t{0}, kChunkHeaderBytes + kMacBytes - 1, kChunkMaxBytes + 1})
    EXPECT_EQ(decode(b.data(), m, kKey, ch, p), DecodeError::WrongSize) << m;
  // A chunk whose length field disagrees with its size (the MAC made right): the sender's bug.
  b[36] = 99;
  restamp(b.data(), n);
  EXPECT_EQ(decode(b.data(), n, kKey, ch, p), DecodeError::WrongSize);
}

TEST(WireProtocol, BadMagic) {
  std::array<std::uint8_t, kStateBytes> b{};
  encode(sample_state(), kKey, b.data());
  b[0] = 'G';
  b[1] = 'V';  // the other byte order
  restamp(b.data(), b.size());
  State s;
  EXPECT_EQ(decode(b.data(), b.size(), kKey, s), DecodeError::BadMagic);
}

TEST(WireProtocol, BadVersionWithOrWithoutAMatchingMac) {
  std::array<std::uint8_t, kCommandBytes> b{};
  encode(sample_command(), kKey, b.data());
  b[2] = 1;
  Command c;
  EXPECT_EQ(decode(b.data(), b.size(), kKey, c), DecodeError::BadVersion);
  restamp(b.data(), b.size());
  EXPECT_EQ(decode(b.data(), b.size(), kKey, c), DecodeError::BadVersion);
  b[2] = 0;
  restamp(b.data(), b.size());
  EXPECT_EQ(decode(b.data(), b.size(), kKey, c), DecodeError::BadVersion);
}

TEST(WireProtocol, WrongType) {
  // A state-sized datagram labelled as a command, and one of an unknown type.
  std::array<std::uint8_t, kStateBytes> b{};
  encode(sample_state(), kKey, b.data());
  State s;
  for (std::uint8_t t : {static_cast<std::uint8_t>(Type::Command), static_cast<std::uint8_t>(Type::FrameChunk),
                         std::uint8_t{0}, std::uint8_t{0x7F}}) {
    b[3] = t;
    restamp(b.data(), b.size());
    EXPECT_EQ(decode(b.data(), b.size(), kKey, s), DecodeError::WrongType) << int(t);
  }
  std::array<std::uint8_t, kFrameRequestBytes> r{};
  FrameRequest req;
  req.request_id = 3;
  encode(req, kKey, r.data());
  r[3] = static_cast<std::uint8_t>(Type::State);
  restamp(r.data(), r.size());
  FrameRequest fr;
  EXPECT_EQ(decode(r.data(), r.size(), kKey, fr), DecodeError::WrongType);
}

/// Flips every bit of a datagram in turn: each flip is caught, and by the check that comes
/// first for that byte (magic, version, type, then the MAC for everything else).
template <typename Decode>
void every_bit_flip_is_caught(std::vector<std::uint8_t> good, Decode decode_fn) {
  ASSERT_EQ(decode_fn(good), DecodeError::Ok);
  for (std::size_t bit = 0; bit < good.size() * 8; ++bit) {
    std::vector<std::uint8_t> b = good;
    b[bit / 8] = static_cast<std::uint8_t>(b[bit / 8] ^ (1u << (bit % 8)));
    const std::size_t byte = bit / 8;
    const DecodeError want = byte < 2    ? DecodeError::BadMagic
                             : byte == 2 ? DecodeError::BadVersion
                             : byte == 3 ? DecodeError::WrongType
                                         : DecodeError::BadMac;
    ASSERT_EQ(decode_fn(b), want) << "bit " << bit << " (byte " << byte << ")";
  }
}

TEST(WireProtocol, EverySingleBitFlipOfAStateIsCaught) {
  std::vector<std::uint8_t> b(kStateBytes);
  encode(sample_state(), kKey, b.data());
  every_bit_flip_is_caught(b, [](const std::vector<std::uint8_t>& d) {
    State s;
    return decode(d.data(), d.size(), kKey, s);
  });
}

TEST(WireProtocol, EverySingleBitFlipOfTheOtherDatagramsIsCaught) {
  std::vector<std::uint8_t> h(kHelloBytes);
  Hello hello;
  random_nonce(hello.client_nonce);
  encode(hello, kKey, h.data());
  every_bit_flip_is_caught(h, [](const std::vector<std::uint8_t>& d) {
    Hello x;
    return decode(d.data(), d.size(), kKey, x);
  });
  std::vector<std::uint8_t> c(kCommandBytes);
  encode(sample_command(), kKey, c.data());
  every_bit_flip_is_caught(c, [](const std::vector<std::uint8_t>& d) {
    Command x;
    return decode(d.data(), d.size(), kKey, x);
  });
  std::vector<std::uint8_t> r(kFrameRequestBytes);
  FrameRequest req;
  req.request_id = 3;
  encode(req, kKey, r.data());
  every_bit_flip_is_caught(r, [](const std::vector<std::uint8_t>& d) {
    FrameRequest x;
    return decode(d.data(), d.size(), kKey, x);
  });
  const std::vector<std::uint8_t> payload = pattern(300);
  std::vector<std::uint8_t> ch(kChunkMaxBytes);
  ch.resize(encode(sample_chunk(300), payload.data(), kKey, ch.data()));
  every_bit_flip_is_caught(ch, [](const std::vector<std::uint8_t>& d) {
    FrameChunkHeader x;
    const std::uint8_t* p = nullptr;
    return decode(d.data(), d.size(), kKey, x, p);
  });
}

TEST(WireProtocol, NonFiniteNumbersAreBadValues) {
  for (double bad : {kNaN, kInf, -kInf}) {
    for (int field = 0; field < 21; ++field) {  // 16 joints, 4 touch, lift
      State s = sample_state();
      if (field < 16)
        s.joints[field] = bad;
      else if (field < 20)
        s.touch_n[field - 16] = bad;
      else
        s.lift_mm = bad;
      std::array<std::uint8_t, kStateBytes> b{};
      encode(s, kKey, b.data());
      State back;
      EXPECT_EQ(decode(b.data(), b.size(), kKey, back), DecodeError::BadValue) << "state field " << field;
    }
    for (int field = 0; field < 17; ++field) {  // 16 joints, lift
      Command c = sample_command();
      if (field < 16)
        c.joints[field] = bad;
      else
        c.lift_mm = bad;
      std::array<std::uint8_t, kCommandBytes> b{};
      encode(c, kKey, b.data());
      Command back;
      EXPECT_EQ(decode(b.data(), b.size(), kKey, back), DecodeError::BadValue) << "command field " << field;
    }
  }
}

TEST(WireProtocol, UnknownModeIsABadValue) {
  for (int m : {0, 4, 0x80, 0xFF}) {
    Command c = sample_command();
    c.mode = static_cast<Mode>(m);
    std::array<std::uint8_t, kCommandBytes> b{};
    encode(c, kKey, b.data());
    Command back;
    EXPECT_EQ(decode(b.data(), b.size(), kKey, back), DecodeError::BadValue) << m;
  }
}

TEST(WireProtocol, InconsistentChunksAreBadValues) {
  const std::vector<std::uint8_t> payload = pattern(kChunkPayloadMax);
  std::vector<std::uint8_t> b(kChunkMaxBytes);
  FrameChunkHeader back;
  const std::uint8_t* p = nullptr;
  const auto check = [&](FrameChunkHeader c, const char* what) {
    const std::size_t n = encode(c, payload.data(), kKey, b.data());
    EXPECT_EQ(decode(b.data(), n, kKey, back, p), DecodeError::BadValue) << what;
  };
  FrameChunkHeader c = sample_chunk(100);
  c.chunk_index = c.chunk_count;
  check(c, "index == count");
  c = sample_chunk(100);
  c.chunk_count = 0;
  c.chunk_index = 0;
  check(c, "no chunks");
  c = sample_chunk(100);
  c.width = 0;
  check(c, "zero width");
  c = sample_chunk(100);
  c.height = 0;
  check(c, "zero height");
  c = sample_chunk(100);
  c.offset = 640 * 480 - 99;
  check(c, "past the frame's end");
  c = sample_chunk(0);
  check(c, "empty chunk");
  // The last byte of the frame exactly: fine.
  c = sample_chunk(100);
  c.offset = 640 * 480 - 100;
  const std::size_t n = encode(c, payload.data(), kKey, b.data());
  EXPECT_EQ(decode(b.data(), n, kKey, back, p), DecodeError::Ok);
}
