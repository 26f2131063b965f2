// The command limiter: the last word on every set-point before it is sent. Once per
// cycle it takes the set-point the loop wants (the executor's, a clamp's, the safe
// state's) and moves the commanded joint and lift positions toward it within:
//   - position limits: each joint inside [lo, hi] (the hand's joint range less the
//     margin), the lift inside [lift_min, lift_max];
//   - velocity limits:     |q[k] - q[k-1]| / dt            <= v_max   (rad/s; lift mm/s)
//   - acceleration limits: |v[k] - v[k-1]| / dt            <= a_max   (rad/s^2; lift mm/s^2)
//   - jerk limits:         an acceleration in the direction of motion grows by at most
//     j_max * dt per cycle (rad/s^3): speeding up is smooth. Slowing down is bounded by
//     a_max only, so braking (to a target, to a stop) is never delayed by the jerk limit.
// Velocity, acceleration and position limits hold in every cycle whatever the targets
// (tests/cpp/driver/test_rt_loop.cpp checks it over 10^5 random cycles). The motion
// toward a target slows in time to stop on it (a braking curve at a_max / 2), and never
// runs faster than it could stop at the end of the range, so the position limits hold
// even for a target that moves and stops at them. Allocation-free, noexcept, bounded: 17 scalar updates per cycle.
#pragma once

#include <array>
#include <cstdint>

#include "hand/kinematics.h"

namespace vgrasp {

struct AxisLimits {
  double lo = -1e9, hi = 1e9;  ///< position
  double v_max = 1e9;          ///< per second
  double a_max = 1e9;          ///< per second^2
  double j_max = 1e12;         ///< per second^3 (jerk; braking is exempt)
};

/// One axis: position, velocity and acceleration of the commanded value.
struct AxisState {
  double p = 0, v = 0, a = 0;
};

/// Moves `st` one step of `dt` seconds toward `target` within `lim`, at most `v_cap` fast
/// (a speed above it slows down at a_max). Returns true when the step differs from simply
/// jumping to the (position-clamped) target.
bool limit_axis(AxisState& st, double target, const AxisLimits& lim, double dt, double v_cap) noexcept;

struct CommandLimits {
  std::array<std::array<AxisLimits, 4>, 4> joint{};  ///< [finger][joint], rad
  AxisLimits lift{};                                 ///< mm
};

class CommandLimiter {
 public:
  CommandLimiter() = default;
  CommandLimiter(const CommandLimits& lim, double dt) noexcept : lim_(lim), dt_(dt) {}

  /// Starts from a pose at rest (the measured one, when a run starts).
  void reset(const std::array<JointVec, 4>& q, double lift_mm) noexcept;
  bool initialised() const noexcept { return init_; }
  /// One cycle toward the targets; writes the limited command into q_out / lift_out.
  /// `lift_speed_cap` lowers the lift's speed limit for this step (the safe state's slow lowering).
  void step(const std::array<JointVec, 4>& q_target, double lift_target, std::array<JointVec, 4>& q_out,
            double& lift_out, double lift_speed_cap = 1e300) noexcept;
  /// Every axis at rest (velocity and acceleration zero).
  bool at_rest() const noexcept;
  /// Cycles in which the limiter changed anything, and in which braking set the jerk limit aside.
  std::uint64_t limited_cycles() const noexcept { return limited_; }
  const CommandLimits& limits() const noexcept { return lim_; }
  const AxisState& joint(std::size_t f, std::size_t j) const noexcept { return q_[f][j]; }
  const AxisState& lift() const noexcept { return lift_; }

 private:
  CommandLimits lim_{};
  double dt_ = 1e-3;
  bool init_ = false;
  std::array<std::array<AxisState, 4>, 4> q_{};
  AxisState lift_{};
  std::uint64_t limited_ = 0;
};

}  // namespace vgrasp
