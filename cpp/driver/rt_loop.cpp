#include "driver/rt_loop.h"

#include <algorithm>
#include <cmath>
#include <ctime>
#include <limits>

#include "core/errors.h"

namespace vgrasp {

const char* stop_reason_name(StopReason r) noexcept {
  switch (r) {
    case StopReason::None:
      return "none";
    case StopReason::Finished:
      return "finished";
    case StopReason::LinkTimeout:
      return "link timeout";
    case StopReason::DegradedLink:
      return "degraded link";
    case StopReason::VisionStall:
      return "vision thread stalled";
    case StopReason::ForceLimit:
      return "force limit";
    case StopReason::Signal:
      return "signal";
    case StopReason::HandFault:
      return "hand fault";
    case StopReason::Internal:
      return "internal error";
    case StopReason::CommandLost:
      return "commands not reaching the hand";
    case StopReason::Overrun:
      return "overrun";
    case StopReason::JointLimit:
      return "joint limit";
    case StopReason::JointSpeed:
      return "joint speed";
    case StopReason::HandClockFrozen:
      return "hand clock frozen";
    case StopReason::SensorFault:
      return "sensor fault";
    case StopReason::SendFailure:
      return "send failure";
  }
  return "unknown";
}

void CycleTiming::record(std::int64_t lateness_ns, std::int64_t period_ns, std::int64_t nominal_ns) noexcept {
  const double late_us = static_cast<double>(lateness_ns) * 1e-3;
  const double jitter_us = std::abs(static_cast<double>(period_ns - nominal_ns)) * 1e-3;
  ++cycles_;
  if (late_us > worst_late_us_ || cycles_ == 1) {
    worst_late_us_ = late_us;
    worst_cycle_ = cycles_;
  }
  worst_jitter_us_ = std::max(worst_jitter_us_, jitter_us);
  std::size_t bin = 0;
  while (bin < kBinEdgesUs.size() && jitter_us > kBinEdgesUs[bin]) ++bin;
  ++hist_[bin];
  // capacity() was reserved up front: push_back below it never allocates.
  if (lateness_us_.size() < lateness_us_.capacity()) lateness_us_.push_back(static_cast<float>(late_us));
  if (period_us_.size() < period_us_.capacity()) period_us_.push_back(static_cast<float>(jitter_us));
}

double percentile(std::vector<float> v, double p) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  const double rank = std::clamp(p, 0.0, 100.0) / 100.0 * static_cast<double>(v.size() - 1);
  const auto k = static_cast<std::size_t>(std::floor(rank));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  const double lo = v[k];
  if (k + 1 >= v.size()) return lo;
  const double hi = *std::min_element(v.begin() + static_cast<std::ptrdiff_t>(k) + 1, v.end());
  return lo + (rank - static_cast<double>(k)) * (hi - lo);
}

namespace {

std::int64_t steady_ns() noexcept {
  timespec t{};
  clock_gettime(CLOCK_MONOTONIC, &t);
  return static_cast<std::int64_t>(t.tv_sec) * 1'000'000'000 + t.tv_nsec;
}

/// Where an axis comes to rest braking at its full deceleration from where it is.
double stopping_point(const AxisState& st, const AxisLimits& lim) noexcept {
  return st.p + st.v * std::abs(st.v) / (2.0 * lim.a_max);
}

bool all_finite(const HandState& s) noexcept {
  bool ok = std::isfinite(s.lift_mm);
  for (const JointVec& q : s.q)
    for (double v : q) ok = ok && std::isfinite(v);
  for (double t : s.touch_n) ok = ok && std::isfinite(t);
  return ok;
}

}  // namespace

RealTimeLoop::RealTimeLoop(HandDriver& driver, Clock& clock, const RtSettings& s, std::size_t timing_samples)
    : drv_(driver), clock_(clock), s_(s), timing_(timing_samples) {
  if (s.period_ns <= 0) throw InputError("real-time loop: the period must be positive");
  if (s.degraded_window_cycles < 1) throw InputError("real-time loop: the degraded-link window needs a cycle");
  if (s.force_filter_m < 1 || s.force_filter_m > 32 || s.force_filter_n < 1 || s.force_filter_n > s.force_filter_m)
    throw InputError("real-time loop: the force filter needs 1 <= N <= M <= 32");
  if (s.overrun_max_late < 0 || s.overrun_max_late >= static_cast<int>(late_times_.size()))
    throw InputError("real-time loop: overrun_max_late must be 0..63");
  if (s.speed_baseline_cycles < 1 || s.speed_baseline_cycles >= static_cast<int>(q_hist_.size()))
    throw InputError("real-time loop: the speed baseline must be 1..31 states");
  if (!(s.joint_speed_max > 0 && s.joint_accel_max > 0 && s.joint_jerk_max > 0 && s.lift_speed_max > 0 &&
        s.lift_accel_max > 0 && s.lift_min_mm <= s.lift_max_mm))
    throw InputError("real-time loop: the command limits must be positive (and lift_min <= lift_max)");
  window_.assign(static_cast<std::size_t>(s.degraded_window_cycles), 0);
  CommandLimits lim;
  for (std::size_t f = 0; f < 4; ++f)
    for (std::size_t j = 0; j < 4; ++j)
      lim.joint[f][j] =
          AxisLimits{s.q_min[f][j], s.q_max[f][j], s.joint_speed_max, s.joint_accel_max, s.joint_jerk_max};
  // The lift has no jerk limit of its own (its servo's dynamics are slow next to the fingers').
  lim.lift = AxisLimits{s.lift_min_mm, s.lift_max_mm, s.lift_speed_max, s.lift_accel_max, 1e12};
  limiter_ = CommandLimiter(lim, static_cast<double>(s.period_ns) * 1e-9);
  for (std::size_t f = 0; f < 4; ++f) cmd_.q[f] = s.q_open[f];
  cmd_.mode = wire::Mode::Hold;  // until the first set-point: keep still
}

void RealTimeLoop::start(std::int64_t t0_ns) noexcept {
  deadline_ = t0_ns;
  prev_wake_ = t0_ns;
  last_valid_ns_ = t0_ns;
  state_taken_ns_ = t0_ns;
}

double RealTimeLoop::current_share() const noexcept {
  return window_fill_ == 0 ? 1.0 : static_cast<double>(window_sum_) / static_cast<double>(window_fill_);
}

void RealTimeLoop::emit(RtEvent::Kind k, std::int64_t now, double a, double b) noexcept {
  RtEvent e;
  e.kind = k;
  e.cycle = cycle_.load(std::memory_order_relaxed);
  e.time_ns = now;
  e.a = a;
  e.b = b;
  // A full queue drops the event, never blocks; safety events have a queue of their own
  // that a run cannot fill (one stop, its detail, the end).
  if (!(e.safety() ? safety_events_.push(e) : events_.push(e))) dropped_.fetch_add(1, std::memory_order_relaxed);
}

void RealTimeLoop::trip(StopReason r, std::int64_t now, double what, double value) noexcept {
  if (reason_.load(std::memory_order_relaxed) != StopReason::None) return;
  reason_.store(r, std::memory_order_release);
  stop_cycle_ = cycle_.load(std::memory_order_relaxed);
  stop_time_ns_ = now;
  silence_at_stop_ns_ = silence_ns_;
  last_valid_at_stop_ns_ = last_valid_ns_;
  share_at_stop_ = current_share();
  linger_left_ = s_.safe_linger_cycles;
  settle_left_ = s_.safe_settle_max_cycles;
  int touching = 0;
  if (have_state_)
    for (double t : state_.touch_n) touching += t >= s_.holding_n;
  holding_at_stop_ = touching >= 2;
  // Open only when configured, and never dropping a held object unless that is configured too.
  safe_open_ =
      r != StopReason::Finished && s_.safe_mode == wire::Mode::Open && (!holding_at_stop_ || s_.open_releases_object);
  // Hold: where the commands come to rest, braking now (the hand keeps its grip: set-points
  // at the measured joints would relax the squeeze).
  safe_q_ = cmd_.q;
  safe_lift_ = cmd_.lift_mm;
  if (s_.limiter && limiter_.initialised()) {
    const CommandLimits& lim = limiter_.limits();
    for (std::size_t f = 0; f < 4; ++f)
      for (std::size_t j = 0; j < 4; ++j) safe_q_[f][j] = stopping_point(limiter_.joint(f, j), lim.joint[f][j]);
    safe_lift_ = stopping_point(limiter_.lift(), lim.lift);
  }
  // A force-limit stop backs off only the fingers over the limit, from where they are.
  if (r == StopReason::ForceLimit && state_fresh_) {
    const auto mask = static_cast<std::uint32_t>((std::uint64_t{1} << s_.force_filter_m) - 1);
    for (std::size_t f = 0; f < 4; ++f) {
      backoff_[f] =
          __builtin_popcount(over_hist_[f] & mask) >= s_.force_filter_n || state_.touch_n[f] > s_.force_limit_n;
      if (backoff_[f]) safe_q_[f] = state_.q[f];
    }
  }
  emit(RtEvent::SafeState, now, static_cast<double>(r), static_cast<double>(silence_ns_) * 1e-6);
  if (what >= 0) emit(RtEvent::StopDetail, now, what, value);
}

void RealTimeLoop::check_monitors(std::int64_t now, bool fresh) noexcept {
  if (!fresh) return;
  const HandState& st = state_;
  if (!all_finite(st)) return trip(StopReason::SensorFault, now, -1, 0);
  // Measured joints beyond their limits (plus tolerance).
  for (std::size_t f = 0; f < 4; ++f)
    for (std::size_t j = 0; j < 4; ++j)
      if (s_.q_stop_max[f][j] > s_.q_stop_min[f][j] &&
          (st.q[f][j] < s_.q_stop_min[f][j] || st.q[f][j] > s_.q_stop_max[f][j]))
        return trip(StopReason::JointLimit, now, static_cast<double>(4 * f + j), st.q[f][j]);
  // Measured joint velocities over a baseline of states, on the hand's clock (one
  // reading's noise divided by one period would be a velocity of its own).
  q_hist_[hist_pos_] = st.q;
  t_hist_[hist_pos_] = st.hand_time_ns;
  const auto base = static_cast<std::size_t>(s_.speed_baseline_cycles);
  if (hist_fill_ > base) {
    const std::size_t old = (hist_pos_ + q_hist_.size() - base) % q_hist_.size();
    const double dt = static_cast<double>(st.hand_time_ns - t_hist_[old]) * 1e-9;
    if (dt > 0)
      for (std::size_t f = 0; f < 4; ++f)
        for (std::size_t j = 0; j < 4; ++j) {
          const double v = std::abs(st.q[f][j] - q_hist_[old][f][j]) / dt;
          if (v > s_.joint_speed_stop) return trip(StopReason::JointSpeed, now, static_cast<double>(4 * f + j), v);
        }
  }
  hist_pos_ = (hist_pos_ + 1) % q_hist_.size();
  hist_fill_ = std::min(hist_fill_ + 1, q_hist_.size());
  // Tactile readings: over the limit, or negative, in N of the last M states; stuck at
  // zero while the finger trails its command as if pressing.
  const auto mask = static_cast<std::uint32_t>((std::uint64_t{1} << s_.force_filter_m) - 1);
  for (std::size_t f = 0; f < 4; ++f) {
    const double t = st.touch_n[f];
    over_hist_[f] = ((over_hist_[f] << 1) | (t > s_.force_limit_n ? 1u : 0u)) & mask;
    neg_hist_[f] = ((neg_hist_[f] << 1) | (t < s_.tactile_negative_n ? 1u : 0u)) & mask;
    if (__builtin_popcount(over_hist_[f]) >= s_.force_filter_n)
      return trip(StopReason::ForceLimit, now, static_cast<double>(f), t);
    if (__builtin_popcount(neg_hist_[f]) >= s_.force_filter_n)
      return trip(StopReason::SensorFault, now, static_cast<double>(f), t);
    double trail = 0;
    if (cmd_.mode == wire::Mode::Run && !clamped_[f])
      for (std::size_t j = 1; j < 4; ++j) trail = std::max(trail, cmd_.q[f][j] - st.q[f][j]);  // flexion: pressing is +
    stuck_[f] = (t <= s_.stuck_zero_n && trail >= s_.press_error_rad) ? stuck_[f] + 1 : 0;
    if (stuck_[f] >= s_.stuck_cycles) return trip(StopReason::SensorFault, now, static_cast<double>(f), t);
  }
}

void RealTimeLoop::build_run_command() noexcept {
  cmd_.mode = wire::Mode::Run;
  std::array<JointVec, 4> target;
  for (std::size_t f = 0; f < 4; ++f) {
    // A finger pressing harder than the clamp squeezes no further: its set-point stays
    // where the finger is until the reading drops.
    // With hysteresis: released only below force_release_share of the clamp.
    const double level = clamped_[f] ? s_.force_clamp_n * s_.force_release_share : s_.force_clamp_n;
    const bool over = state_fresh_ && state_.touch_n[f] > level;
    if (over && !clamped_[f]) {
      ++clamp_count_;
      emit(RtEvent::ForceClamp, deadline_, static_cast<double>(f), state_.touch_n[f]);
    }
    if (state_fresh_) clamped_[f] = over;  // a stale state changes nothing
    for (std::size_t j = 0; j < 4; ++j) {
      double q = over ? state_.q[f][j] : sp_.q[f][j];
      if (q < s_.q_min[f][j] || q > s_.q_max[f][j]) {
        ++joint_clamp_count_;
        q = std::clamp(q, s_.q_min[f][j], s_.q_max[f][j]);
      }
      target[f][j] = q;
    }
  }
  if (!s_.limiter) {
    cmd_.q = target;
    cmd_.lift_mm = sp_.lift_mm;
    return;
  }
  double lift = sp_.lift_mm;
  if (!state_fresh_) {
    // No command from a state older than the age limit: the fingers and the lift come to
    // rest where they are going, until a fresh state comes (or the link times out).
    const CommandLimits& lim = limiter_.limits();
    for (std::size_t f = 0; f < 4; ++f)
      for (std::size_t j = 0; j < 4; ++j) target[f][j] = stopping_point(limiter_.joint(f, j), lim.joint[f][j]);
    lift = stopping_point(limiter_.lift(), lim.lift);
  }
  limiter_.step(target, lift, cmd_.q, cmd_.lift_mm);
}

void RealTimeLoop::build_safe_command() noexcept {
  const StopReason reason = reason_.load(std::memory_order_relaxed);
  if (!s_.limiter) {
    if (safe_open_) {
      cmd_.mode = wire::Mode::Open;
      cmd_.q = s_.q_open;
    } else if (reason == StopReason::ForceLimit && have_state_) {
      cmd_.mode = wire::Mode::Run;
      cmd_.q = state_.q;
    } else {
      cmd_.mode = wire::Mode::Hold;
      cmd_.q = safe_q_;
    }
    cmd_.lift_mm = safe_lift_;
    safe_moving_ = false;
    return;
  }
  if (!limiter_.initialised()) {  // nothing was ever commanded: hold
    cmd_.mode = wire::Mode::Hold;
    safe_moving_ = false;
    return;
  }
  const double dt = static_cast<double>(s_.period_ns) * 1e-9;
  bool backing = false;
  for (std::size_t f = 0; f < 4; ++f) {
    if (!backoff_[f] || !state_fresh_ || state_.touch_n[f] <= s_.force_clamp_n * s_.force_release_share) continue;
    if (safe_q_[f] == s_.q_open[f]) continue;  // backed off all the way
    // Still pressing: move the set-point toward the open posture, backoff_speed per joint.
    backing = true;
    for (std::size_t j = 0; j < 4; ++j) {
      const double step = s_.backoff_speed * dt;
      safe_q_[f][j] += std::clamp(s_.q_open[f][j] - safe_q_[f][j], -step, step);
    }
  }
  // Lowering: toward the bottom of the lift's range at safe_lower_speed (the limiter brakes
  // onto it); holding: where the lift comes to rest.
  const double lift_target = s_.safe_lower ? s_.lift_min_mm : safe_lift_;
  const double lift_cap = s_.safe_lower ? s_.safe_lower_speed : 1e300;
  limiter_.step(safe_open_ ? s_.q_open : safe_q_, lift_target, cmd_.q, cmd_.lift_mm, lift_cap);
  safe_moving_ = backing || !limiter_.at_rest() || (s_.safe_lower && cmd_.lift_mm != s_.lift_min_mm);
  // Moving to the safe pose: Run, through the limiter; there: the safe mode itself.
  cmd_.mode = safe_moving_ ? wire::Mode::Run : (safe_open_ ? wire::Mode::Open : wire::Mode::Hold);
}

bool RealTimeLoop::cycle() noexcept {
  if (ended_.load(std::memory_order_relaxed)) return false;
  const WakeUp w = wake_up();
  const std::uint64_t cyc = cycle_.load(std::memory_order_relaxed) + 1;
  cycle_.store(cyc, std::memory_order_release);
  if (s_.cycle_mirror != nullptr) s_.cycle_mirror->store(cyc, std::memory_order_relaxed);
  const bool fresh_in = take_state(w.now, w.credit);
  take_setpoints(w.now, w.credit);
  if (reason_.load(std::memory_order_relaxed) == StopReason::None) apply_safety_rules(w.now, w.lateness, fresh_in);
  const StopReason reason = reason_.load(std::memory_order_relaxed);
  build_command(reason);
  send_and_publish(w, cyc, reason);
  return reason == StopReason::None || !stop_has_ended(w.now, reason);
}

// Sleeps until the next deadline and accounts for the wake-up: its lateness, a stall, the
// deadlines slept through, and the watchdog credit.
RealTimeLoop::WakeUp RealTimeLoop::wake_up() noexcept {
  deadline_ += s_.period_ns;
  clock_.sleep_until_ns(deadline_);
  WakeUp w;
  w.now = clock_.now_ns();
  w.woke = steady_ns();  // the compute time's start (the real clock, whatever the loop's)
  w.lateness = w.now - deadline_;
  const std::int64_t now = w.now, lateness = w.lateness;
  const std::int64_t since_prev = now - prev_wake_;
  prev_wake_ = now;
  timing_.record(lateness, since_prev, s_.period_ns);
  const bool late = lateness > s_.stall_threshold_ns;
  if (late) {
    timing_.count_stall();
    emit(RtEvent::Stall, now, static_cast<double>(lateness) * 1e-6, 0);
    since_stall_ = 0;
    late_times_[late_pos_] = now;
    late_pos_ = (late_pos_ + 1) % late_times_.size();
    late_fill_ = std::min(late_fill_ + 1, late_times_.size());
  } else if (since_stall_ < (1 << 30)) {
    ++since_stall_;
  }
  if (lateness >= s_.period_ns) {
    // Deadlines slept through are skipped, not made up in a burst.
    const std::int64_t missed = lateness / s_.period_ns;
    timing_.count_miss(static_cast<std::uint64_t>(missed));
    deadline_ += missed * s_.period_ns;
  }
  // Watchdog time of the hand's own-watchdog rule: the time since the last cycle, except
  // after the controller's own stall, which counts one period.
  w.credit = late ? s_.period_ns : since_prev;
  return w;
}

// The hand's state: valid, its clock advanced, and young enough; the link's watchdog and
// degraded-window bookkeeping. Returns whether a fresh valid state came this cycle.
bool RealTimeLoop::take_state(std::int64_t now, std::int64_t credit) noexcept {
  HandState in;
  bool fresh_in = false;
  if (drv_.receive(in, now)) {
    const bool advanced = !have_state_ || in.hand_time_ns > state_.hand_time_ns;
    frozen_ = !advanced;
    if (in.age_ns > s_.max_state_age_ns) {
      ++stale_count_;
      if (!was_stale_) emit(RtEvent::StaleState, now, static_cast<double>(in.age_ns) * 1e-6, 0);
      was_stale_ = true;
    } else if (advanced) {
      // The command echo must follow ours: the hand applies what we send.
      if (have_state_ && static_cast<std::int32_t>(in.command_seq - last_echo_) <= 0)
        ++echo_stuck_;
      else
        echo_stuck_ = 0;
      last_echo_ = in.command_seq;
      state_ = in;
      have_state_ = true;
      state_taken_ns_ = now - std::max<std::int64_t>(0, in.age_ns);
      last_valid_ns_ = now;
      fresh_in = true;
      was_stale_ = false;
      if (s_.limiter && !limiter_.initialised()) limiter_.reset(state_.q, state_.lift_mm);  // a run starts here
    }
  }
  silence_ns_ = now - state_taken_ns_;
  state_fresh_ = have_state_ && silence_ns_ <= s_.max_state_age_ns;
  // The hand holding on its own watchdog while we were sending set-points: the command
  // direction of the link is lost even though states still come.
  if (have_state_ && cmd_.mode == wire::Mode::Run && (state_.status & wire::kStatusWatchdogHold) != 0)
    commands_lost_ns_ += credit;
  else
    commands_lost_ns_ = 0;
  // The degraded-link window covers the cycles since the hand's first valid state.
  const std::uint64_t accepted = drv_.counters().accepted;
  const auto fresh = static_cast<std::uint16_t>(std::min<std::uint64_t>(accepted - accepted_before_, 65535));
  accepted_before_ = accepted;
  if (have_state_) {
    window_sum_ -= window_[window_pos_];
    window_[window_pos_] = fresh;
    window_sum_ += fresh;
    window_pos_ = (window_pos_ + 1) % window_.size();
    window_fill_ = std::min(window_fill_ + 1, window_.size());
  }
  return fresh_in;
}

// The vision/servo thread's newest set-point (a non-finite one is refused with an event).
void RealTimeLoop::take_setpoints(std::int64_t now, std::int64_t credit) noexcept {
  bool new_sp = false;
  Setpoint sp;
  while (setpoints_.pop(sp)) {
    bool finite = std::isfinite(sp.lift_mm);
    for (const JointVec& q : sp.q)
      for (double v : q) finite = finite && std::isfinite(v);
    if (!finite) {
      emit(RtEvent::BadSetpoint, now, static_cast<double>(sp.seq), 0);
      continue;
    }
    if (!have_sp_ || sp.seq > sp_.seq) {
      sp_ = sp;
      new_sp = true;
    }
  }
  if (new_sp) {
    have_sp_ = true;
    vision_silence_ns_ = 0;
  } else if (have_sp_) {
    vision_silence_ns_ += credit;
  }
}

// The safety rules, in order of precedence: the first that applies trips the stop.
void RealTimeLoop::apply_safety_rules(std::int64_t now, std::int64_t lateness, bool fresh_in) noexcept {
  const std::int64_t link_limit = have_state_ ? s_.link_timeout_ns : s_.first_state_timeout_ns;
  const auto echo_limit = std::max<std::int64_t>(1, s_.link_timeout_ns / s_.period_ns);
  const std::size_t budget = static_cast<std::size_t>(s_.overrun_max_late) + 1;
  const bool over_budget =
      late_fill_ >= budget &&
      now - late_times_[(late_pos_ + late_times_.size() - budget) % late_times_.size()] <= s_.overrun_window_ns;
  if (stop_requested_.load(std::memory_order_relaxed) ||
      (s_.stop_flag != nullptr && s_.stop_flag->load(std::memory_order_relaxed))) {
    trip(StopReason::Signal, now);
  } else if (internal_.load(std::memory_order_relaxed)) {
    trip(StopReason::Internal, now);
  } else if (drv_.faulted()) {
    trip(StopReason::HandFault, now);
  } else if (s_.limiter && (lateness > s_.overrun_max_stall_ns || over_budget)) {
    trip(StopReason::Overrun, now, -1, static_cast<double>(lateness) * 1e-6);
  } else if (!s_.limiter && have_state_ &&
             *std::max_element(state_.touch_n.begin(), state_.touch_n.end()) > s_.force_limit_n) {
    trip(StopReason::ForceLimit, now);  // the bare loop of benchmarks: the plain rule
  } else if (s_.limiter &&
             (check_monitors(now, fresh_in), reason_.load(std::memory_order_relaxed) != StopReason::None)) {
    // a monitor tripped
  } else if (silence_ns_ >= link_limit && (since_stall_ >= s_.stall_grace_cycles || !s_.limiter)) {
    trip(frozen_ ? StopReason::HandClockFrozen : StopReason::LinkTimeout, now);
  } else if (commands_lost_ns_ >= s_.link_timeout_ns || (s_.limiter && echo_stuck_ >= echo_limit)) {
    trip(StopReason::CommandLost, now);
  } else if (s_.limiter && send_fail_run_ >= s_.send_fail_cycles) {
    trip(StopReason::SendFailure, now);
  } else if (window_fill_ == window_.size() && current_share() < s_.degraded_min_share) {
    trip(StopReason::DegradedLink, now);
  } else if (have_sp_ && vision_silence_ns_ >= s_.vision_timeout_ns) {
    trip(StopReason::VisionStall, now);
  } else if (have_sp_ && sp_.finish) {
    trip(StopReason::Finished, now);
  }
}

// This cycle's command: the safe one after a stop, else the run's, else a hold.
void RealTimeLoop::build_command(StopReason reason) noexcept {
  if (reason != StopReason::None) {
    build_safe_command();
  } else if (have_sp_ && (limiter_.initialised() || !s_.limiter)) {
    build_run_command();
  } else if (have_state_) {
    cmd_.mode = wire::Mode::Hold;  // nothing to track yet: stay where the hand is
    if (s_.limiter && limiter_.initialised()) {
      // The run will start from the first fresh state's pose, at rest (the hand holds it).
      for (std::size_t f = 0; f < 4; ++f)
        for (std::size_t j = 0; j < 4; ++j) cmd_.q[f][j] = limiter_.joint(f, j).p;
      cmd_.lift_mm = limiter_.lift().p;
    } else if (!s_.limiter) {
      cmd_.q = state_.q;
      cmd_.lift_mm = state_.lift_mm;
    }
  }
}

// Sends the command, then publishes the state for the vision/servo thread and checks the
// cycle's own deadline.
void RealTimeLoop::send_and_publish(const WakeUp& w, std::uint64_t cyc, StopReason reason) noexcept {
  const std::int64_t now = w.now;
  cmd_.heartbeat = static_cast<std::uint32_t>(cyc);
  timing_.record_compute(steady_ns() - w.woke);
  drv_.send(cmd_, now);
  const std::uint64_t failures = drv_.send_failures();
  send_fail_run_ = failures > send_fail_before_ ? send_fail_run_ + 1 : 0;
  send_fail_before_ = failures;

  // -- publish the state for the vision/servo thread
  StateSample out;
  out.cycle = cyc;
  out.loop_time_ns = now;
  out.have_state = have_state_;
  out.state = state_;
  out.stopped = reason;
  states_.write(out);

  const std::int64_t done = clock_.now_ns();
  if (done - deadline_ > s_.period_ns) {
    timing_.count_miss();
    emit(RtEvent::Deadline, done, static_cast<double>(done - deadline_ - s_.period_ns) * 1e-6, 0);
  }
}

// After a stop: the safe command is repeated for safe_linger_cycles, and until the safe
// state's motion (braking, backing off, lowering) has come to rest -- at most
// safe_settle_max_cycles. Returns true when the loop has ended.
bool RealTimeLoop::stop_has_ended(std::int64_t now, StopReason reason) noexcept {
  const bool settled = !safe_moving_ || --settle_left_ <= 0;
  if (linger_left_ > 0) {
    --linger_left_;
  } else if (settled) {
    emit(RtEvent::Stopped, now, static_cast<double>(reason), 0);
    ended_.store(true, std::memory_order_release);
    return true;
  }
  return false;
}

}  // namespace vgrasp
