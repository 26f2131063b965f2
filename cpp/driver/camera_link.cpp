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

// --- reassembly --------------------------------------------------------------------------

FrameAssembler::FrameAssembler(int max_width, int max_height) : max_w_(max_width), max_h_(max_height) {
  if (max_width < 1 || max_height < 1 || max_width > 65535 || max_height > 65535)
    throw InputError("camera link: the frame size limit must be 1..65535 px each way");
  const std::size_t bytes = static_cast<std::size_t>(max_width) * static_cast<std::size_t>(max_height);
  buf_.assign(bytes, 0);
  got_.assign((bytes + wire::kChunkPayloadMax - 1) / wire::kChunkPayloadMax, 0);
}

void FrameAssembler::begin(std::uint32_t request_id) noexcept {
  request_ = request_id;
  started_ = false;
  chunks_ = 0;
  w_ = h_ = 0;
}

FrameAssembler::Offer FrameAssembler::offer(const wire::FrameChunkHeader& ch, const std::uint8_t* payload) noexcept {
  if (ch.request_id != request_) return Offer::Stale;
  if (ch.width > max_w_ || ch.height > max_h_) return Offer::Bad;  // larger than the configured camera
  const std::uint64_t total = static_cast<std::uint64_t>(ch.width) * ch.height;
  const std::uint64_t count = (total + wire::kChunkPayloadMax - 1) / wire::kChunkPayloadMax;
  const std::uint64_t offset = static_cast<std::uint64_t>(ch.chunk_index) * wire::kChunkPayloadMax;
  // The one tiling the protocol allows: no overlap, no gap.
  if (count != ch.chunk_count || offset != ch.offset || offset >= total ||
      ch.length != std::min<std::uint64_t>(wire::kChunkPayloadMax, total - offset))
    return Offer::Bad;
  if (!started_) {
    started_ = true;
    frame_id_ = ch.frame_id;
    w_ = ch.width;
    h_ = ch.height;
    count_ = ch.chunk_count;
    hand_time_ns_ = ch.hand_time_ns;
    std::fill(got_.begin(), got_.begin() + count_, std::uint8_t{0});
  } else if (ch.frame_id != frame_id_ || ch.width != w_ || ch.height != h_ || ch.hand_time_ns != hand_time_ns_) {
    return Offer::Bad;  // disagrees with the frame's first chunk
  }
  if (got_[ch.chunk_index] != 0) return Offer::Duplicate;
  got_[ch.chunk_index] = 1;
  std::memcpy(buf_.data() + offset, payload, ch.length);
  return ++chunks_ == count_ ? Offer::Complete : Offer::Taken;
}

// --- client ------------------------------------------------------------------------------

CameraClient::CameraClient(const std::string& host, int port, const wire::MacKey& session, int max_width,
                           int max_height)
    : key_(session), rx_(wire::kChunkMaxBytes + 1), asm_(max_width, max_height) {
  wire::crypto_init();
  const int bytes = max_width * max_height;
  for (cv::Mat& m : out_) m.create(1, bytes, CV_8UC1);
  sock_.connect(host, port);
  sock_.set_receive_buffer(kClientReceiveBuffer);
}

std::size_t CameraClient::buffer_bytes() const noexcept {
  return asm_.capacity_bytes() + out_[0].total() + out_[1].total() + rx_.capacity();
}

std::optional<cv::Mat> CameraClient::capture(std::int64_t timeout_ns) {
  const std::int64_t deadline = monotonic_ns() + std::max<std::int64_t>(timeout_ns, 0);
  ++c_.requests;
  if (next_request_ == 0) next_request_ = 1;  // 0 is never a request id
  const std::uint32_t id = next_request_++;

  wire::FrameRequest req;
  req.h.seq = ++seq_;
  req.h.stamp_ns = monotonic_ns();
  req.request_id = id;
  std::uint8_t out[wire::kFrameRequestBytes];
  const std::size_t n_out = wire::encode(req, key_, out);
  // A refused send reports an earlier datagram's ICMP error and clears it: try once more.
  if (!sock_.send(out, n_out) && !sock_.send(out, n_out)) {
    ++c_.timeouts;
    return std::nullopt;
  }

  asm_.begin(id);
  wire::FrameChunkHeader ch;
  const std::uint8_t* payload = nullptr;
  for (;;) {
    // The deadline is checked on every datagram: a flood cannot hold capture() past it.
    const std::int64_t left = deadline - monotonic_ns();
    if (left <= 0) break;
    const long n = sock_.receive(rx_.data(), rx_.size());
    if (n < 0) {
      sock_.wait_readable(left);
      continue;
    }
    if (static_cast<std::size_t>(n) > rx_.size() - 1 ||
        wire::decode(rx_.data(), static_cast<std::size_t>(n), key_, ch, payload) != wire::DecodeError::Ok) {
      ++c_.bad_chunks;
      continue;
    }
    const FrameAssembler::Offer o = asm_.offer(ch, payload);
    if (o == FrameAssembler::Offer::Stale || o == FrameAssembler::Offer::Duplicate) {
      ++c_.stale_chunks;
      continue;
    }
    if (o == FrameAssembler::Offer::Bad) {
      ++c_.bad_chunks;
      continue;
    }
    if (o != FrameAssembler::Offer::Complete) continue;
    ++c_.frames;
    last_time_ns_ = asm_.hand_time_ns();
    const int bytes = asm_.width() * asm_.height();
    // A buffer the caller no longer holds (only ours refers to it), else a copy.
    for (std::size_t k = 0; k < out_.size(); ++k) {
      cv::Mat& b = out_[(next_out_ + k) % out_.size()];
      if (b.u != nullptr && b.u->refcount == 1) {
        next_out_ = (next_out_ + k + 1) % out_.size();
        std::memcpy(b.data, asm_.pixels(), static_cast<std::size_t>(bytes));
        return b.colRange(0, bytes).reshape(1, asm_.height());
      }
    }
    ++c_.copies;
    return cv::Mat(asm_.height(), asm_.width(), CV_8UC1, const_cast<std::uint8_t*>(asm_.pixels())).clone();
  }
  if (asm_.chunks_in() > 0)
    ++c_.incomplete;
  else
    ++c_.timeouts;
  return std::nullopt;
}

// --- server ------------------------------------------------------------------------------

CameraServer::CameraServer(const std::string& host, int port) : buf_(wire::kChunkMaxBytes + 1) {
  wire::crypto_init();
  sock_.bind(host, port);
}

void CameraServer::set_session(const wire::MacKey& key, const sockaddr_in& controller) {
  std::lock_guard<std::mutex> lock(m_);
  have_session_ = true;
  ++session_gen_;
  key_ = key;
  controller_ = controller.sin_addr;
}

void CameraServer::clear_session() {
  std::lock_guard<std::mutex> lock(m_);
  have_session_ = false;
  ++session_gen_;
}

CameraServerCounters CameraServer::counters() const {
  std::lock_guard<std::mutex> lock(m_);
  return c_;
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
    std::lock_guard<std::mutex> lock(m_);
    if (seen_gen_ != session_gen_) {  // a new session: a new pin, a new sequence
      seen_gen_ = session_gen_;
      have_pin_ = false;
      last_seq_ = 0;
    }
    const bool ok =
        have_session_ && sender.sin_addr.s_addr == controller_.s_addr &&
        (!have_pin_ || (sender.sin_port == pin_.sin_port && sender.sin_addr.s_addr == pin_.sin_addr.s_addr)) &&
        static_cast<std::size_t>(n) <= buf_.size() - 1 &&
        wire::decode(buf_.data(), static_cast<std::size_t>(n), key_, req) == wire::DecodeError::Ok &&
        (!have_pin_ ? req.h.seq != 0 : static_cast<std::int32_t>(req.h.seq - last_seq_) > 0);
    if (!ok) {
      ++c_.ignored;  // no answer, nothing changes
      continue;
    }
    have_pin_ = true;
    pin_ = sender;
    last_seq_ = req.h.seq;
    reply_key_ = key_;
    ++c_.requests;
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
    const std::size_t n = wire::encode(ch, pixels.data + offset, reply_key_, buf_.data());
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
