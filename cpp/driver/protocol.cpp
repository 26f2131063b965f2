#include "driver/protocol.h"

#include <sodium.h>

#include <cmath>
#include <cstring>

#include "core/errors.h"

namespace vgrasp::wire {

namespace {

// Little-endian stores and loads, byte by byte: the layout does not depend on the host's
// byte order or on any struct's padding.

void put_u8(std::uint8_t* p, std::uint8_t v) noexcept { p[0] = v; }

void put_u16(std::uint8_t* p, std::uint16_t v) noexcept {
  p[0] = static_cast<std::uint8_t>(v);
  p[1] = static_cast<std::uint8_t>(v >> 8);
}

void put_u32(std::uint8_t* p, std::uint32_t v) noexcept {
  for (int i = 0; i < 4; ++i) p[i] = static_cast<std::uint8_t>(v >> (8 * i));
}

void put_u64(std::uint8_t* p, std::uint64_t v) noexcept {
  for (int i = 0; i < 8; ++i) p[i] = static_cast<std::uint8_t>(v >> (8 * i));
}

void put_i64(std::uint8_t* p, std::int64_t v) noexcept { put_u64(p, static_cast<std::uint64_t>(v)); }

void put_f64(std::uint8_t* p, double v) noexcept {
  static_assert(sizeof(double) == 8, "doubles must be IEEE 754 binary64");
  std::uint64_t bits;
  std::memcpy(&bits, &v, 8);
  put_u64(p, bits);
}

std::uint16_t get_u16(const std::uint8_t* p) noexcept {
  return static_cast<std::uint16_t>(p[0] | (static_cast<unsigned>(p[1]) << 8));
}

std::uint32_t get_u32(const std::uint8_t* p) noexcept {
  std::uint32_t v = 0;
  for (int i = 3; i >= 0; --i) v = (v << 8) | p[i];
  return v;
}

std::uint64_t get_u64(const std::uint8_t* p) noexcept {
  std::uint64_t v = 0;
  for (int i = 7; i >= 0; --i) v = (v << 8) | p[i];
  return v;
}

std::int64_t get_i64(const std::uint8_t* p) noexcept { return static_cast<std::int64_t>(get_u64(p)); }

double get_f64(const std::uint8_t* p) noexcept {
  const std::uint64_t bits = get_u64(p);
  double v;
  std::memcpy(&v, &bits, 8);
  return v;
}

// Common header: magic @0, version @2, type @3, seq @4, stamp_ns @8.
void put_header(std::uint8_t* out, Type type, const Header& h) noexcept {
  put_u16(out + 0, kMagic);
  put_u8(out + 2, kVersion);
  put_u8(out + 3, static_cast<std::uint8_t>(type));
  put_u32(out + 4, h.seq);
  put_i64(out + 8, h.stamp_ns);
}

/// The MAC of the `n - kMacBytes` bytes before it, stored in the last kMacBytes bytes.
void put_mac(std::uint8_t* out, std::size_t n, const MacKey& key) noexcept {
  mac(key, out, n - kMacBytes, out + n - kMacBytes);
}

/// Checks in the documented order: magic, version, type (the caller checks the size
/// after this), then -- check_mac -- the MAC, and reads the header.
DecodeError check_kind(const std::uint8_t* in, std::size_t n, Type type) noexcept {
  if (n < 4 || get_u16(in + 0) != kMagic) return n < 4 ? DecodeError::WrongSize : DecodeError::BadMagic;
  if (in[2] != kVersion) return DecodeError::BadVersion;
  if (in[3] != static_cast<std::uint8_t>(type)) return DecodeError::WrongType;
  return DecodeError::Ok;
}

DecodeError check_mac(const std::uint8_t* in, std::size_t n, const MacKey& key, Type type, Header& h) noexcept {
  std::uint8_t tag[kMacBytes];
  mac(key, in, n - kMacBytes, tag);
  if (sodium_memcmp(tag, in + n - kMacBytes, kMacBytes) != 0) return DecodeError::BadMac;
  h.type = type;
  h.seq = get_u32(in + 4);
  h.stamp_ns = get_i64(in + 8);
  return DecodeError::Ok;
}

/// Kind, exact size, MAC.
DecodeError check_frame(const std::uint8_t* in, std::size_t n, std::size_t size, const MacKey& key, Type type,
                        Header& h) noexcept {
  if (const DecodeError e = check_kind(in, n, type); e != DecodeError::Ok) return e;
  if (n != size) return DecodeError::WrongSize;
  return check_mac(in, n, key, type, h);
}

// State layout.
constexpr std::size_t kStHandTime = 16, kStStatus = 24, kStLateSteps = 28, kStCommandSeq = 32, kStReserved = 36,
                      kStJoints = 40, kStTouch = 168, kStLift = 200, kStMac = 208;
// Command layout.
constexpr std::size_t kCmMode = 16, kCmReserved = 17, kCmHeartbeat = 20, kCmJoints = 24, kCmLift = 152, kCmMac = 160;
// FrameRequest layout.
constexpr std::size_t kFrRequestId = 16, kFrReserved = 20, kFrMac = 24;
// Hello / HelloAck layout.
constexpr std::size_t kHeClientNonce = 16, kHeSecond = 32, kHeMac = 48;
// FrameChunk layout.
constexpr std::size_t kChRequestId = 16, kChFrameId = 20, kChWidth = 24, kChHeight = 26, kChIndex = 28, kChCount = 30,
                      kChOffset = 32, kChLength = 36, kChHandTime = 40;

static_assert(kStMac + kMacBytes == kStateBytes, "state layout");
static_assert(kStJoints + 16 * 8 == kStTouch && kStTouch + 4 * 8 == kStLift && kStLift + 8 == kStMac, "state layout");
static_assert(kCmMac + kMacBytes == kCommandBytes, "command layout");
static_assert(kCmJoints + 16 * 8 == kCmLift && kCmLift + 8 == kCmMac, "command layout");
static_assert(kFrMac + kMacBytes == kFrameRequestBytes, "frame request layout");
static_assert(kHeMac + kMacBytes == kHelloBytes && kHelloBytes == kHelloAckBytes, "hello layout");
static_assert(kHeSecond == kHeClientNonce + kNonceBytes && kHeMac == kHeSecond + kNonceBytes, "hello layout");
static_assert(kChHandTime + 8 == kChunkHeaderBytes, "frame chunk layout");
static_assert(kChunkPayloadMax <= 65507 - kChunkHeaderBytes - kMacBytes, "a chunk must fit one IPv4 UDP datagram");
static_assert(crypto_generichash_BYTES_MIN <= kMacBytes && kMacBytes <= crypto_generichash_BYTES_MAX, "MAC size");
static_assert(crypto_generichash_KEYBYTES_MIN <= kKeyBytes && kKeyBytes <= crypto_generichash_KEYBYTES_MAX, "key size");

bool valid_mode(std::uint8_t m) noexcept {
  return m == static_cast<std::uint8_t>(Mode::Run) || m == static_cast<std::uint8_t>(Mode::Hold) ||
         m == static_cast<std::uint8_t>(Mode::Open);
}

}  // namespace

const char* decode_error_name(DecodeError e) noexcept {
  switch (e) {
    case DecodeError::Ok:
      return "ok";
    case DecodeError::WrongSize:
      return "wrong_size";
    case DecodeError::BadMagic:
      return "bad_magic";
    case DecodeError::BadVersion:
      return "bad_version";
    case DecodeError::WrongType:
      return "wrong_type";
    case DecodeError::BadMac:
      return "bad_mac";
    case DecodeError::BadValue:
      return "bad_value";
  }
  return "unknown";
}

void crypto_init() {
  if (sodium_init() < 0) throw Error("wire: libsodium failed to initialise");
}

MacKey insecure_key() noexcept { return MacKey{}; }

void mac(const MacKey& key, const std::uint8_t* data, std::size_t n, std::uint8_t* out) noexcept {
  // Keyed BLAKE2b with a 16-byte output: a MAC (libsodium documents keyed generichash as
  // one). Its state lives on the stack: no allocation.
  (void)crypto_generichash(out, kMacBytes, data, n, key.bytes.data(), key.bytes.size());
}

MacKey derive_session_key(const MacKey& key, const Nonce& client, const Nonce& server) noexcept {
  static constexpr char kLabel[] = "vgrasp-session-v2";  // 17 bytes, no terminator on the wire
  std::uint8_t msg[sizeof kLabel - 1 + 2 * kNonceBytes];
  std::memcpy(msg, kLabel, sizeof kLabel - 1);
  std::memcpy(msg + sizeof kLabel - 1, client.data(), kNonceBytes);
  std::memcpy(msg + sizeof kLabel - 1 + kNonceBytes, server.data(), kNonceBytes);
  MacKey out;
  (void)crypto_generichash(out.bytes.data(), out.bytes.size(), msg, sizeof msg, key.bytes.data(), key.bytes.size());
  return out;
}

void random_nonce(Nonce& out) noexcept { randombytes_buf(out.data(), out.size()); }

std::uint8_t peek_type(const std::uint8_t* in, std::size_t n) noexcept { return n >= 4 ? in[3] : 0; }

std::uint8_t peek_version(const std::uint8_t* in, std::size_t n) noexcept {
  return n >= 4 && get_u16(in) == kMagic ? in[2] : 0;
}

// --- encode ------------------------------------------------------------------------------

std::size_t encode(const State& s, const MacKey& key, std::uint8_t* out) noexcept {
  put_header(out, Type::State, s.h);
  put_i64(out + kStHandTime, s.hand_time_ns);
  put_u32(out + kStStatus, s.status);
  put_u32(out + kStLateSteps, s.late_steps);
  put_u32(out + kStCommandSeq, s.command_seq);
  put_u32(out + kStReserved, 0);
  for (std::size_t i = 0; i < 16; ++i) put_f64(out + kStJoints + 8 * i, s.joints[i]);
  for (std::size_t i = 0; i < 4; ++i) put_f64(out + kStTouch + 8 * i, s.touch_n[i]);
  put_f64(out + kStLift, s.lift_mm);
  put_mac(out, kStateBytes, key);
  return kStateBytes;
}

std::size_t encode(const Command& c, const MacKey& key, std::uint8_t* out) noexcept {
  put_header(out, Type::Command, c.h);
  put_u8(out + kCmMode, static_cast<std::uint8_t>(c.mode));
  for (std::size_t i = 0; i < 3; ++i) put_u8(out + kCmReserved + i, 0);
  put_u32(out + kCmHeartbeat, c.heartbeat);
  for (std::size_t i = 0; i < 16; ++i) put_f64(out + kCmJoints + 8 * i, c.joints[i]);
  put_f64(out + kCmLift, c.lift_mm);
  put_mac(out, kCommandBytes, key);
  return kCommandBytes;
}

std::size_t encode(const FrameRequest& r, const MacKey& key, std::uint8_t* out) noexcept {
  put_header(out, Type::FrameRequest, r.h);
  put_u32(out + kFrRequestId, r.request_id);
  put_u32(out + kFrReserved, r.reserved);
  put_mac(out, kFrameRequestBytes, key);
  return kFrameRequestBytes;
}

std::size_t encode(const Hello& m, const MacKey& key, std::uint8_t* out) noexcept {
  put_header(out, Type::Hello, m.h);
  std::memcpy(out + kHeClientNonce, m.client_nonce.data(), kNonceBytes);
  std::memset(out + kHeSecond, 0, kNonceBytes);  // reserved: a Hello is as long as its answer
  put_mac(out, kHelloBytes, key);
  return kHelloBytes;
}

std::size_t encode(const HelloAck& m, const MacKey& key, std::uint8_t* out) noexcept {
  put_header(out, Type::HelloAck, m.h);
  std::memcpy(out + kHeClientNonce, m.client_nonce.data(), kNonceBytes);
  std::memcpy(out + kHeSecond, m.server_nonce.data(), kNonceBytes);
  put_mac(out, kHelloAckBytes, key);
  return kHelloAckBytes;
}

std::size_t encode(const FrameChunkHeader& c, const std::uint8_t* payload, const MacKey& key,
                   std::uint8_t* out) noexcept {
  put_header(out, Type::FrameChunk, c.h);
  put_u32(out + kChRequestId, c.request_id);
  put_u32(out + kChFrameId, c.frame_id);
  put_u16(out + kChWidth, c.width);
  put_u16(out + kChHeight, c.height);
  put_u16(out + kChIndex, c.chunk_index);
  put_u16(out + kChCount, c.chunk_count);
  put_u32(out + kChOffset, c.offset);
  put_u32(out + kChLength, c.length);
  put_i64(out + kChHandTime, c.hand_time_ns);
  if (c.length > 0) std::memmove(out + kChunkHeaderBytes, payload, c.length);
  const std::size_t n = kChunkHeaderBytes + c.length + kMacBytes;
  put_mac(out, n, key);
  return n;
}

// --- decode ------------------------------------------------------------------------------

DecodeError decode(const std::uint8_t* in, std::size_t n, const MacKey& key, State& out) noexcept {
  if (const DecodeError e = check_frame(in, n, kStateBytes, key, Type::State, out.h); e != DecodeError::Ok) return e;
  out.hand_time_ns = get_i64(in + kStHandTime);
  out.status = get_u32(in + kStStatus);
  out.late_steps = get_u32(in + kStLateSteps);
  out.command_seq = get_u32(in + kStCommandSeq);
  bool finite = true;
  for (std::size_t i = 0; i < 16; ++i) {
    out.joints[i] = get_f64(in + kStJoints + 8 * i);
    finite = finite && std::isfinite(out.joints[i]);
  }
  for (std::size_t i = 0; i < 4; ++i) {
    out.touch_n[i] = get_f64(in + kStTouch + 8 * i);
    finite = finite && std::isfinite(out.touch_n[i]);
  }
  out.lift_mm = get_f64(in + kStLift);
  finite = finite && std::isfinite(out.lift_mm);
  return finite ? DecodeError::Ok : DecodeError::BadValue;
}

DecodeError decode(const std::uint8_t* in, std::size_t n, const MacKey& key, Command& out) noexcept {
  if (const DecodeError e = check_frame(in, n, kCommandBytes, key, Type::Command, out.h); e != DecodeError::Ok)
    return e;
  const std::uint8_t mode = in[kCmMode];
  if (!valid_mode(mode)) return DecodeError::BadValue;
  out.mode = static_cast<Mode>(mode);
  out.heartbeat = get_u32(in + kCmHeartbeat);
  bool finite = true;
  for (std::size_t i = 0; i < 16; ++i) {
    out.joints[i] = get_f64(in + kCmJoints + 8 * i);
    finite = finite && std::isfinite(out.joints[i]);
  }
  out.lift_mm = get_f64(in + kCmLift);
  finite = finite && std::isfinite(out.lift_mm);
  return finite ? DecodeError::Ok : DecodeError::BadValue;
}

DecodeError decode(const std::uint8_t* in, std::size_t n, const MacKey& key, FrameRequest& out) noexcept {
  if (const DecodeError e = check_frame(in, n, kFrameRequestBytes, key, Type::FrameRequest, out.h);
      e != DecodeError::Ok)
    return e;
  out.request_id = get_u32(in + kFrRequestId);
  out.reserved = get_u32(in + kFrReserved);
  return out.request_id != 0 ? DecodeError::Ok : DecodeError::BadValue;
}

DecodeError decode(const std::uint8_t* in, std::size_t n, const MacKey& key, Hello& out) noexcept {
  if (const DecodeError e = check_frame(in, n, kHelloBytes, key, Type::Hello, out.h); e != DecodeError::Ok) return e;
  std::memcpy(out.client_nonce.data(), in + kHeClientNonce, kNonceBytes);
  return DecodeError::Ok;
}

DecodeError decode(const std::uint8_t* in, std::size_t n, const MacKey& key, HelloAck& out) noexcept {
  if (const DecodeError e = check_frame(in, n, kHelloAckBytes, key, Type::HelloAck, out.h); e != DecodeError::Ok)
    return e;
  std::memcpy(out.client_nonce.data(), in + kHeClientNonce, kNonceBytes);
  std::memcpy(out.server_nonce.data(), in + kHeSecond, kNonceBytes);
  return DecodeError::Ok;
}

DecodeError decode(const std::uint8_t* in, std::size_t n, const MacKey& key, FrameChunkHeader& out,
                   const std::uint8_t*& payload) noexcept {
  if (const DecodeError e = check_kind(in, n, Type::FrameChunk); e != DecodeError::Ok) return e;
  if (n < kChunkHeaderBytes + kMacBytes || n > kChunkMaxBytes) return DecodeError::WrongSize;
  if (const DecodeError e = check_mac(in, n, key, Type::FrameChunk, out.h); e != DecodeError::Ok) return e;
  out.request_id = get_u32(in + kChRequestId);
  out.frame_id = get_u32(in + kChFrameId);
  out.width = get_u16(in + kChWidth);
  out.height = get_u16(in + kChHeight);
  out.chunk_index = get_u16(in + kChIndex);
  out.chunk_count = get_u16(in + kChCount);
  out.offset = get_u32(in + kChOffset);
  out.length = get_u32(in + kChLength);
  out.hand_time_ns = get_i64(in + kChHandTime);
  // The MAC matched, so these are what the key's holder wrote: a mismatch is its bug.
  if (static_cast<std::uint64_t>(out.length) + kChunkHeaderBytes + kMacBytes != n) return DecodeError::WrongSize;
  const std::uint64_t pixels = static_cast<std::uint64_t>(out.width) * out.height;
  if (out.width == 0 || out.height == 0 || out.chunk_count == 0 || out.chunk_index >= out.chunk_count ||
      out.length == 0 || static_cast<std::uint64_t>(out.offset) + out.length > pixels)
    return DecodeError::BadValue;
  payload = in + kChunkHeaderBytes;
  return DecodeError::Ok;
}

}  // namespace vgrasp::wire
