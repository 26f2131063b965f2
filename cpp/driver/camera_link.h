// The camera channel: the driver asks for a frame (a FrameRequest datagram), the hand
// controller's camera answers with the frame in chunks of at most wire::kChunkPayloadMax
// pixel bytes, each with its own CRC. A frame with a missing or corrupt chunk is dropped
// whole (the executor already treats a missing frame as a dropped one). Not real-time:
// used by the vision thread and by the emulator's camera thread.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "driver/link.h"
#include "driver/udp.h"

namespace vgrasp {

struct CameraLinkCounters {
  std::uint64_t requests = 0;      ///< capture() calls
  std::uint64_t frames = 0;        ///< frames returned whole
  std::uint64_t incomplete = 0;    ///< some chunks came, not all (or they did not cover the frame): dropped
  std::uint64_t timeouts = 0;      ///< not a single chunk came (or the request could not be sent)
  std::uint64_t bad_chunks = 0;    ///< undecodable, truncated, or disagreeing with the frame's first chunk
  std::uint64_t stale_chunks = 0;  ///< of another (earlier) request, or a copy of a chunk already in
};

/// Controller side.
class CameraClient {
 public:
  CameraClient(const std::string& host, int port);
  /// Requests a frame and waits up to `timeout_ns` for all of its chunks. nullopt when it
  /// did not come whole in time.
  std::optional<cv::Mat> capture(std::int64_t timeout_ns);
  /// The hand controller's time of the last frame returned.
  std::int64_t last_hand_time_ns() const noexcept { return last_time_ns_; }
  const CameraLinkCounters& counters() const noexcept { return c_; }

 private:
  UdpSocket sock_;
  std::uint32_t next_request_ = 1;
  std::uint32_t seq_ = 0;
  std::int64_t last_time_ns_ = 0;
  CameraLinkCounters c_{};
  std::vector<std::uint8_t> rx_;   ///< one datagram (one byte more than a chunk: truncation shows)
  std::vector<std::uint8_t> got_;  ///< per chunk of the frame being collected: arrived
};

/// Hand-controller side: answers requests with frames.
class CameraServer {
 public:
  /// Binds host:port (port 0: any free port).
  CameraServer(const std::string& host, int port);
  int port() const { return sock_.local_port(); }
  /// Waits up to `timeout_ns` for a request; true and the request's id and sender when one came.
  bool wait_request(std::int64_t timeout_ns, std::uint32_t& request_id, sockaddr_in& from);
  /// Sends a grey frame (CV_8UC1, at most 65535 x 65535 and 65535 chunks; else InputError)
  /// in chunks of wire::kChunkPayloadMax bytes, pausing 50 us after every 8. `faults`
  /// (optional) applies the link's faults to the chunks (then flush(now_ns)).
  void send_frame(const cv::Mat& grey, std::uint32_t request_id, std::int64_t hand_time_ns, const sockaddr_in& to,
                  class FaultyLink* faults = nullptr, std::int64_t now_ns = 0);
  UdpSocket& socket() noexcept { return sock_; }

 private:
  UdpSocket sock_;
  std::uint32_t seq_ = 0;
  std::uint32_t frame_id_ = 0;
  std::vector<std::uint8_t> buf_;  ///< one datagram
};

/// CLOCK_MONOTONIC in nanoseconds.
std::int64_t monotonic_ns() noexcept;

}  // namespace vgrasp
