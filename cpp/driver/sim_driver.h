// The in-process simulated hand as a HandDriver: each command steps the MuJoCo plant by
// one control period (lockstep, deterministic) and the next receive() returns the state
// it left. Modes act as the emulated controller's do: Hold keeps the last set-points
// applied (the grip stays), Open goes to the set-points it carries.
#pragma once

#include "driver/hand_driver.h"
#include "sim/plant.h"

namespace vgrasp {

class SimDriver final : public HandDriver {
 public:
  /// `steps_per_cycle` physics steps per command (>= 1).
  SimDriver(Plant& plant, int steps_per_cycle);
  bool receive(HandState& out, std::int64_t now_ns) noexcept override;
  void send(const HandCommand& c, std::int64_t now_ns) noexcept override;
  const wire::LinkCounters& counters() const noexcept override { return counters_; }
  const char* name() const noexcept override { return "sim"; }
  bool faulted() const noexcept override { return unstable_; }
  /// MuJoCo diverged (the plant's readings are meaningless from then on).
  bool unstable() const noexcept { return unstable_; }

 private:
  Plant& plant_;
  int steps_;
  bool fresh_ = true;  ///< the initial state is there before any command
  bool unstable_ = false;
  bool have_run_ = false;
  wire::Mode last_mode_ = wire::Mode::Run;
  std::array<JointVec, 4> hold_q_{};
  double hold_lift_ = 0;
  std::uint32_t seq_ = 0;
  wire::LinkCounters counters_{};
};

}  // namespace vgrasp
