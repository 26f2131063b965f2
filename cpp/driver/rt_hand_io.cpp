#include "driver/rt_hand_io.h"

#include <chrono>
#include <string>
#include <thread>

#include "core/errors.h"

namespace vgrasp {

RtHandIO::RtHandIO(RealTimeLoop& loop, FrameSource frames, double period_s, bool lockstep)
    : loop_(loop), frames_(std::move(frames)), period_(period_s), lockstep_(lockstep) {}

void RtHandIO::stopped() const {
  throw HandStopped(std::string("safety stop (") + stop_reason_name(loop_.stop_reason()) +
                    "): the hand is in its safe state");
}

void RtHandIO::refresh() {
  StateSample s;
  if (loop_.latest(s)) {
    latest_ = s;
    cycles_seen_ = s.cycle;
  }
}

void RtHandIO::wait_for_hand(double timeout_s) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  const auto n_lockstep = static_cast<long>(timeout_s / period_) + 1;
  for (long i = 0;; ++i) {
    if (lockstep_) loop_.cycle();
    refresh();
    if (latest_.have_state) break;
    if (!loop_.running() || is_safety_stop(latest_.stopped)) stopped();
    if (lockstep_ ? i > n_lockstep : std::chrono::steady_clock::now() > until)
      throw HandStopped("the hand sent no state within " + std::to_string(timeout_s) + " s");
    if (!lockstep_) std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
  sp_.q = latest_.state.q;
  sp_.lift_mm = latest_.state.lift_mm;
}

void RtHandIO::post() {
  ++sp_.seq;
  // The queue holds 63 set-points and the loop takes them all every cycle: when it is
  // full the loop is not running, which the caller finds out next.
  while (!loop_.post(sp_)) {
    if (!loop_.running()) stopped();
    if (lockstep_)
      loop_.cycle();
    else
      std::this_thread::sleep_for(std::chrono::microseconds(100));
  }
}

void RtHandIO::cycle() {
  post();
  if (lockstep_) {
    loop_.cycle();
    refresh();
  } else {
    // The next cycle after the one last seen; a caller slower than the loop catches up.
    // A loop that neither cycles nor ends for a second has failed: stop the hand.
    const std::uint64_t target = cycles_seen_ + 1;
    const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(1);
    while (true) {
      refresh();
      if (cycles_seen_ >= target || !loop_.running()) break;
      if (std::chrono::steady_clock::now() > give_up) {
        loop_.abort_internal();
        throw HandStopped("the real-time loop stopped cycling");
      }
      std::this_thread::sleep_for(std::chrono::microseconds(100));
    }
  }
  if (is_safety_stop(latest_.stopped) || !loop_.running()) stopped();
}

void RtHandIO::set_joint_targets(int finger, const JointVec& q) {
  if (finger < 0 || finger > 3) throw InputError("hand: finger index must be 0..3");
  sp_.q[static_cast<std::size_t>(finger)] = q;
}

JointVec RtHandIO::joint_positions(int finger) const {
  if (finger < 0 || finger > 3) throw InputError("hand: finger index must be 0..3");
  return latest_.state.q[static_cast<std::size_t>(finger)];
}

std::optional<cv::Mat> RtHandIO::capture() {
  if (!loop_.running()) stopped();
  return frames_();
}

void RtHandIO::finish() {
  if (!loop_.running()) return;
  ++sp_.seq;
  sp_.finish = true;
  for (int i = 0; i < 1000 && !loop_.post(sp_); ++i) {
    if (lockstep_)
      loop_.cycle();
    else
      std::this_thread::sleep_for(std::chrono::microseconds(100));
  }
}

}  // namespace vgrasp
