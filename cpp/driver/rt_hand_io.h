// The executor's HandIO on top of the real-time loop: set-points go to the loop through
// its SPSC queue, readings come from the state it publishes. Two ways to run:
//  - lockstep: cycle() runs one loop cycle itself on the calling thread (the `sim`
//    driver with a ManualClock: deterministic, as fast as the computer goes);
//  - threaded: the loop runs on its own real-time thread and cycle() waits (sleeping,
//    not spinning) until the loop has run the next cycle.
// When the loop has stopped for safety, every call that would move the hand throws
// HandStopped.
#pragma once

#include <functional>
#include <optional>

#include "control/hand_io.h"
#include "driver/rt_loop.h"

namespace vgrasp {

/// Where frames come from: the simulated camera in-process, or the camera channel.
using FrameSource = std::function<std::optional<cv::Mat>()>;

class RtHandIO final : public HandIO {
 public:
  RtHandIO(RealTimeLoop& loop, FrameSource frames, double period_s, bool lockstep);

  /// Waits for the loop's first valid hand state (threaded: up to `timeout_s` of wall
  /// time). Throws HandStopped when none came or the loop stopped.
  void wait_for_hand(double timeout_s);
  /// Tells the loop the execution is over (it holds and ends).
  void finish();

  double period_s() const override { return period_; }
  void cycle() override;
  double time_s() const override { return static_cast<double>(latest_.state.hand_time_ns) * 1e-9; }
  void set_joint_targets(int finger, const JointVec& q) override;
  void set_lift_mm(double mm) override { sp_.lift_mm = mm; }
  JointVec joint_positions(int finger) const override;
  std::array<double, 4> touch() const override { return latest_.state.touch_n; }
  std::optional<cv::Mat> capture() override;

  std::uint64_t cycles_waited() const { return cycles_seen_; }

 private:
  void post();
  void refresh();
  [[noreturn]] void stopped() const;

  RealTimeLoop& loop_;
  FrameSource frames_;
  double period_;
  bool lockstep_;
  Setpoint sp_{};
  StateSample latest_{};
  std::uint64_t cycles_seen_ = 0;
};

}  // namespace vgrasp
