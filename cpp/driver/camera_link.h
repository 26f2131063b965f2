// The camera channel: the driver asks for a frame (a FrameRequest datagram), the hand
// controller's camera answers with the frame in chunks of at most wire::kChunkPayloadMax
// pixel bytes, each with its own CRC. A frame with a missing or corrupt chunk is dropped
// whole (the executor already treats a missing frame as a dropped one). Not real-time:
// used by the vision thread and by the emulator's camera thread.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include <opencv2/core.hpp>

#include "driver/link.h"
#include "driver/udp.h"

namespace vgrasp {

struct CameraLinkCounters {
  std::uint64_t requests = 0, frames = 0, incomplete = 0, timeouts = 0, bad_chunks = 0, stale_chunks = 0;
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
};

/// Hand-controller side: answers requests with frames.
class CameraServer {
 public:
  /// Binds host:port (port 0: any free port).
  CameraServer(const std::string& host, int port);
  int port() const { return sock_.local_port(); }
  /// Waits up to `timeout_ns` for a request; true and the request's id and sender when one came.
  bool wait_request(std::int64_t timeout_ns, std::uint32_t& request_id, sockaddr_in& from);
  /// Sends a grey frame (CV_8UC1, at most 65535 x 65535) in chunks. `faults` (optional)
  /// applies the link's faults to the chunks.
  void send_frame(const cv::Mat& grey, std::uint32_t request_id, std::int64_t hand_time_ns, const sockaddr_in& to,
                  class FaultyLink* faults = nullptr, std::int64_t now_ns = 0);
  UdpSocket& socket() noexcept { return sock_; }

 private:
  UdpSocket sock_;
  std::uint32_t seq_ = 0;
  std::uint32_t frame_id_ = 0;
};

/// CLOCK_MONOTONIC in nanoseconds.
std::int64_t monotonic_ns() noexcept;

}  // namespace vgrasp
