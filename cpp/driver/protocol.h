// The wire protocol between vgrasp's hand driver and a hand controller, version 2
// (docs/protocol.md gives every byte and the threat model). A session handshake (Hello,
// HelloAck) authenticated with a shared long-term key derives a session key; then two
// fixed-size datagrams on the control channel -- the controller's state (joint and tactile
// readings, status, time) and the driver's command (joint set-points, mode, heartbeat) --
// and, on a second channel, camera frames in chunks. Every datagram: magic, version,
// type, sequence number, sender's timestamp, and a 16-byte MAC (keyed BLAKE2b, libsodium's
// crypto_generichash) of all bytes before it. Little-endian; doubles are IEEE 754 binary64.
//
// Encoding, decoding and the MAC work on caller-owned fixed buffers: no allocation, no
// system call, safe for the real-time path (call crypto_init() once before any of them).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

namespace vgrasp::wire {

constexpr std::uint16_t kMagic = 0x4756;  ///< bytes 'V' 'G' on the wire
constexpr std::uint8_t kVersion = 2;      ///< version 1 (CRC32, no authentication) is refused

constexpr std::size_t kKeyBytes = 32;  ///< long-term and session keys
constexpr std::size_t kMacBytes = 16;  ///< the MAC at the end of every datagram
constexpr std::size_t kNonceBytes = 16;

/// A 256-bit key: the long-term shared key (key file) or a session key.
struct MacKey {
  std::array<std::uint8_t, kKeyBytes> bytes{};
};
using Nonce = std::array<std::uint8_t, kNonceBytes>;

/// Initialises libsodium (idempotent, thread-safe). Call before any MAC; throws Error.
void crypto_init();
/// The key of --insecure mode: 32 zero bytes, known to everyone (authenticates nothing).
MacKey insecure_key() noexcept;
/// The session key: keyed BLAKE2b-256 under `key` of "vgrasp-session-v2" || client || server.
MacKey derive_session_key(const MacKey& key, const Nonce& client, const Nonce& server) noexcept;
/// Fresh random bytes (libsodium's randombytes_buf). Not for the real-time path.
void random_nonce(Nonce& out) noexcept;
/// The 16-byte MAC of `n` bytes under `key`. Allocation-free.
void mac(const MacKey& key, const std::uint8_t* data, std::size_t n, std::uint8_t* out) noexcept;

enum class Type : std::uint8_t { State = 1, Command = 2, FrameRequest = 3, FrameChunk = 4, Hello = 5, HelloAck = 6 };

/// Command modes. Run: track the set-points. Hold: keep the set-points applied when the
/// Hold began, ignoring the ones it carries -- the hand moves nowhere new and keeps its
/// grip (safe state). Open: go to the open posture carried in the set-points (safe state).
enum class Mode : std::uint8_t { Run = 1, Hold = 2, Open = 3 };

/// Status bits of a state packet.
enum StatusBits : std::uint32_t {
  kStatusRunning = 1u << 0,       ///< the servo loop is tracking commands
  kStatusWatchdogHold = 1u << 1,  ///< no valid command for too long: holding on its own
  kStatusStepLate = 1u << 2,      ///< the step this packet reports ran late
  kStatusSafeHold = 1u << 3,      ///< holding because commanded (Mode::Hold)
  kStatusSafeOpen = 1u << 4,      ///< opening because commanded (Mode::Open)
};

constexpr std::size_t kHeaderBytes = 16;
constexpr std::size_t kStateBytes = 224;
constexpr std::size_t kCommandBytes = 176;
constexpr std::size_t kFrameRequestBytes = 40;
constexpr std::size_t kHelloBytes = 64;
constexpr std::size_t kHelloAckBytes = 64;
constexpr std::size_t kChunkHeaderBytes = 48;
constexpr std::size_t kChunkPayloadMax = 8192;  ///< pixel bytes per chunk
constexpr std::size_t kChunkMaxBytes = kChunkHeaderBytes + kChunkPayloadMax + kMacBytes;

struct Header {
  Type type = Type::State;
  std::uint32_t seq = 0;
  std::int64_t stamp_ns = 0;  ///< sender's monotonic clock when sent
};

struct State {
  Header h;
  std::int64_t hand_time_ns = 0;    ///< the controller's time of these readings
  std::uint32_t status = 0;         ///< StatusBits
  std::uint32_t late_steps = 0;     ///< steps the controller has run late since it started
  std::uint32_t command_seq = 0;    ///< sequence number of the last valid command applied
  std::array<double, 16> joints{};  ///< rad, finger-major (thumb j0..j3, index, middle, ring)
  std::array<double, 4> touch_n{};  ///< fingertip normal force, N
  double lift_mm = 0;               ///< the arm's lift axis reading
};

struct Command {
  Header h;
  Mode mode = Mode::Hold;
  std::uint32_t heartbeat = 0;      ///< the real-time loop's cycle counter
  std::array<double, 16> joints{};  ///< set-points, rad, finger-major
  double lift_mm = 0;
};

struct FrameRequest {
  Header h;
  std::uint32_t request_id = 0;
  std::uint32_t reserved = 0;
};

/// Handshake, driver -> controller: a fresh random nonce, MAC under the long-term key.
struct Hello {
  Header h;
  Nonce client_nonce{};
};

/// Handshake, controller -> driver: the Hello's nonce echoed and the controller's own,
/// MAC under the long-term key. Both ends then use derive_session_key(key, client, server).
struct HelloAck {
  Header h;
  Nonce client_nonce{};
  Nonce server_nonce{};
};

/// One chunk of a grey (8 bit) frame: rows are stored top to bottom, `width` bytes each.
struct FrameChunkHeader {
  Header h;
  std::uint32_t request_id = 0;
  std::uint32_t frame_id = 0;
  std::uint16_t width = 0, height = 0;
  std::uint16_t chunk_index = 0, chunk_count = 0;
  std::uint32_t offset = 0;       ///< first pixel byte of this chunk within the frame
  std::uint32_t length = 0;       ///< pixel bytes in this chunk
  std::int64_t hand_time_ns = 0;  ///< when the frame was taken (controller's time)
};

/// Why a datagram was not acted upon (or Ok). BadMac: the MAC does not match under the
/// key given (forged, corrupted, or of another session or key).
enum class DecodeError { Ok, WrongSize, BadMagic, BadVersion, WrongType, BadMac, BadValue };
const char* decode_error_name(DecodeError e) noexcept;

/// Writes a datagram into `out`, its MAC under `key` last; returns its size. The header's
/// type is set by the function.
std::size_t encode(const State& s, const MacKey& key, std::uint8_t* out) noexcept;         // kStateBytes
std::size_t encode(const Command& c, const MacKey& key, std::uint8_t* out) noexcept;       // kCommandBytes
std::size_t encode(const FrameRequest& r, const MacKey& key, std::uint8_t* out) noexcept;  // kFrameRequestBytes
std::size_t encode(const Hello& m, const MacKey& key, std::uint8_t* out) noexcept;         // kHelloBytes
std::size_t encode(const HelloAck& m, const MacKey& key, std::uint8_t* out) noexcept;      // kHelloAckBytes
/// Header followed by `payload` (c.length bytes, at most kChunkPayloadMax), then the MAC;
/// returns the datagram's size (kChunkHeaderBytes + length + kMacBytes, which `out` must hold).
std::size_t encode(const FrameChunkHeader& c, const std::uint8_t* payload, const MacKey& key,
                   std::uint8_t* out) noexcept;

/// Reads a datagram of `n` bytes. Checks, in this order: magic, version, type, size, the
/// MAC under `key` (constant-time compare), and that every number is finite and the mode
/// known; on anything else returns the error and leaves `out` unspecified. Nothing is
/// read from the payload before the MAC matched.
DecodeError decode(const std::uint8_t* in, std::size_t n, const MacKey& key, State& out) noexcept;
DecodeError decode(const std::uint8_t* in, std::size_t n, const MacKey& key, Command& out) noexcept;
DecodeError decode(const std::uint8_t* in, std::size_t n, const MacKey& key, FrameRequest& out) noexcept;
DecodeError decode(const std::uint8_t* in, std::size_t n, const MacKey& key, Hello& out) noexcept;
DecodeError decode(const std::uint8_t* in, std::size_t n, const MacKey& key, HelloAck& out) noexcept;
/// On Ok, `payload` points into `in` (length bytes).
DecodeError decode(const std::uint8_t* in, std::size_t n, const MacKey& key, FrameChunkHeader& out,
                   const std::uint8_t*& payload) noexcept;

/// The type byte of a datagram, or 0 when it is too short to have one.
std::uint8_t peek_type(const std::uint8_t* in, std::size_t n) noexcept;
/// The version byte of a datagram with our magic, or 0 (too short, another magic).
std::uint8_t peek_version(const std::uint8_t* in, std::size_t n) noexcept;

}  // namespace vgrasp::wire
