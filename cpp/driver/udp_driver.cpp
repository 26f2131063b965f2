#include "driver/udp_driver.h"

#include <sys/socket.h>
#include <sys/uio.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <ctime>

#include "core/errors.h"
#include "driver/camera_link.h"

namespace vgrasp {

UdpDriver::UdpDriver(const std::string& host, int port, std::int64_t max_age_ns, const wire::MacKey& key,
                     std::int64_t handshake_timeout_ns)
    : filter_(max_age_ns) {
  wire::crypto_init();
  sock_.connect(host, port);
  rcvbuf_ = sock_.set_receive_buffer(kReceiveBufferBytes);
  handshake(host + ":" + std::to_string(port), key, handshake_timeout_ns);
  int on = 1;  // where the kernel cannot stamp arrivals, they count as "now" (receive_one reports none)
  setsockopt(sock_.fd(), SOL_SOCKET, SO_TIMESTAMPNS, &on, sizeof on);
}

void UdpDriver::handshake(const std::string& where, const wire::MacKey& key, std::int64_t timeout_ns) {
  wire::Hello hello;
  wire::random_nonce(hello.client_nonce);
  std::array<std::uint8_t, wire::kHelloBytes> out{};
  const std::int64_t t0 = monotonic_ns();
  std::int64_t next_hello = t0;
  std::uint64_t other_version = 0, other_key = 0;
  std::uint8_t version_seen = 0;
  for (;;) {
    const std::int64_t now = monotonic_ns();
    if (now - t0 >= timeout_ns) break;
    if (now >= next_hello) {
      hello.h.seq = 0;
      hello.h.stamp_ns = now;
      const std::size_t n = wire::encode(hello, key, out.data());
      if (!sock_.send(out.data(), n)) (void)sock_.send(out.data(), n);  // a reported refusal: once more
      next_hello = now + kHelloRepeatNs;
    }
    sock_.wait_readable(std::min(next_hello, t0 + timeout_ns) - now);
    for (;;) {
      const long n = sock_.receive(rx_.data(), rx_.size());
      if (n < 0) break;
      const auto len = static_cast<std::size_t>(n);
      wire::HelloAck ack;
      const wire::DecodeError e = wire::decode(rx_.data(), len, key, ack);
      if (e == wire::DecodeError::BadVersion) {
        ++other_version;
        version_seen = wire::peek_version(rx_.data(), len);
      } else if (e == wire::DecodeError::BadMac) {
        ++other_key;
      }
      if (e != wire::DecodeError::Ok || ack.client_nonce != hello.client_nonce) continue;  // not ours
      session_ = wire::derive_session_key(key, ack.client_nonce, ack.server_nonce);
      return;
    }
  }
  const std::string ms = std::to_string(timeout_ns / 1'000'000);
  if (other_version > 0)
    throw InputError("driver: the hand controller at " + where + " speaks protocol version " +
                     std::to_string(version_seen) + "; this driver speaks version " + std::to_string(wire::kVersion) +
                     " (docs/protocol.md)");
  if (other_key > 0)
    throw InputError("driver: the hand controller at " + where +
                     " answered the handshake under another key: both ends need the same key file");
  // Nothing answered: like a silent hand (the loop's link timeout will say so). A random
  // session key that nobody else knows: nothing can be accepted.
  wire::Nonce a, b;
  wire::random_nonce(a);
  wire::random_nonce(b);
  session_ = wire::derive_session_key(key, a, b);
  handshake_failure_ = "no answer to the session handshake from " + where + " within " + ms + " ms: is a protocol-" +
                       std::to_string(wire::kVersion) +
                       " hand controller listening there, with the same key (or both --insecure)? A hand "
                       "controller ignores a new controller while another one's session is alive";
}

long UdpDriver::receive_one(std::int64_t& realtime_stamp_ns, bool& stamped) noexcept {
  stamped = false;
  iovec iov{rx_.data(), rx_.size()};
  alignas(cmsghdr) char control[CMSG_SPACE(sizeof(timespec))];
  msghdr msg{};
  msg.msg_iov = &iov;
  msg.msg_iovlen = 1;
  msg.msg_control = control;
  msg.msg_controllen = sizeof control;
  ssize_t n = recvmsg(sock_.fd(), &msg, MSG_DONTWAIT | MSG_TRUNC);
  if (n < 0 && errno == ECONNREFUSED)
    n = recvmsg(sock_.fd(), &msg, MSG_DONTWAIT | MSG_TRUNC);  // a reported refusal, not data
  if (n < 0) return -1;
  for (cmsghdr* c = CMSG_FIRSTHDR(&msg); c != nullptr; c = CMSG_NXTHDR(&msg, c)) {
    if (c->cmsg_level == SOL_SOCKET && c->cmsg_type == SCM_TIMESTAMPNS) {
      timespec ts{};
      std::memcpy(&ts, CMSG_DATA(c), sizeof ts);
      realtime_stamp_ns = static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
      stamped = true;
    }
  }
  return static_cast<long>(n);
}

bool UdpDriver::receive(HandState& out, std::int64_t now_ns) noexcept {
  bool got = false;
  wire::State s;
  // The kernel stamps arrivals with CLOCK_REALTIME. Each stamp is read as how long ago the
  // datagram came and moved onto the loop's clock (`now_ns`), so a datagram that came on
  // time while this thread slept is not late, and a step of the wall clock changes nothing.
  timespec rt{};
  clock_gettime(CLOCK_REALTIME, &rt);
  const std::int64_t real_now = static_cast<std::int64_t>(rt.tv_sec) * 1'000'000'000 + rt.tv_nsec;
  for (int i = 0; i < kMaxDrain; ++i) {
    std::int64_t stamp = 0;
    bool stamped = false;
    const long n = receive_one(stamp, stamped);
    if (n < 0) break;
    if (static_cast<std::size_t>(n) > rx_.size()) {  // truncated: larger than any state
      filter_.count_decode_error(wire::DecodeError::WrongSize);
      continue;
    }
    const std::int64_t ago = stamped ? real_now - stamp : 0;
    const std::int64_t arrival = now_ns - (ago > 0 ? ago : 0);
    const wire::DecodeError e = wire::decode(rx_.data(), static_cast<std::size_t>(n), session_, s);
    if (e != wire::DecodeError::Ok) {
      filter_.count_decode_error(e);
      continue;
    }
    if (filter_.check(s.h.seq, s.h.stamp_ns, arrival) != wire::Verdict::Accepted) continue;
    out.hand_time_ns = s.hand_time_ns;
    out.status = s.status;
    out.late_steps = s.late_steps;
    out.command_seq = s.command_seq;
    for (std::size_t f = 0; f < 4; ++f)
      for (std::size_t j = 0; j < 4; ++j) out.q[f][j] = s.joints[4 * f + j];
    out.touch_n = s.touch_n;
    out.lift_mm = s.lift_mm;
    out.age_ns = filter_.age_ns(s.h.stamp_ns, now_ns);
    got = true;
  }
  return got;
}

void UdpDriver::send(const HandCommand& c, std::int64_t now_ns) noexcept {
  wire::Command w;
  w.h.seq = ++seq_;
  w.h.stamp_ns = now_ns;
  w.mode = c.mode;
  w.heartbeat = c.heartbeat;
  for (std::size_t f = 0; f < 4; ++f)
    for (std::size_t j = 0; j < 4; ++j) w.joints[4 * f + j] = c.q[f][j];
  w.lift_mm = c.lift_mm;
  const std::size_t n = wire::encode(w, session_, tx_.data());
  if (!sock_.send(tx_.data(), n)) ++send_failures_;
}

}  // namespace vgrasp
