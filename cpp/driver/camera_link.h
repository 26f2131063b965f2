// The camera channel: the driver asks for a frame (a FrameRequest datagram), the hand
// controller's camera answers with the frame in chunks of at most wire::kChunkPayloadMax
// pixel bytes. Every datagram carries a MAC under the session key of the control
// channel's handshake. A frame with a missing, corrupt, forged, overlapping or oversized
// chunk is dropped whole (the executor already treats a missing frame as a dropped one).
// Not real-time: used by the vision thread and by the emulator's camera thread. Memory is
// bounded by the configured frame size and allocated when the client is made.
#pragma once

#include <array>
#include <cstdint>
#include <mutex>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "driver/link.h"
#include "driver/udp.h"

namespace vgrasp {

struct CameraLinkCounters {
  std::uint64_t requests = 0;      ///< capture() calls
  std::uint64_t frames = 0;        ///< frames returned whole
  std::uint64_t incomplete = 0;    ///< some chunks came, not all (or they did not cover the frame): dropped
  std::uint64_t timeouts = 0;      ///< not a single chunk came (or the request could not be sent)
  std::uint64_t bad_chunks = 0;    ///< undecodable, truncated, forged, overlapping, oversized, or disagreeing
                                   ///< with the frame's first chunk
  std::uint64_t stale_chunks = 0;  ///< of another (earlier) request, or a copy of a chunk already in
  std::uint64_t copies = 0;        ///< frames copied out because the caller still held both buffers
};

/// Reassembles one frame from chunks into a buffer allocated up front (max_width x
/// max_height bytes). Chunks must tile the frame the one way the protocol allows
/// (chunk k at offset k * kChunkPayloadMax, full length except the last): anything else
/// is an overlap or a gap and rejected. No socket, no allocation after construction: the
/// fuzz tests drive it directly.
class FrameAssembler {
 public:
  enum class Offer { Taken, Complete, Stale, Duplicate, Bad };

  FrameAssembler(int max_width, int max_height);
  /// Starts collecting the answer to `request_id`; forgets any partial frame.
  void begin(std::uint32_t request_id) noexcept;
  /// Offers one decoded, authenticated chunk (payload: ch.length bytes).
  Offer offer(const wire::FrameChunkHeader& ch, const std::uint8_t* payload) noexcept;
  int width() const noexcept { return w_; }
  int height() const noexcept { return h_; }
  const std::uint8_t* pixels() const noexcept { return buf_.data(); }
  std::uint32_t chunks_in() const noexcept { return chunks_; }
  std::int64_t hand_time_ns() const noexcept { return hand_time_ns_; }
  /// Bytes held (constant after construction).
  std::size_t capacity_bytes() const noexcept { return buf_.capacity() + got_.capacity(); }
  int max_width() const noexcept { return max_w_; }
  int max_height() const noexcept { return max_h_; }

 private:
  int max_w_, max_h_;
  std::vector<std::uint8_t> buf_;  ///< max_w x max_h
  std::vector<std::uint8_t> got_;  ///< per chunk: arrived
  std::uint32_t request_ = 0;
  bool started_ = false;
  std::uint32_t frame_id_ = 0;
  int w_ = 0, h_ = 0;
  std::uint16_t count_ = 0;
  std::uint32_t chunks_ = 0;
  std::int64_t hand_time_ns_ = 0;
};

/// Controller side.
class CameraClient {
 public:
  /// `session`: the control channel's session key (UdpDriver::session_key()); frames
  /// larger than max_width x max_height (the configured camera) are refused.
  CameraClient(const std::string& host, int port, const wire::MacKey& session, int max_width, int max_height);
  /// Requests a frame and waits up to `timeout_ns` for all of its chunks (the deadline is
  /// checked after every datagram). nullopt when it did not come whole in time. The frame
  /// points into one of two buffers of the client: it stays valid while the caller holds
  /// it (a buffer still held is not written; if both are, the frame is copied).
  std::optional<cv::Mat> capture(std::int64_t timeout_ns);
  /// The hand controller's time of the last frame returned.
  std::int64_t last_hand_time_ns() const noexcept { return last_time_ns_; }
  const CameraLinkCounters& counters() const noexcept { return c_; }
  /// Bytes of frame buffers held (constant after construction).
  std::size_t buffer_bytes() const noexcept;

 private:
  UdpSocket sock_;
  wire::MacKey key_;
  std::uint32_t next_request_ = 1;
  std::uint32_t seq_ = 0;
  std::int64_t last_time_ns_ = 0;
  CameraLinkCounters c_{};
  std::vector<std::uint8_t> rx_;  ///< one datagram (one byte more than a chunk: truncation shows)
  FrameAssembler asm_;
  std::array<cv::Mat, 2> out_;  ///< the frames handed out (1 x max bytes each)
  std::size_t next_out_ = 0;
};

struct CameraServerCounters {
  std::uint64_t requests = 0;  ///< authenticated, new, from the pinned peer: answered
  std::uint64_t ignored = 0;   ///< anything else (no session, forged, replayed, another address): no answer
};

/// Hand-controller side: answers requests with frames -- only authenticated requests
/// under the current session's key, from the pinned controller's host, newer than the
/// last one, and only to the address of the session's first request (the camera's pin).
class CameraServer {
 public:
  /// Binds host:port (port 0: any free port).
  CameraServer(const std::string& host, int port);
  int port() const { return sock_.local_port(); }
  /// A new session (the control channel's handshake completed): its key and the
  /// controller's address (only its host counts: the camera client has its own port).
  void set_session(const wire::MacKey& key, const sockaddr_in& controller);
  void clear_session();
  /// Waits up to `timeout_ns` for a request it may answer; true and the request's id and
  /// sender when one came.
  bool wait_request(std::int64_t timeout_ns, std::uint32_t& request_id, sockaddr_in& from);
  /// Sends a grey frame (CV_8UC1, at most 65535 x 65535 and 65535 chunks; else InputError)
  /// in chunks of wire::kChunkPayloadMax bytes, under the key of the session the last
  /// request came in, pausing 50 us after every 8. `faults` (optional) applies the link's
  /// faults to the chunks (then flush(now_ns)).
  void send_frame(const cv::Mat& grey, std::uint32_t request_id, std::int64_t hand_time_ns, const sockaddr_in& to,
                  class FaultyLink* faults = nullptr, std::int64_t now_ns = 0);
  UdpSocket& socket() noexcept { return sock_; }
  CameraServerCounters counters() const;

 private:
  UdpSocket sock_;
  std::uint32_t seq_ = 0;
  std::uint32_t frame_id_ = 0;
  std::vector<std::uint8_t> buf_;  ///< one datagram
  mutable std::mutex m_;           ///< guards the session (set by the physics thread)
  bool have_session_ = false;
  std::uint64_t session_gen_ = 0;
  wire::MacKey key_{};
  in_addr controller_{};
  // camera thread only
  std::uint64_t seen_gen_ = 0;
  bool have_pin_ = false;
  sockaddr_in pin_{};
  std::uint32_t last_seq_ = 0;
  wire::MacKey reply_key_{};
  CameraServerCounters c_{};
};

/// CLOCK_MONOTONIC in nanoseconds.
std::int64_t monotonic_ns() noexcept;

}  // namespace vgrasp
