// The hand driver: what the real-time loop needs of a hand controller. Once per cycle
// the loop takes the newest state that arrived and sends the next command. Two
// implementations ship: SimDriver (the MuJoCo plant in-process, in lockstep) and
// UdpDriver (a hand controller speaking docs/protocol.md). A site with a real hand
// implements this interface for its I/O (docs/driver.md says what that takes).
//
// Both calls run inside the real-time cycle: they must not allocate, lock, block or make
// system calls other than the I/O itself, and must not throw.
#pragma once

#include <array>
#include <cstdint>

#include "driver/link.h"
#include "driver/protocol.h"
#include "hand/kinematics.h"

namespace vgrasp {

struct HandState {
  std::int64_t hand_time_ns = 0;  ///< the hand controller's time of the readings
  std::uint32_t status = 0;       ///< wire::StatusBits
  std::uint32_t late_steps = 0;
  std::uint32_t command_seq = 0;
  std::array<JointVec, 4> q{};      ///< rad
  std::array<double, 4> touch_n{};  ///< N
  double lift_mm = 0;
  /// The state's estimated age at the loop's `now_ns` of the receive() call that returned
  /// it: how long ago the hand took these readings, on the loop's clock (UdpDriver: from
  /// the link filter's clock model; SimDriver: 0, the plant steps in lockstep).
  std::int64_t age_ns = 0;
};

struct HandCommand {
  wire::Mode mode = wire::Mode::Hold;
  std::uint32_t heartbeat = 0;
  std::array<JointVec, 4> q{};  ///< set-points, rad
  double lift_mm = 0;
};

class HandDriver {
 public:
  virtual ~HandDriver() = default;
  /// Takes in what arrived since the last call (a bounded amount of it); true when a new
  /// valid state came, which is then in `out` (the newest one). `now_ns`: the loop's clock.
  virtual bool receive(HandState& out, std::int64_t now_ns) noexcept = 0;
  /// Sends the command for this cycle.
  virtual void send(const HandCommand& c, std::int64_t now_ns) noexcept = 0;
  /// What became of every state datagram received. The loop's degraded-link rule reads
  /// `accepted` (valid states per cycle), so a driver must count each valid state it took.
  virtual const wire::LinkCounters& counters() const noexcept = 0;
  /// The hand is unusable (a fault of the driver's own: the simulation diverged, the
  /// electronics reported an error). Checked every cycle: a safety stop (hand fault).
  virtual bool faulted() const noexcept { return false; }
  /// Commands send() could not pass on, counted since the start. Repeated failures (a
  /// failure in send_fail_cycles cycles in a row) are a safety stop.
  virtual std::uint64_t send_failures() const noexcept { return 0; }
  virtual const char* name() const noexcept = 0;
};

}  // namespace vgrasp
