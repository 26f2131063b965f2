// The wire protocol between vgrasp's hand driver and a hand controller (docs/protocol.md
// gives every byte). Two fixed-size datagrams on the control channel -- the controller's
// state (joint and tactile readings, status, time) and the driver's command (joint
// set-points, mode, heartbeat) -- and, on a second channel, camera frames in chunks.
// Every datagram: magic, version, type, sequence number, sender's timestamp, and a CRC32
// of all bytes before it. Little-endian; doubles are IEEE 754 binary64.
//
// Encoding and decoding work on caller-owned fixed buffers: no allocation, no system call,
// safe for the real-time path.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

namespace vgrasp::wire {

constexpr std::uint16_t kMagic = 0x4756;  ///< bytes 'V' 'G' on the wire
constexpr std::uint8_t kVersion = 1;

enum class Type : std::uint8_t { State = 1, Command = 2, FrameRequest = 3, FrameChunk = 4 };

/// Command modes. Run: track the set-points. Hold: keep the set-points applied when the
/// Hold began, ignoring the ones it carries -- the hand moves nowhere new and keeps its
/// grip (safe state). Open: go to the open posture carried in the set-points (safe state).
enum class Mode : std::uint8_t { Run = 1, Hold = 2, Open = 3 };

/// Status bits of a state packet.
enum StatusBits : std::uint32_t {
  kStatusRunning = 1u << 0,        ///< the servo loop is tracking commands
  kStatusWatchdogHold = 1u << 1,   ///< no valid command for too long: holding on its own
  kStatusStepLate = 1u << 2,       ///< the step this packet reports ran late
  kStatusSafeHold = 1u << 3,       ///< holding because commanded (Mode::Hold)
  kStatusSafeOpen = 1u << 4,       ///< opening because commanded (Mode::Open)
};

constexpr std::size_t kHeaderBytes = 16;
constexpr std::size_t kStateBytes = 212;
constexpr std::size_t kCommandBytes = 164;
constexpr std::size_t kFrameRequestBytes = 28;
constexpr std::size_t kChunkHeaderBytes = 48;
constexpr std::size_t kChunkPayloadMax = 8192;  ///< pixel bytes per chunk
constexpr std::size_t kChunkMaxBytes = kChunkHeaderBytes + kChunkPayloadMax + 4;

struct Header {
  Type type = Type::State;
  std::uint32_t seq = 0;
  std::int64_t stamp_ns = 0;  ///< sender's monotonic clock when sent
};

struct State {
  Header h;
  std::int64_t hand_time_ns = 0;       ///< the controller's time of these readings
  std::uint32_t status = 0;            ///< StatusBits
  std::uint32_t late_steps = 0;        ///< steps the controller has run late since it started
  std::uint32_t command_seq = 0;       ///< sequence number of the last valid command applied
  std::array<double, 16> joints{};     ///< rad, finger-major (thumb j0..j3, index, middle, ring)
  std::array<double, 4> touch_n{};     ///< fingertip normal force, N
  double lift_mm = 0;                  ///< the arm's lift axis reading
};

struct Command {
  Header h;
  Mode mode = Mode::Hold;
  std::uint32_t heartbeat = 0;         ///< the real-time loop's cycle counter
  std::array<double, 16> joints{};     ///< set-points, rad, finger-major
  double lift_mm = 0;
};

struct FrameRequest {
  Header h;
  std::uint32_t request_id = 0;
  std::uint32_t reserved = 0;
};

/// One chunk of a grey (8 bit) frame: rows are stored top to bottom, `width` bytes each.
struct FrameChunkHeader {
  Header h;
  std::uint32_t request_id = 0;
  std::uint32_t frame_id = 0;
  std::uint16_t width = 0, height = 0;
  std::uint16_t chunk_index = 0, chunk_count = 0;
  std::uint32_t offset = 0;            ///< first pixel byte of this chunk within the frame
  std::uint32_t length = 0;            ///< pixel bytes in this chunk
  std::int64_t hand_time_ns = 0;       ///< when the frame was taken (controller's time)
};

/// Why a datagram was not acted upon (or Ok).
enum class DecodeError { Ok, WrongSize, BadMagic, BadVersion, WrongType, BadCrc, BadValue };
const char* decode_error_name(DecodeError e) noexcept;

/// CRC-32 (IEEE 802.3, zlib's crc32) of `n` bytes.
std::uint32_t crc32(const std::uint8_t* data, std::size_t n) noexcept;

/// Writes a datagram into `out`; returns its size. The header's type is set by the function.
std::size_t encode(const State& s, std::uint8_t* out) noexcept;              // kStateBytes
std::size_t encode(const Command& c, std::uint8_t* out) noexcept;            // kCommandBytes
std::size_t encode(const FrameRequest& r, std::uint8_t* out) noexcept;       // kFrameRequestBytes
/// Header followed by `payload` (c.length bytes, at most kChunkPayloadMax), then the CRC;
/// returns the datagram's size (kChunkHeaderBytes + length + 4, which `out` must hold).
std::size_t encode(const FrameChunkHeader& c, const std::uint8_t* payload, std::uint8_t* out) noexcept;

/// Reads a datagram of `n` bytes. Checks size, magic, version, type, CRC and that every
/// number is finite and the mode is known; on anything else returns the error and leaves
/// `out` unspecified.
DecodeError decode(const std::uint8_t* in, std::size_t n, State& out) noexcept;
DecodeError decode(const std::uint8_t* in, std::size_t n, Command& out) noexcept;
DecodeError decode(const std::uint8_t* in, std::size_t n, FrameRequest& out) noexcept;
/// On Ok, `payload` points into `in` (length bytes).
DecodeError decode(const std::uint8_t* in, std::size_t n, FrameChunkHeader& out, const std::uint8_t*& payload) noexcept;

/// The type byte of a datagram, or 0 when it is too short to have one.
std::uint8_t peek_type(const std::uint8_t* in, std::size_t n) noexcept;

}  // namespace vgrasp::wire
