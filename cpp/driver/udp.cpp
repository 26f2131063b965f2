#include "driver/udp.h"

#include <arpa/inet.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <ctime>
#include <utility>

#include "core/errors.h"

namespace vgrasp {

namespace {

std::string where(const std::string& host, int port) { return host + ":" + std::to_string(port); }

/// An IPv4 address (dotted quad, or "localhost") and port; throws InputError.
sockaddr_in address(const std::string& host, int port, int min_port) {
  if (port < min_port || port > 65535)
    throw InputError("udp: port of " + where(host, port) + " must be within " + std::to_string(min_port) + "..65535");
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<std::uint16_t>(port));
  const std::string h = host == "localhost" ? "127.0.0.1" : host;
  if (inet_pton(AF_INET, h.c_str(), &a.sin_addr) != 1)
    throw InputError("udp: '" + host + "' is not an IPv4 address (a.b.c.d) or localhost");
  return a;
}

[[noreturn]] void refused(const char* what, const std::string& host, int port, int err) {
  throw Error(std::string("udp: cannot ") + what + " " + where(host, port) + ": " + std::strerror(err));
}

}  // namespace

UdpEndpoint parse_udp_url(const std::string& url) {
  const std::string scheme = "udp://";
  const auto bad = [&](const std::string& why) {
    return InputError("driver: '" + url + "' is not udp://HOST:PORT (" + why + ")");
  };
  if (url.compare(0, scheme.size(), scheme) != 0) throw bad("expected the udp:// scheme");
  const std::string rest = url.substr(scheme.size());
  const std::size_t colon = rest.rfind(':');
  if (colon == std::string::npos || colon == 0) throw bad("expected HOST:PORT");
  UdpEndpoint e;
  e.host = rest.substr(0, colon);
  const std::string port = rest.substr(colon + 1);
  if (port.empty() || port.size() > 5 || port.find_first_not_of("0123456789") != std::string::npos)
    throw bad("the port must be a number within 1..65535");
  e.port = std::stoi(port);
  if (e.port < 1 || e.port > 65535) throw bad("the port must be a number within 1..65535");
  in_addr a{};
  if (e.host != "localhost" && inet_pton(AF_INET, e.host.c_str(), &a) != 1)
    throw bad("the host must be an IPv4 address or localhost");
  return e;
}

UdpSocket::UdpSocket() {
  fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (fd_ < 0) throw Error(std::string("udp: cannot create a socket: ") + std::strerror(errno));
}

UdpSocket::~UdpSocket() {
  if (fd_ >= 0) ::close(fd_);
}

UdpSocket::UdpSocket(UdpSocket&& o) noexcept : fd_(std::exchange(o.fd_, -1)) {}

UdpSocket& UdpSocket::operator=(UdpSocket&& o) noexcept {
  if (this != &o) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = std::exchange(o.fd_, -1);
  }
  return *this;
}

void UdpSocket::bind(const std::string& host, int port) {
  const sockaddr_in a = address(host, port, 0);
  if (::bind(fd_, reinterpret_cast<const sockaddr*>(&a), sizeof a) != 0) refused("bind", host, port, errno);
}

void UdpSocket::connect(const std::string& host, int port) {
  const sockaddr_in a = address(host, port, 1);
  if (::connect(fd_, reinterpret_cast<const sockaddr*>(&a), sizeof a) != 0) refused("connect to", host, port, errno);
}

int UdpSocket::local_port() const {
  sockaddr_in a{};
  socklen_t len = sizeof a;
  if (::getsockname(fd_, reinterpret_cast<sockaddr*>(&a), &len) != 0)
    throw Error(std::string("udp: cannot read the socket's address: ") + std::strerror(errno));
  return ntohs(a.sin_port);
}

int UdpSocket::set_receive_buffer(int bytes) noexcept {
  // SO_RCVBUFFORCE passes net.core.rmem_max but needs CAP_NET_ADMIN; SO_RCVBUF is capped.
  if (::setsockopt(fd_, SOL_SOCKET, SO_RCVBUFFORCE, &bytes, sizeof bytes) != 0)
    (void)::setsockopt(fd_, SOL_SOCKET, SO_RCVBUF, &bytes, sizeof bytes);
  int got = 0;
  socklen_t len = sizeof got;
  if (::getsockopt(fd_, SOL_SOCKET, SO_RCVBUF, &got, &len) != 0) return -1;
  return got;
}

bool UdpSocket::send(const std::uint8_t* data, std::size_t n) noexcept {
  const ssize_t r = ::send(fd_, data, n, MSG_DONTWAIT | MSG_NOSIGNAL);
  return r == static_cast<ssize_t>(n);
}

bool UdpSocket::send_to(const std::uint8_t* data, std::size_t n, const sockaddr_in& to) noexcept {
  const ssize_t r =
      ::sendto(fd_, data, n, MSG_DONTWAIT | MSG_NOSIGNAL, reinterpret_cast<const sockaddr*>(&to), sizeof to);
  return r == static_cast<ssize_t>(n);
}

long UdpSocket::receive(std::uint8_t* buf, std::size_t cap, sockaddr_in* from) noexcept {
  // A pending error (ECONNREFUSED: an ICMP "port unreachable" for something we sent) is
  // reported once and cleared; a datagram may still be queued behind it, so try again.
  for (int attempt = 0; attempt < 3; ++attempt) {
    socklen_t len = sizeof(sockaddr_in);
    const ssize_t r = ::recvfrom(fd_, buf, cap, MSG_DONTWAIT | MSG_TRUNC, reinterpret_cast<sockaddr*>(from),
                                 from != nullptr ? &len : nullptr);
    if (r >= 0) return static_cast<long>(r);
    if (errno != ECONNREFUSED && errno != EINTR) return -1;
  }
  return -1;
}

bool UdpSocket::wait_readable(std::int64_t timeout_ns) noexcept {
  const auto now = [] {
    timespec t{};
    clock_gettime(CLOCK_MONOTONIC, &t);
    return static_cast<std::int64_t>(t.tv_sec) * 1000000000 + t.tv_nsec;
  };
  const std::int64_t deadline = now() + (timeout_ns > 0 ? timeout_ns : 0);
  for (;;) {
    const std::int64_t left = deadline - now();
    pollfd p{fd_, POLLIN, 0};
    timespec ts{static_cast<time_t>(left > 0 ? left / 1000000000 : 0),
                static_cast<long>(left > 0 ? left % 1000000000 : 0)};
    const int r = ::ppoll(&p, 1, &ts, nullptr);
    if (r > 0 && (p.revents & POLLIN) != 0) return true;
    if (r < 0 && errno != EINTR) return false;
    if (r > 0 && (p.revents & POLLERR) != 0) {
      // A pending ECONNREFUSED wakes poll without data: clear it and wait on.
      int err = 0;
      socklen_t len = sizeof err;
      (void)::getsockopt(fd_, SOL_SOCKET, SO_ERROR, &err, &len);
    } else if (r > 0) {
      return false;  // POLLHUP / POLLNVAL: nothing will come
    }
    if (left <= 0) return false;
  }
}

}  // namespace vgrasp
