#include "driver/sim_driver.h"

#include "core/errors.h"

namespace vgrasp {

SimDriver::SimDriver(Plant& plant, int steps_per_cycle) : plant_(plant), steps_(steps_per_cycle) {
  if (steps_per_cycle < 1) throw InputError("sim driver: expected at least one physics step per cycle");
}

bool SimDriver::receive(HandState& out, std::int64_t) noexcept {
  if (!fresh_) return false;
  fresh_ = false;
  out.hand_time_ns = static_cast<std::int64_t>(plant_.time_s() * 1e9 + 0.5);
  out.status = wire::kStatusRunning;
  if (last_mode_ == wire::Mode::Hold) out.status |= wire::kStatusSafeHold;
  if (last_mode_ == wire::Mode::Open) out.status |= wire::kStatusSafeOpen;
  out.late_steps = 0;
  out.command_seq = seq_;
  for (int f = 0; f < 4; ++f) out.q[static_cast<std::size_t>(f)] = plant_.joint_positions(f);
  out.touch_n = plant_.touch();
  out.lift_mm = plant_.lift_mm();
  ++counters_.received;
  ++counters_.accepted;
  return true;
}

void SimDriver::send(const HandCommand& c, std::int64_t) noexcept {
  ++seq_;
  if (c.mode == wire::Mode::Hold) {
    if (last_mode_ != wire::Mode::Hold && !have_run_) {
      // Nothing commanded yet: hold where the joints are.
      for (int f = 0; f < 4; ++f) hold_q_[static_cast<std::size_t>(f)] = plant_.joint_positions(f);
      hold_lift_ = plant_.lift_mm();
    }
    for (int f = 0; f < 4; ++f) plant_.set_joint_targets(f, hold_q_[static_cast<std::size_t>(f)]);
    plant_.set_lift_mm(hold_lift_);
  } else {
    for (int f = 0; f < 4; ++f) plant_.set_joint_targets(f, c.q[static_cast<std::size_t>(f)]);
    plant_.set_lift_mm(c.lift_mm);
    hold_q_ = c.q;  // a later Hold keeps these: the grip stays
    hold_lift_ = c.lift_mm;
    have_run_ = true;
  }
  last_mode_ = c.mode;
  for (int i = 0; i < steps_; ++i) plant_.step();
  if (plant_.unstable()) unstable_ = true;
  fresh_ = true;
}

}  // namespace vgrasp
