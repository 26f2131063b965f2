#include "driver/camera_link.h"

#include <poll.h>
#include <time.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "core/errors.h"
#include "driver/fault.h"
#include "driver/protocol.h"

namespace vgrasp {

namespace {

/// The client's receive buffer: a 640 x 480 frame (about 460 kB of kernel buffers on
/// loopback) several times over, so a receiver that is descheduled for a while loses nothing.
constexpr int kClientReceiveBuffer = 4 << 20;
/// The server's pacing: after every kPaceChunks chunks it pauses kPaceGapNs, so that a
/// receiver with a small buffer (SO_RCVBUF capped by net.core.rmem_max) gets time to drain.
constexpr int kPaceChunks = 8;
constexpr long kPaceGapNs = 50'000;

void sleep_ns(long ns) noexcept {
  timespec t{0, ns};
  while (::nanosleep(&t, &t) != 0 && errno == EINTR) {
  }
}

}  // namespace

std::int64_t monotonic_ns() noexcept {
  timespec t{};
  ::clock_gettime(CLOCK_MONOTONIC, &t);
  return static_cast<std::int64_t>(t.tv_sec) * 1'000'000'000 + t.tv_nsec;
}

// --- client ------------------------------------------------------------------------------

CameraClient::CameraClient(const std::string& host, int port)
    : rx_(wire::kChunkMaxBytes + 1), got_(65536) {
  sock_.connect(host, port);
  sock_.set_receive_buffer(kClientReceiveBuffer);
}

std::optional<cv::Mat> CameraClient::capture(std::int64_t timeout_ns) {
  const std::int64_t deadline = monotonic_ns() + std::max<std::int64_t>(timeout_ns, 0);
  ++c_.requests;
  if (next_request_ == 0) next_request_ = 1;  // 0 is never a request id
  const std::uint32_t id = next_request_++;

  wire::FrameRequest req;
  req.h.seq = seq_++;
  req.h.stamp_ns = monotonic_ns();
  req.request_id = id;
  std::uint8_t out[wire::kFrameRequestBytes];
  const std::size_t n_out = wire::encode(req, out);
  // A refused send reports an earlier datagram's ICMP error and clears it: try once more.
  if (!sock_.send(out, n_out) && !sock_.send(out, n_out)) {
    ++c_.timeouts;
    return std::nullopt;
  }

  cv::Mat frame;
  std::uint32_t frame_id = 0;
  std::uint16_t count = 0;
  std::uint32_t chunks = 0;
  std::uint64_t bytes = 0;
  wire::FrameChunkHeader ch;
  const std::uint8_t* payload = nullptr;
  for (;;) {
    const long n = sock_.receive(rx_.data(), rx_.size());
    if (n < 0) {
      const std::int64_t left = deadline - monotonic_ns();
      if (left <= 0) break;
      sock_.wait_readable(left);
      continue;
    }
    if (static_cast<std::size_t>(n) > rx_.size() - 1 ||
        wire::decode(rx_.data(), static_cast<std::size_t>(n), ch, payload) != wire::DecodeError::Ok) {
      ++c_.bad_chunks;
      continue;
    }
    if (ch.request_id != id) {
      ++c_.stale_chunks;
      continue;
    }
    if (frame.empty()) {
      frame_id = ch.frame_id;
      count = ch.chunk_count;
      frame.create(ch.height, ch.width, CV_8UC1);
      std::fill(got_.begin(), got_.begin() + count, std::uint8_t{0});
    } else if (ch.frame_id != frame_id || ch.chunk_count != count || ch.width != frame.cols ||
               ch.height != frame.rows) {
      ++c_.bad_chunks;  // disagrees with the frame's first chunk
      continue;
    }
    if (got_[ch.chunk_index] != 0) {
      ++c_.stale_chunks;  // a copy of a chunk already in
      continue;
    }
    got_[ch.chunk_index] = 1;
    std::memcpy(frame.data + ch.offset, payload, ch.length);
    bytes += ch.length;
    if (++chunks == count) {
      if (bytes != frame.total()) break;  // the chunks do not cover the frame
      ++c_.frames;
      last_time_ns_ = ch.hand_time_ns;
      return frame;
    }
  }
  if (chunks > 0)
    ++c_.incomplete;
  else
    ++c_.timeouts;
  return std::nullopt;
}

// --- server ------------------------------------------------------------------------------

CameraServer::CameraServer(const std::string& host, int port) : buf_(wire::kChunkMaxBytes + 1) {
  sock_.bind(host, port);
}

bool CameraServer::wait_request(std::int64_t timeout_ns, std::uint32_t& request_id, sockaddr_in& from) {
  const std::int64_t deadline = monotonic_ns() + std::max<std::int64_t>(timeout_ns, 0);
  wire::FrameRequest req;
  for (;;) {
    sockaddr_in sender{};
    const long n = sock_.receive(buf_.data(), buf_.size(), &sender);
    if (n < 0) {
      const std::int64_t left = deadline - monotonic_ns();
      if (left <= 0) return false;
      sock_.wait_readable(left);
      continue;
    }
    if (wire::decode(buf_.data(), static_cast<std::size_t>(n), req) != wire::DecodeError::Ok) continue;
    request_id = req.request_id;
    from = sender;
    return true;
  }
}

void CameraServer::send_frame(const cv::Mat& grey, std::uint32_t request_id, std::int64_t hand_time_ns,
                              const sockaddr_in& to, FaultyLink* faults, std::int64_t now_ns) {
  if (grey.type() != CV_8UC1 || grey.dims != 2 || grey.empty() || grey.cols > 65535 || grey.rows > 65535)
    throw InputError("camera link: expected a non-empty 8-bit grey image of at most 65535 x 65535 px");
  const std::uint64_t total = grey.total();
  const std::uint64_t count = (total + wire::kChunkPayloadMax - 1) / wire::kChunkPayloadMax;
  if (count > 65535)
    throw InputError("camera link: a frame of " + std::to_string(grey.cols) + " x " + std::to_string(grey.rows) +
                     " px needs more than 65535 chunks");
  const cv::Mat pixels = grey.isContinuous() ? grey : grey.clone();

  wire::FrameChunkHeader ch;
  ch.request_id = request_id;
  ch.frame_id = ++frame_id_;
  ch.width = static_cast<std::uint16_t>(grey.cols);
  ch.height = static_cast<std::uint16_t>(grey.rows);
  ch.chunk_count = static_cast<std::uint16_t>(count);
  ch.hand_time_ns = hand_time_ns;
  for (std::uint64_t i = 0; i < count; ++i) {
    const std::uint64_t offset = i * wire::kChunkPayloadMax;
    ch.h.seq = seq_++;
    ch.h.stamp_ns = monotonic_ns();
    ch.chunk_index = static_cast<std::uint16_t>(i);
    ch.offset = static_cast<std::uint32_t>(offset);
    ch.length = static_cast<std::uint32_t>(std::min<std::uint64_t>(wire::kChunkPayloadMax, total - offset));
    const std::size_t n = wire::encode(ch, pixels.data + offset, buf_.data());
    if (faults != nullptr) {
      faults->send_to(buf_.data(), n, to, now_ns);
    } else if (!sock_.send_to(buf_.data(), n, to) && (errno == EAGAIN || errno == EWOULDBLOCK)) {
      // Our own send buffer is full: wait for room (briefly) and try once more.
      pollfd p{sock_.fd(), POLLOUT, 0};
      (void)::poll(&p, 1, 5);
      (void)sock_.send_to(buf_.data(), n, to);
    }
    if ((i + 1) % kPaceChunks == 0 && i + 1 < count) sleep_ns(kPaceGapNs);
  }
  if (faults != nullptr) faults->flush(now_ns);
}

}  // namespace vgrasp
