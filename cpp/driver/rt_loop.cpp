#include "driver/rt_loop.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/errors.h"

namespace vgrasp {

const char* stop_reason_name(StopReason r) noexcept {
  switch (r) {
    case StopReason::None: return "none";
    case StopReason::Finished: return "finished";
    case StopReason::LinkTimeout: return "link timeout";
    case StopReason::DegradedLink: return "degraded link";
    case StopReason::VisionStall: return "vision thread stalled";
    case StopReason::ForceLimit: return "force limit";
    case StopReason::Signal: return "signal";
    case StopReason::HandFault: return "hand fault";
    case StopReason::Internal: return "internal error";
    case StopReason::CommandLost: return "commands not reaching the hand";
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

RealTimeLoop::RealTimeLoop(HandDriver& driver, Clock& clock, const RtSettings& s, std::size_t timing_samples)
    : drv_(driver), clock_(clock), s_(s), timing_(timing_samples) {
  if (s.period_ns <= 0) throw InputError("real-time loop: the period must be positive");
  if (s.degraded_window_cycles < 1) throw InputError("real-time loop: the degraded-link window needs a cycle");
  window_.assign(static_cast<std::size_t>(s.degraded_window_cycles), 0);
  for (std::size_t f = 0; f < 4; ++f) cmd_.q[f] = s.q_open[f];
  cmd_.mode = wire::Mode::Hold;  // until the first set-point: keep still
}

void RealTimeLoop::start(std::int64_t t0_ns) noexcept {
  deadline_ = t0_ns;
  prev_wake_ = t0_ns;
  last_valid_ns_ = t0_ns;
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
  events_.push(e);  // a full queue drops the event, never blocks
}

void RealTimeLoop::trip(StopReason r, std::int64_t now) noexcept {
  if (reason_.load(std::memory_order_relaxed) != StopReason::None) return;
  reason_.store(r, std::memory_order_release);
  stop_cycle_ = cycle_.load(std::memory_order_relaxed);
  stop_time_ns_ = now;
  silence_at_stop_ns_ = silence_ns_;
  last_valid_at_stop_ns_ = last_valid_ns_;
  share_at_stop_ = current_share();
  linger_left_ = s_.safe_linger_cycles;
  // Hold: the last set-points sent (the hand keeps its grip: set-points at the measured
  // joints would relax the squeeze); Open: the open posture.
  safe_q_ = cmd_.q;
  safe_lift_ = cmd_.lift_mm;
  emit(RtEvent::SafeState, now, static_cast<double>(r), static_cast<double>(silence_ns_) * 1e-6);
}

void RealTimeLoop::build_run_command() noexcept {
  cmd_.mode = wire::Mode::Run;
  cmd_.lift_mm = sp_.lift_mm;
  for (std::size_t f = 0; f < 4; ++f) {
    // A finger pressing harder than the clamp squeezes no further: its set-point stays
    // where the finger is until the reading drops.
    // With hysteresis: released only below force_release_share of the clamp.
    const double level = clamped_[f] ? s_.force_clamp_n * s_.force_release_share : s_.force_clamp_n;
    const bool over = have_state_ && state_.touch_n[f] > level;
    if (over && !clamped_[f]) {
      ++clamp_count_;
      emit(RtEvent::ForceClamp, deadline_, static_cast<double>(f), state_.touch_n[f]);
    }
    clamped_[f] = over;
    for (std::size_t j = 0; j < 4; ++j) {
      double q = over ? state_.q[f][j] : sp_.q[f][j];
      if (q < s_.q_min[f][j] || q > s_.q_max[f][j]) {
        ++joint_clamp_count_;
        q = std::clamp(q, s_.q_min[f][j], s_.q_max[f][j]);
      }
      cmd_.q[f][j] = q;
    }
  }
}

bool RealTimeLoop::cycle() noexcept {
  if (ended_.load(std::memory_order_relaxed)) return false;

  // -- wake at the deadline
  deadline_ += s_.period_ns;
  clock_.sleep_until_ns(deadline_);
  const std::int64_t now = clock_.now_ns();
  const std::int64_t lateness = now - deadline_;
  const std::int64_t since_prev = now - prev_wake_;
  prev_wake_ = now;
  timing_.record(lateness, since_prev, s_.period_ns);
  if (lateness > s_.stall_threshold_ns) {
    timing_.count_stall();
    emit(RtEvent::Stall, now, static_cast<double>(lateness) * 1e-6, 0);
  }
  if (lateness >= s_.period_ns) {
    // Deadlines slept through are skipped, not made up in a burst.
    const std::int64_t missed = lateness / s_.period_ns;
    timing_.count_miss(static_cast<std::uint64_t>(missed));
    deadline_ += missed * s_.period_ns;
  }
  // Watchdog time: the time since the last cycle -- except after the controller's own
  // stall, which counts one period, however long it slept.
  const std::int64_t credit = lateness > s_.stall_threshold_ns ? s_.period_ns : since_prev;
  const std::uint64_t cyc = cycle_.load(std::memory_order_relaxed) + 1;
  cycle_.store(cyc, std::memory_order_release);
  if (s_.cycle_mirror != nullptr) s_.cycle_mirror->store(cyc, std::memory_order_relaxed);

  // -- the hand's state
  if (drv_.receive(state_, now)) {
    have_state_ = true;
    silence_ns_ = 0;
    last_valid_ns_ = now;
  } else {
    silence_ns_ += credit;
  }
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

  // -- the vision/servo thread's newest set-point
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

  // -- safety rules, in order of precedence
  if (reason_.load(std::memory_order_relaxed) == StopReason::None) {
    if (stop_requested_.load(std::memory_order_relaxed) ||
        (s_.stop_flag != nullptr && s_.stop_flag->load(std::memory_order_relaxed))) {
      trip(StopReason::Signal, now);
    } else if (internal_.load(std::memory_order_relaxed)) {
      trip(StopReason::Internal, now);
    } else if (drv_.faulted()) {
      trip(StopReason::HandFault, now);
    } else if (have_state_ && *std::max_element(state_.touch_n.begin(), state_.touch_n.end()) > s_.force_limit_n) {
      trip(StopReason::ForceLimit, now);
    } else if (silence_ns_ >= (have_state_ ? s_.link_timeout_ns : s_.first_state_timeout_ns)) {
      trip(StopReason::LinkTimeout, now);
    } else if (commands_lost_ns_ >= s_.link_timeout_ns) {
      trip(StopReason::CommandLost, now);
    } else if (window_fill_ == window_.size() && current_share() < s_.degraded_min_share) {
      trip(StopReason::DegradedLink, now);
    } else if (have_sp_ && vision_silence_ns_ >= s_.vision_timeout_ns) {
      trip(StopReason::VisionStall, now);
    } else if (have_sp_ && sp_.finish) {
      trip(StopReason::Finished, now);
    }
  }

  // -- the command
  const StopReason reason = reason_.load(std::memory_order_relaxed);
  if (reason != StopReason::None) {
    const bool open = reason != StopReason::Finished && s_.safe_mode == wire::Mode::Open;
    if (open) {
      cmd_.mode = wire::Mode::Open;
      cmd_.q = s_.q_open;
    } else if (reason == StopReason::ForceLimit) {
      // Squeezing too hard: holding the last set-points would keep squeezing, so the
      // set-points become the measured joints (Run: the hand takes them), relaxing it.
      cmd_.mode = wire::Mode::Run;
      cmd_.q = state_.q;
    } else {
      cmd_.mode = wire::Mode::Hold;
      cmd_.q = safe_q_;
    }
    cmd_.lift_mm = safe_lift_;
  } else if (have_sp_) {
    build_run_command();
  } else if (have_state_) {
    cmd_.mode = wire::Mode::Hold;  // nothing to track yet: stay where the hand is
    cmd_.q = state_.q;
    cmd_.lift_mm = state_.lift_mm;
  }
  cmd_.heartbeat = static_cast<std::uint32_t>(cyc);
  drv_.send(cmd_, now);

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

  if (reason != StopReason::None) {
    if (linger_left_-- <= 0) {
      emit(RtEvent::Stopped, now, static_cast<double>(reason), 0);
      ended_.store(true, std::memory_order_release);
      return false;
    }
  }
  return true;
}

}  // namespace vgrasp
