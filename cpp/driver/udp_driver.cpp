#include "driver/udp_driver.h"

#include <sys/socket.h>
#include <sys/uio.h>

#include <cerrno>
#include <cstring>
#include <ctime>

namespace vgrasp {

UdpDriver::UdpDriver(const std::string& host, int port, std::int64_t max_age_ns) : filter_(max_age_ns) {
  sock_.connect(host, port);
  sock_.set_receive_buffer(1 << 20);
  int on = 1;  // where the kernel cannot stamp arrivals, they count as "now" (receive_one reports none)
  setsockopt(sock_.fd(), SOL_SOCKET, SO_TIMESTAMPNS, &on, sizeof on);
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
  if (n < 0 && errno == ECONNREFUSED) n = recvmsg(sock_.fd(), &msg, MSG_DONTWAIT | MSG_TRUNC);  // a reported refusal, not data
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
    const std::int64_t ago = stamped ? real_now - stamp : 0;
    const std::int64_t arrival = now_ns - (ago > 0 ? ago : 0);
    const wire::DecodeError e = wire::decode(rx_.data(), static_cast<std::size_t>(n), s);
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
  const std::size_t n = wire::encode(w, tx_.data());
  if (!sock_.send(tx_.data(), n)) ++send_failures_;
}

}  // namespace vgrasp
