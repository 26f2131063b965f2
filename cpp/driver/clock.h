// The real-time loop's sense of time, injected so its logic (deadlines, watchdogs, jitter
// statistics) can be tested deterministically: MonotonicClock is the machine's
// CLOCK_MONOTONIC with absolute sleeps; ManualClock is a clock a test (or the lockstep
// simulation) moves by hand, with an optional lateness to make a cycle wake late.
#pragma once

#include <cstdint>

namespace vgrasp {

class Clock {
 public:
  virtual ~Clock() = default;
  virtual std::int64_t now_ns() noexcept = 0;
  /// Returns at `t_ns` or later.
  virtual void sleep_until_ns(std::int64_t t_ns) noexcept = 0;
};

/// CLOCK_MONOTONIC; sleeps are clock_nanosleep(TIMER_ABSTIME), resumed after a signal.
class MonotonicClock final : public Clock {
 public:
  std::int64_t now_ns() noexcept override;
  void sleep_until_ns(std::int64_t t_ns) noexcept override;
};

/// Time moves only by sleeping: a sleep to t sets the time to max(now, t) plus the
/// lateness set for the next wake-up (then cleared), so a test can make one cycle wake late.
class ManualClock final : public Clock {
 public:
  explicit ManualClock(std::int64_t start_ns = 0) noexcept : now_(start_ns) {}
  std::int64_t now_ns() noexcept override { return now_; }
  void sleep_until_ns(std::int64_t t_ns) noexcept override {
    if (t_ns > now_) now_ = t_ns;
    now_ += late_;
    late_ = 0;
  }
  /// The next wake-up comes `ns` late (the host took the processor away).
  void wake_late_once(std::int64_t ns) noexcept { late_ = ns; }
  void advance(std::int64_t ns) noexcept { now_ += ns; }

 private:
  std::int64_t now_;
  std::int64_t late_ = 0;
};

}  // namespace vgrasp
