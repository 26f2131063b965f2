// A UDP socket for the control and camera channels: non-blocking, IPv4, no allocation
// after construction. Errors at set-up throw vgrasp::InputError (bad address) or
// vgrasp::Error (the system refused); errors while sending or receiving are reported
// through return values so the real-time cycle never throws.
#pragma once

#include <netinet/in.h>

#include <cstddef>
#include <cstdint>
#include <string>

namespace vgrasp {

struct UdpEndpoint {
  std::string host = "127.0.0.1";
  int port = 0;
};

/// Parses "udp://HOST:PORT" (HOST an IPv4 address or "localhost"). Throws InputError.
UdpEndpoint parse_udp_url(const std::string& url);

class UdpSocket {
 public:
  UdpSocket();  ///< an unbound socket (the kernel picks a port on first send)
  ~UdpSocket();
  UdpSocket(const UdpSocket&) = delete;
  UdpSocket& operator=(const UdpSocket&) = delete;
  UdpSocket(UdpSocket&& o) noexcept;
  UdpSocket& operator=(UdpSocket&& o) noexcept;

  /// Binds to host:port (port 0: any free port, see local_port()). Throws Error.
  void bind(const std::string& host, int port);
  /// Sets the default destination (send() without an address). Throws InputError / Error.
  void connect(const std::string& host, int port);
  int local_port() const;
  /// Asks for a receive buffer of `bytes` (SO_RCVBUFFORCE, which needs CAP_NET_ADMIN, else
  /// SO_RCVBUF, capped by net.core.rmem_max); returns what getsockopt reports (Linux
  /// reports twice what it was asked, for its bookkeeping), -1 on error.
  int set_receive_buffer(int bytes) noexcept;

  /// Sends one datagram to the connected peer; false when the kernel refused it (also
  /// ECONNREFUSED: an earlier datagram met a closed port; this one was not sent, and the
  /// error is cleared, so the next send goes out).
  bool send(const std::uint8_t* data, std::size_t n) noexcept;
  bool send_to(const std::uint8_t* data, std::size_t n, const sockaddr_in& to) noexcept;
  /// Reads one pending datagram without waiting: its size, or -1 when none is pending
  /// (or on error). `from` receives the sender's address when non-null. A datagram larger
  /// than `cap` is truncated and reported with its true size (> cap). A pending
  /// ECONNREFUSED is skipped, so it never hides a datagram queued behind it.
  long receive(std::uint8_t* buf, std::size_t cap, sockaddr_in* from = nullptr) noexcept;
  /// Waits up to `timeout_ns` for a datagram to become readable (not for the real-time
  /// path; a pending ECONNREFUSED is cleared and the wait goes on). Returns true when one
  /// is pending.
  bool wait_readable(std::int64_t timeout_ns) noexcept;

  int fd() const noexcept { return fd_; }

 private:
  int fd_ = -1;
};

}  // namespace vgrasp
