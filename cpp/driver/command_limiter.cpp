#include "driver/command_limiter.h"

#include <algorithm>
#include <cmath>

namespace vgrasp {

namespace {
double sgn(double x) noexcept { return x > 0 ? 1.0 : (x < 0 ? -1.0 : 0.0); }
}  // namespace

namespace {
/// The fastest speed toward a point `d` away from which a deceleration of `brake` stops on
/// it in steps of dt, never passing it in one step.
double stop_speed(double d, double brake, double dt) noexcept {
  d = std::max(0.0, d);
  return std::min(std::sqrt(2.0 * brake * d), d / dt);
}
}  // namespace

bool limit_axis(AxisState& st, double target, const AxisLimits& lim, double dt, double v_cap) noexcept {
  const double x = std::clamp(target, lim.lo, lim.hi);
  const double e = x - st.p;
  const double v_max = std::min(lim.v_max, v_cap);
  // The fastest speed toward the target from which a deceleration of a_max / 2 stops on
  // it (half the limit: the discrete steps need the rest), never over v_max -- and, were
  // the target to move on, from which the axis still stops at the end of its range.
  const double brake = 0.5 * lim.a_max;
  double mag = std::min(v_max, stop_speed(std::abs(e), brake, dt));
  mag = std::min(mag, stop_speed(e > 0 ? lim.hi - st.p : st.p - lim.lo, brake, dt));
  const double v_des = sgn(e) * mag;
  double a_des = (v_des - st.v) / dt;
  // The jerk limit smooths speeding up: an acceleration in the direction of motion (or
  // from rest) grows by at most j_max * dt per cycle. Slowing down is never held back
  // by it (only by a_max), so the jerk limit cannot make the command overshoot.
  const bool speeding_up = st.v == 0 ? a_des != 0 : sgn(a_des) == sgn(st.v);
  if (speeding_up && std::abs(a_des) > std::abs(st.a)) {
    const double grow = sgn(st.a) == sgn(a_des) ? std::abs(st.a) + lim.j_max * dt : lim.j_max * dt;
    a_des = sgn(a_des) * std::min(std::abs(a_des), grow);
  }
  double a_new = std::clamp(a_des, -lim.a_max, lim.a_max);
  double v_new = st.v + a_new * dt;
  // Over the speed limit (it was lowered): slow down at a_max, never faster.
  if (std::abs(v_new) > v_max && std::abs(v_new) > std::abs(st.v)) v_new = sgn(v_new) * std::max(v_max, std::abs(st.v));
  double p_new = st.p + v_new * dt;
  // Arrived: snap onto the target (the last velocity was at most a_max * dt).
  if (std::abs(x - p_new) < 1e-12 && std::abs(v_new) <= lim.a_max * dt) {
    p_new = x;
    v_new = (p_new - st.p) / dt;
  }
  // Never further out of the range than the last command (a run may start from a
  // measured pose inside the margin).
  if (p_new > lim.hi && p_new > st.p) p_new = std::max(st.p, lim.hi);
  if (p_new < lim.lo && p_new < st.p) p_new = std::min(st.p, lim.lo);
  v_new = (p_new - st.p) / dt;
  a_new = (v_new - st.v) / dt;
  st.p = p_new;
  st.v = v_new;
  st.a = a_new;
  if (p_new == x && std::abs(v_new) < 1e-15) st.v = 0;
  return std::abs(p_new - x) > 1e-9;
}

void CommandLimiter::reset(const std::array<JointVec, 4>& q, double lift_mm) noexcept {
  for (std::size_t f = 0; f < 4; ++f)
    for (std::size_t j = 0; j < 4; ++j) q_[f][j] = AxisState{q[f][j], 0, 0};
  lift_ = AxisState{lift_mm, 0, 0};
  init_ = true;
}

void CommandLimiter::step(const std::array<JointVec, 4>& q_target, double lift_target, std::array<JointVec, 4>& q_out,
                          double& lift_out, double lift_speed_cap) noexcept {
  if (!init_) reset(q_target, lift_target);
  bool limited = false;
  for (std::size_t f = 0; f < 4; ++f)
    for (std::size_t j = 0; j < 4; ++j) {
      limited = limit_axis(q_[f][j], q_target[f][j], lim_.joint[f][j], dt_, lim_.joint[f][j].v_max) || limited;
      q_out[f][j] = q_[f][j].p;
    }
  limited = limit_axis(lift_, lift_target, lim_.lift, dt_, lift_speed_cap) || limited;
  lift_out = lift_.p;
  limited_ += limited;
}

bool CommandLimiter::at_rest() const noexcept {
  if (std::abs(lift_.v) > 1e-9) return false;
  for (const auto& finger : q_)
    for (const AxisState& s : finger)
      if (std::abs(s.v) > 1e-9) return false;
  return true;
}

}  // namespace vgrasp
